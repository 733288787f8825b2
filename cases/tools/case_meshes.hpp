// Every mesh of every shipped case, built from named dimensions. The
// generator writes them as binary STL (metres) next to each case.toml; the
// test in tests/cases rebuilds them and compares with the committed files.
#pragma once

#include <filesystem>
#include <vector>

#include "cases/tools/mesh_pieces.hpp"

namespace wetmix::cases {

// --- Angle-of-repose cylinder (paper §3.2.1 and §4: "a cylinder with a diameter of 104 mm and a
// height of 150 mm ... placed on a slab", lifted at 200 mm/s).
inline constexpr double kReposeTubeInnerRadius = 0.104 / 2;  // paper: diameter 104 mm
inline constexpr double kReposeTubeHeight = 0.150;           // paper: height 150 mm
// Not in the paper: a few mm as a lab tube has; only the inner face touches the fill.
inline constexpr double kReposeTubeWall = 0.003;
// 96 sides: the inner polygon's facet midpoints lie R(1 - cos(π/96)) = 28 µm inside the circle.
inline constexpr int kReposeTubeFacets = 96;
// The sand probe's tube (cases/repose_sand/probe.toml): half the paper's, so H/R stays 2.9 and an
// eighth of the grains fill it; 48 sides keep the facet width (3.4 mm) of the full tube.
inline constexpr double kReposeProbeTubeInnerRadius = kReposeTubeInnerRadius / 2;
inline constexpr double kReposeProbeTubeHeight = kReposeTubeHeight / 2;
inline constexpr int kReposeProbeTubeFacets = kReposeTubeFacets / 2;

// --- Mixer (the paper gives no dimensions; cases/mixer/README.md explains the choice): a
// horizontal single-shaft paddle drum, 250 mm × 300 mm, 14.7 L, that 2144 pebbles and 19 862
// sand grains fill to ~38 % of its volume.
inline constexpr double kMixerDrumRadius = 0.125;
inline constexpr double kMixerDrumLength = 0.300;
inline constexpr int kMixerDrumFacets = 64;  // 5.6° per facet, as the geometry tests' drum
// Discharge opening: 8 facets (45°) centred on the bottom, facets 44..51 span 247.5°..292.5°
// (−112.5°..−67.5° from +x towards +z), chord 2R sin 22.5° = 95.7 mm, 200 mm of the 300 mm length.
inline constexpr int kMixerOpeningFirstFacet = 44;
inline constexpr int kMixerOpeningFacets = 8;
inline constexpr double kMixerOpeningHalfLength = 0.100;
inline constexpr double kMixerShaftRadius = 0.020;  // a 40 mm shaft
// Blades leave more than one 12 mm pebble of clearance to the drum (no pebble wedges between a
// blade and the wall): the tilted blade's corners reach 109.5 mm from the axis, 15.3 mm inside
// the facet midpoints (124.85 mm), and 135.8 mm along it, 14.2 mm from the end discs.
inline constexpr double kMixerBladeOuterRadius = 0.107;
inline constexpr double kMixerBladeHeight = 0.030;  // radial extent of a blade
inline constexpr double kMixerBladeWidth = 0.060;   // 5 pebble diameters
inline constexpr double kMixerBladeThickness = 0.006;
inline constexpr double kMixerArmSection = 0.012;
// Arm stations at the middles of the drum's four quarters (±37.5 mm, ±112.5 mm).
inline constexpr double kMixerArmStations[4] = {-0.1125, -0.0375, 0.0375, 0.1125};
// Sampler (paper §3.2.2: 20 cells over 612 mm × 610 mm, Figure 6), centred under the opening.
inline constexpr double kSamplerSizeX = 0.612, kSamplerSizeY = 0.610;
inline constexpr int kSamplerCellsX = 4, kSamplerCellsY = 5;
// Floor 275 mm below the drum's bottom: below the swung-open door (lowest ~ −0.21 m).
inline constexpr double kSamplerFloorZ = -0.400;
inline constexpr double kSamplerWallHeight = 0.080;  // not in the paper; holds a 5 cm heap

// --- Quickstart: a small closed paddle drum, 140 mm × 140 mm (2.2 L), for a two-minute run.
inline constexpr double kQuickDrumRadius = 0.070;
inline constexpr double kQuickDrumLength = 0.140;
inline constexpr double kQuickShaftRadius = 0.010;
// Blade corners reach 56.2 mm from the axis: 13.7 mm clearance to the facet midpoints (69.9 mm),
// more than a pebble.
inline constexpr double kQuickBladeOuterRadius = 0.054;
inline constexpr double kQuickBladeHeight = 0.016;
inline constexpr double kQuickBladeWidth = 0.040;
inline constexpr double kQuickBladeThickness = 0.004;
inline constexpr double kQuickArmSection = 0.008;
inline constexpr double kQuickArmStations[2] = {-0.035, 0.035};  // middles of the two halves

DrumShape mixer_drum_shape();
ShaftShape mixer_shaft_shape();
SamplerShape mixer_sampler_shape();
DrumShape quickstart_drum_shape();
ShaftShape quickstart_shaft_shape();

struct CaseMesh {
  std::filesystem::path relative_path;  // relative to cases/
  geometry::TriangleMesh mesh;          // metres
};

// Every mesh the shipped cases read, in a fixed order.
std::vector<CaseMesh> case_meshes();

}  // namespace wetmix::cases
