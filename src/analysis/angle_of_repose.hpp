#pragma once
// Angle of repose of a 3-D heap resting on a horizontal floor, by sector-wise flank fits of the
// heap's top surface (physics.md §7, after the lethe sandpile post-processing generalised to 3-D).

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "analysis/particle_arrays.hpp"

namespace wetmix::analysis {

enum class HeapAxis {
  centroid,  // horizontal centroid of the selected particles (robust on flat deposits)
  apex,      // horizontal position of the particle whose top is highest
  fixed,     // AngleOfReposeOptions::axis_xy
};

// Which particles a (sector, radial bin) cell holds.
enum class SectorShape {
  // A strip of width strip_width along the sector's centre line: every bin has the same
  // footprint, so the highest particle in it is equally close to the surface at every r.
  strip,
  // The whole wedge: each particle is in exactly one sector, but a bin's area grows with r, so
  // outer bins find particles closer to a loose surface and the fitted flank comes out flatter
  // (0.2–0.55° low on random loose cones of 45–10°, unbiased where grains rest on the surface).
  wedge,
};

struct AngleOfReposeOptions {
  int sectors = 16;        // azimuthal sectors (physics.md §7: 8–36)
  double bin_width = 0.0;  // radial bin width [m]; 0 = mean particle diameter
  SectorShape shape = SectorShape::strip;
  double strip_width = 0.0;         // [m]; 0 = three bin widths
  double flank_min_fraction = 0.2;  // flank window, as fractions of the base radius:
  double flank_max_fraction = 0.8;  //   drops the rounded apex and the spread toe
  double floor_z = 0.0;             // floor height [m]
  std::vector<int> materials;       // materials that form the heap; empty = all
  int min_particles_per_bin = 1;    // bins with fewer particles give no surface point
  // A surface point lower than both radial neighbours and this many mean diameters below the
  // line through them is a hole (its bin caught no surface grain, only one beneath) and stays
  // out of the fits. 0 keeps every point.
  double hole_depth_diameters = 0.5;
  double base_radius_quantile = 0.99;  // base radius holds this fraction of the particles
  // When ≥ 0: only particles joined to the floor by chains of touching particles (within this
  // gap, in mean diameters) form the heap; grains carried up on the lifted tube or stuck to its
  // wall are left out. < 0 keeps every particle.
  double support_gap_diameters = -1.0;
  HeapAxis axis = HeapAxis::centroid;
  Eigen::Vector2d axis_xy = Eigen::Vector2d::Zero();  // used when axis == fixed
  int min_points_per_sector = 3;                      // flank points a sector needs for its own fit
  double min_fitted_sector_fraction = 0.5;            // fewer fitted sectors: not usable
  double min_flank_drop_diameters = 0.5;              // flank must drop this many diameters …
  double min_flank_drop_height_fraction = 0.25;       // … and this fraction of the heap height
  double min_r_squared = 0.5;                         // pooled flank fit quality needed
};

// Top of the highest particle in one (sector, radial bin) cell, relative to the floor.
struct SurfacePoint {
  int sector = 0;
  double r = 0.0;  // horizontal distance of that particle's centre from the axis [m]
  double z = 0.0;  // its top, z + R − floor_z [m]
  bool in_flank = false;
  bool hole = false;  // see AngleOfReposeOptions::hole_depth_diameters
};

struct SectorFit {
  int sector = 0;
  int flank_points = 0;
  bool fitted = false;  // enough flank points for a line fit
  double angle_deg = 0.0;
  double r_squared = 0.0;
};

struct AngleOfReposeResult {
  bool usable = false;
  std::string reason;             // why not usable (empty when usable); one line
  double angle_deg = 0.0;         // mean of the fitted sectors' angles
  double angle_spread_deg = 0.0;  // sample standard deviation over fitted sectors
  double pooled_angle_deg = 0.0;  // one fit through every flank point
  double pooled_r_squared = 0.0;
  double height = 0.0;                          // highest particle top above the floor [m]
  double base_radius = 0.0;                     // run-out radius by base_radius_quantile [m]
  double crude_angle_deg = 0.0;                 // atan(2H/D) = atan(H/base_radius)
  double flank_drop = 0.0;                      // tan(angle)·(flank window width) [m]
  double flank_r_min = 0.0, flank_r_max = 0.0;  // flank window [m]
  double bin_width = 0.0;                       // radial bin width used [m]
  double strip_width = 0.0;                     // strip width used [m] (0 for wedges)
  double mean_diameter = 0.0;                   // of the selected particles [m]
  Eigen::Vector2d axis_xy = Eigen::Vector2d::Zero();
  int particles_used = 0;
  int particles_unsupported = 0;  // left out by support_gap_diameters
  int fitted_sectors = 0;
  int holes = 0;  // surface points dropped as holes
  std::vector<SectorFit> sectors;
  std::vector<SurfacePoint> surface;
};

// Throws InputError if an option is out of range (analyses call it first).
void validate(const AngleOfReposeOptions& options);

// Throws InputError (key "angle_of_repose.<option>") for invalid options or arrays.
// Needs positions and radii; materials when options.materials is not empty.
AngleOfReposeResult angle_of_repose(const ParticleArrays& particles,
                                    const AngleOfReposeOptions& options = {});

void to_json(nlohmann::json& out, const AngleOfReposeOptions& options);
void to_json(nlohmann::json& out, const AngleOfReposeResult& result);

}  // namespace wetmix::analysis
