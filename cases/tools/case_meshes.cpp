#include "cases/tools/case_meshes.hpp"

namespace wetmix::cases {
namespace {

// Two opposite arms per station, stations turned 90° from each other. With the shaft turning at
// positive rpm about +y, a blade tilted by +45° pushes towards +y: the stations at y < 0 push
// towards the middle (over the opening), those at y > 0 by −45° likewise.
std::vector<PaddleArm> paired_arms(const double* stations, int count) {
  std::vector<PaddleArm> arms;
  for (int i = 0; i < count; ++i) {
    const double tilt = stations[i] < 0 ? 45.0 : -45.0;
    const double phase = 90.0 * (i % 2);
    arms.push_back({stations[i], phase, tilt});
    arms.push_back({stations[i], phase + 180.0, tilt});
  }
  return arms;
}

ShaftShape shaft_shape(double shaft_radius, double length, double blade_outer, double blade_height,
                       double blade_width, double blade_thickness, double arm_section) {
  ShaftShape s;
  s.shaft_radius = shaft_radius;
  s.length = length;
  s.shaft_facets = 32;
  s.arm_inner_radius = 0.6 * shaft_radius;  // the bar starts inside the shaft
  s.arm_section = arm_section;
  s.blade_inner_radius = blade_outer - blade_height;
  s.blade_outer_radius = blade_outer;
  s.arm_outer_radius = s.blade_inner_radius + arm_section / 2;  // bar ends inside the blade
  s.blade_width = blade_width;
  s.blade_thickness = blade_thickness;
  return s;
}

}  // namespace

DrumShape mixer_drum_shape() {
  return {kMixerDrumRadius,        kMixerDrumLength,    kMixerDrumFacets,
          kMixerOpeningFirstFacet, kMixerOpeningFacets, kMixerOpeningHalfLength};
}

ShaftShape mixer_shaft_shape() {
  ShaftShape s =
      shaft_shape(kMixerShaftRadius, kMixerDrumLength, kMixerBladeOuterRadius, kMixerBladeHeight,
                  kMixerBladeWidth, kMixerBladeThickness, kMixerArmSection);
  s.arms = paired_arms(kMixerArmStations, 4);
  return s;
}

SamplerShape mixer_sampler_shape() {
  return {Vec3(-kSamplerSizeX / 2, -kSamplerSizeY / 2, kSamplerFloorZ),
          kSamplerSizeX,
          kSamplerSizeY,
          kSamplerCellsX,
          kSamplerCellsY,
          kSamplerWallHeight};
}

DrumShape quickstart_drum_shape() {
  return {kQuickDrumRadius, kQuickDrumLength, 64, 0, 0, 0.0};
}

ShaftShape quickstart_shaft_shape() {
  ShaftShape s =
      shaft_shape(kQuickShaftRadius, kQuickDrumLength, kQuickBladeOuterRadius, kQuickBladeHeight,
                  kQuickBladeWidth, kQuickBladeThickness, kQuickArmSection);
  s.arms = paired_arms(kQuickArmStations, 2);
  return s;
}

std::vector<CaseMesh> case_meshes() {
  const auto tube = annular_tube(kReposeTubeInnerRadius, kReposeTubeInnerRadius + kReposeTubeWall,
                                 kReposeTubeHeight, kReposeTubeFacets);
  std::vector<CaseMesh> out;
  out.push_back({"repose_pebble/tube.stl", tube});
  out.push_back({"repose_sand/tube.stl", tube});
  out.push_back(
      {"repose_sand/tube_probe.stl",
       annular_tube(kReposeProbeTubeInnerRadius, kReposeProbeTubeInnerRadius + kReposeTubeWall,
                    kReposeProbeTubeHeight, kReposeProbeTubeFacets)});
  out.push_back({"mixer/drum.stl", drum(mixer_drum_shape())});
  out.push_back({"mixer/door.stl", door_patch(mixer_drum_shape())});
  out.push_back({"mixer/shaft.stl", paddle_shaft(mixer_shaft_shape())});
  out.push_back({"mixer/sampler.stl", sampler(mixer_sampler_shape())});
  out.push_back({"quickstart/drum.stl", drum(quickstart_drum_shape())});
  out.push_back({"quickstart/shaft.stl", paddle_shaft(quickstart_shaft_shape())});
  return out;
}

}  // namespace wetmix::cases
