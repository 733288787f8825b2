#pragma once
// CaseSpec: the plain, validated content of a case file (SI units, every default filled in).
// The format is documented in docs/case-format.md.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "case/input_error.hpp"
#include "case/value.hpp"

namespace wetmix::casefile {

using Vec3 = Eigen::Vector3d;

struct Box {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
};

struct SettleSpec {
  Sourced<double> kinetic_energy_per_particle;  // J; stop when the mean falls below it ...
  Sourced<double> after;                        // s; ... but not before this time
};

struct SimulationSpec {
  int line = kFromDefault;
  Sourced<double> duration;                 // s
  Sourced<std::optional<double>> timestep;  // s; empty = "auto"
  Sourced<double> rayleigh_fraction;        // fraction of the Rayleigh time step used by "auto"
  Sourced<Vec3> gravity;                    // m/s²
  Sourced<std::int64_t> seed;
  Sourced<int> threads;  // 0 = all cores
  Sourced<double> skin;  // m (neighbour list)
  std::optional<Sourced<Box>> domain;
  Sourced<std::string> lost_particles;  // leaving the domain: "fail" (end the run) or "remove"
  std::optional<SettleSpec> settle;
};

struct MaterialSpec {
  int line = kFromDefault;
  Sourced<std::string> name;
  Sourced<double> density;        // kg/m³
  Sourced<double> shear_modulus;  // Pa (given, or from youngs_modulus)
  Sourced<double> poisson_ratio;
  Sourced<double> moisture;           // dry-basis mass fraction of liquid
  Sourced<double> surface_tension;    // N/m
  Sourced<double> contact_angle_deg;  // degrees
  Sourced<double> liquid_density;     // kg/m³
  Sourced<double> coordination_number;
};

struct CohesionEnergyDensity {
  bool from_moisture = false;  // computed from the materials' moisture by the moisture library
  double joule_per_m3 = 0.0;   // used when from_moisture is false
};

struct InteractionSpec {
  int line = kFromDefault;
  Sourced<std::array<std::string, 2>> materials;
  std::array<int, 2> material_index{-1, -1};
  Sourced<double> restitution;
  Sourced<double> static_friction;
  Sourced<double> rolling_friction;
  Sourced<CohesionEnergyDensity> cohesion_energy_density;
  Options extra;  // keys consumed by effects (checked by validate_effects)

  std::string pair_name() const { return materials.value[0] + "-" + materials.value[1]; }
};

struct EffectOptions {
  int line = kFromDefault;
  Options values;
};

struct ModelSpec {
  Sourced<std::vector<std::string>> effects;
  std::map<std::string, EffectOptions> options;  // [model.<effect>] tables
};

struct WallSpec {  // an infinite analytic plane; particles stay on the side the normal points to
  int line = kFromDefault;
  Sourced<std::string> name;
  Sourced<Vec3> point;   // m
  Sourced<Vec3> normal;  // unit length
  Sourced<std::string> material;
  int material_index = -1;
};

enum class LengthUnit { m, mm, cm, in };
double meters_per_unit(LengthUnit unit) noexcept;

struct TransformSpec {  // applied after unit conversion: scale, rotate x then y then z, translate
  Sourced<Vec3> translate;   // m
  Sourced<Vec3> rotate_deg;  // degrees about x, then y, then z (fixed axes)
  Sourced<double> scale;
};

enum class MotionType { translate, rotate, hinge };

struct MotionSpec {
  int line = kFromDefault;
  MotionType type = MotionType::translate;
  Sourced<Vec3> velocity;     // translate: m/s
  Sourced<Vec3> axis_point;   // rotate, hinge: m
  Sourced<Vec3> axis;         // rotate, hinge: unit length
  Sourced<double> rad_per_s;  // rotate (given as rpm or rad_per_s)
  Sourced<double> ramp;       // rotate: s from rest to full speed
  Sourced<double> angle_deg;  // hinge: total swing
  Sourced<double> duration;   // hinge: s
  Sourced<double> start;      // s
  Sourced<double> stop;       // s; +inf = never (hinge: start + duration)
};

struct BodySpec {
  int line = kFromDefault;
  Sourced<std::string> name;
  Sourced<std::filesystem::path> mesh;  // resolved against the case file's folder; exists
  Sourced<LengthUnit> unit;
  Sourced<std::string> material;
  int material_index = -1;
  TransformSpec transform;
  Sourced<double> flat_angle_deg;  // neighbouring triangles closer than this count as one surface
  std::vector<MotionSpec> motions;
};

enum class DistributionType { fixed, uniform, normal, sieve };

struct SizeDistribution {  // particle diameters, m
  DistributionType type = DistributionType::fixed;
  double diameter = 0.0;        // fixed
  double min = 0.0, max = 0.0;  // uniform, normal (truncation), sieve (first and last size)
  double mean = 0.0, sd = 0.0;  // normal
  std::vector<double> sizes;    // sieve: ascending sieve openings
  std::vector<double> passing;  // sieve: cumulative mass fraction passing each size
};

enum class RegionType { box, cylinder, inside };

struct RegionSpec {
  RegionType type = RegionType::box;
  Box box;                            // box
  Vec3 base = Vec3::Zero();           // cylinder: centre of the base disc
  Vec3 axis = Vec3::UnitZ();          // cylinder: unit length
  double radius = 0.0, height = 0.0;  // cylinder
  std::string body;                   // inside
  int body_index = -1;                // inside
  std::optional<Box> clip;            // inside: optional box the region is cut to
};

struct FillSpec {
  int line = kFromDefault;
  Sourced<std::string> name;
  Sourced<std::string> material;
  int material_index = -1;
  Sourced<SizeDistribution> size;
  std::optional<Sourced<std::int64_t>> count;  // exactly one of count and mass
  std::optional<Sourced<double>> mass;         // kg
  Sourced<RegionSpec> region;
  Sourced<double> start;                // s
  std::optional<Sourced<double>> rate;  // particles/s; empty = all at once
  Sourced<Vec3> velocity;               // m/s
  Sourced<std::string> packing;         // "lattice" (jittered loose lattice) or "random"
};

struct ParticleSpec {
  int line = kFromDefault;     // line in the case file, or in `file`
  std::filesystem::path file;  // the CSV it came from; empty for [[particles]] entries
  std::string material;
  int material_index = -1;
  double diameter = 0.0;  // m
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();  // rad/s
};

struct OutputSpec {
  Sourced<std::string> directory;
  std::optional<Sourced<double>> every;  // s; exactly one of every and every_steps
  std::optional<Sourced<std::int64_t>> every_steps;
  std::optional<Sourced<double>> checkpoint_every;  // s; empty = only at the end or on failure
  Sourced<std::vector<std::string>> fields;
};

struct CameraSpec {
  std::string preset;  // "iso", "front", "side", "top"; empty when eye/target/up are given
  Vec3 eye = Vec3::Zero(), target = Vec3::Zero(), up = Vec3::UnitZ();
  double fov_deg = 0.0;
};

struct PlaneSpec {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit length
};

enum class ColorBy { material, speed, moisture };

struct RenderSpec {
  Sourced<bool> enabled;
  Sourced<std::int64_t> every;  // output frames per rendered frame
  Sourced<std::int64_t> width, height;
  Sourced<CameraSpec> camera;
  Sourced<ColorBy> color_by;
  std::optional<Sourced<PlaneSpec>> cut_plane;
  Sourced<double> body_opacity;
};

enum class AnalysisType { angle_of_repose, sampler_smh, mixing_index, kinetic_energy, body_load };
enum class AnalysisAt { end, every_frame };

struct AnalysisSpec {
  int line = kFromDefault;
  Sourced<AnalysisType> type;
  Sourced<std::string> name;
  Sourced<AnalysisAt> at;
  Options options;  // defined by the analysis library
};

struct CaseSpec {
  std::filesystem::path source_file;   // as given to load_case
  std::filesystem::path case_dir;      // folder relative paths are resolved against
  std::vector<std::string> overrides;  // the --set PATH=VALUE arguments, in order
  Sourced<std::string> name;
  Sourced<std::string> description;
  SimulationSpec simulation;
  std::vector<MaterialSpec> materials;
  std::vector<InteractionSpec> interactions;
  ModelSpec model;
  std::vector<WallSpec> walls;
  std::vector<BodySpec> bodies;
  std::vector<FillSpec> fills;
  std::vector<ParticleSpec> particles;
  OutputSpec output;
  RenderSpec render;
  std::vector<AnalysisSpec> analyses;
  std::string case_text;  // the file after overrides, re-serialised as TOML
  // Every value with its default, canonical types, sorted keys and the content hashes of the
  // mesh and particle files; without name, description and output.directory.
  std::string normalised_text;

  // FNV-1a hash of normalised_text as 16 hex digits: the same for the same run.
  std::string fingerprint() const { return fingerprint_; }
  // The same over [[materials]], [[interactions]] and [model] only: the contact model and its
  // parameters, for ledgers that compare models across runs of different set-ups.
  std::string model_fingerprint() const { return model_fingerprint_; }
  // Index into materials, or -1.
  int material_index(std::string_view material_name) const noexcept;
  // The [[interactions]] entry of two materials (either order), or nullptr.
  const InteractionSpec* interaction(int material_a, int material_b) const noexcept;
  // An InputError for a value of this spec found wrong later (e.g. by the core); `line` is a
  // Sourced line, `key` a key path such as "materials[sand].density".
  InputError error_at(int line, const std::string& key, const std::string& message) const;

  std::string fingerprint_;  // set by load_case and parse_case
  std::string model_fingerprint_;
};

// Reads, overrides (--set PATH=VALUE, applied before validation) and validates a case file.
// Throws InputError. Extra interaction keys and effect options are checked by
// validate_effects (effect_schema.hpp), which the overload taking a schema also runs.
CaseSpec load_case(const std::filesystem::path& file,
                   const std::vector<std::string>& overrides = {});
// The same for TOML text; `file` names it in messages and its folder resolves relative paths.
CaseSpec parse_case(std::string_view toml_text, const std::filesystem::path& file,
                    const std::vector<std::string>& overrides = {});

}  // namespace wetmix::casefile
