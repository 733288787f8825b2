// The load the particles put on each body, as particles.h5 records it per frame
// (docs/outputs.md): a ball resting on a plate presses it with its weight, whose torque
// about the origin is x_contact × F; when the plate lifts it by a rotation about a distant
// axis, the power is F·v(contact) = −m g Ω a with a the contact's distance from the axis —
// the ω·τ part of P = F·v(0) + ω·τ carries the ball's offset from the origin. And a settled
// charge in the quickstart's drum: the bodies carry its weight (momentum balance).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

#include "io/frame_reader.hpp"
#include "run_support.hpp"

using namespace wetmix::testing;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81, kDensity = 2500.0, kRadius = 0.005;
constexpr double kX = 0.01, kY = 0.02;  // the ball's position over the plate
constexpr double kOmega = 0.05, kAxisY = -1.0;

double ball_weight() {
  return kDensity * 4.0 / 3.0 * kPi * std::pow(kRadius, 3) * kG;
}

// A 0.1 m square plate at z = 0 (two triangles, normal +z), a 10 mm ball 0.1 mm above it.
// With `lift`, the plate turns about the x-parallel axis through y = −1 m from t = 0.1 s at
// Ω = 0.05 rad/s: near the ball it rises at Ω (y + 1 m) and tilts by 0.01 rad in 0.2 s.
fs::path write_case(const fs::path& dir, bool lift) {
  fs::create_directories(dir);
  std::ofstream(dir / "plate.stl") << "solid plate\n"
                                      "facet normal 0 0 1\nouter loop\n"
                                      "vertex -0.05 -0.05 0\nvertex 0.05 -0.05 0\n"
                                      "vertex 0.05 0.05 0\nendloop\nendfacet\n"
                                      "facet normal 0 0 1\nouter loop\n"
                                      "vertex -0.05 -0.05 0\nvertex 0.05 0.05 0\n"
                                      "vertex -0.05 0.05 0\nendloop\nendfacet\n"
                                      "endsolid plate\n";
  std::ofstream(dir / "case.toml")
      << "name = \"ball_on_plate\"\n[simulation]\nduration = 0.3\ntimestep = 1.0e-5\n"
         "gravity = [0.0, 0.0, -9.81]\nthreads = 1\n"
         "[[materials]]\nname = \"ball\"\ndensity = 2500.0\nshear_modulus = 1.0e7\n"
         "poisson_ratio = 0.25\n"
         "[[materials]]\nname = \"steel\"\ndensity = 7850.0\nshear_modulus = 8.0e10\n"
         "poisson_ratio = 0.3\n"
         "[[interactions]]\nmaterials = [\"ball\", \"ball\"]\nrestitution = 0.3\n"
         "static_friction = 0.5\nrolling_friction = 0.1\n"
         "[[interactions]]\nmaterials = [\"ball\", \"steel\"]\nrestitution = 0.3\n"
         "static_friction = 0.5\nrolling_friction = 0.1\n"
         "[model]\neffects = [\"hertz_mindlin\", \"rolling_friction\"]\n"
         "[[bodies]]\nname = \"plate\"\nmesh = \"plate.stl\"\nmaterial = \"steel\"\n"
      << (lift ? "[[bodies.motion]]\ntype = \"rotate\"\naxis_point = [0.0, -1.0, 0.0]\n"
                 "axis = [1.0, 0.0, 0.0]\nrad_per_s = 0.05\nstart = 0.1\n"
               : "")
      << "[[particles]]\nmaterial = \"ball\"\ndiameter = 0.01\nposition = [0.01, 0.02, 0.0051]\n"
         "velocity = [0.0, 0.0, 0.0]\n"
         "[output]\nevery = 0.1\n[render]\nenabled = false\n"
         "[[analysis]]\ntype = \"body_load\"\nname = \"plate_load\"\nbody = \"plate\"\n"
         "from = 0.2\n";
  return dir / "case.toml";
}

struct BallOnPlate {
  wetmix::io::FrameReader frames;
  nlohmann::json load;  // summary.json's body_load entry
};

BallOnPlate run_ball_on_plate(const std::string& name, bool lift) {
  const auto dir = scratch_dir(name);
  const auto case_file = write_case(dir, lift);
  const auto r = run_wetmix(
      "run '" + case_file.string() + "' --quiet --output '" + (dir / "out").string() + "'", dir);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  return {wetmix::io::FrameReader(dir / "out"),
          read_json(dir / "out" / "summary.json")["plate_load"]};
}

}  // namespace

TEST(BodyLoads, ARestingBallPressesThePlateWithItsWeight) {
  const auto run = run_ball_on_plate("loads_rest", false);
  const auto& frames = run.frames;
  ASSERT_EQ(frames.frame_count(), 4u);  // t = 0, 0.1, 0.2, 0.3 s
  EXPECT_FALSE(frames.read(0).bodies.at("plate").load) << "no force before the first step";
  const auto last = frames.read(3).bodies.at("plate");
  ASSERT_TRUE(last.load);
  const double w = ball_weight();
  EXPECT_NEAR(last.load->force.z() / -w, 1.0, 1e-6);
  EXPECT_NEAR(last.load->force.head<2>().norm() / w, 0.0, 1e-9);
  // τ = x × F with x = (0.01, 0.02, ~0) and F = (0, 0, −w): (0.02 F_z, −0.01 F_z, 0).
  const double fz = last.load->force.z();
  EXPECT_NEAR(last.load->torque.x(), kY * fz, 1e-9 * w);
  EXPECT_NEAR(last.load->torque.y(), -kX * fz, 1e-9 * w);
  EXPECT_NEAR(last.load->torque.z(), 0.0, 1e-9 * w);
  EXPECT_EQ(last.load->power, 0.0);  // the plate does not move
  // The body_load analysis: the frames at 0.2 and 0.3 s, the same loads.
  EXPECT_EQ(run.load["mean"]["samples"], 2);
  EXPECT_NEAR(run.load["mean"]["force"][2].get<double>() / -w, 1.0, 1e-6);
  EXPECT_EQ(run.load["mean"]["power"].get<double>(), 0.0);
  EXPECT_EQ(run.load["power"].get<double>(), 0.0);
  EXPECT_EQ(run.load["series"]["time"].size(), 4u);
  EXPECT_TRUE(run.load["series"]["value"][0].is_null());  // t = 0: no force yet
}

TEST(BodyLoads, ThePowerOfALiftingPlateIsTheWeightTimesTheContactsSpeed) {
  const auto run = run_ball_on_plate("loads_lift", true);
  const auto& frames = run.frames;
  ASSERT_EQ(frames.frame_count(), 4u);
  EXPECT_EQ(frames.read(1).bodies.at("plate").load->power, 0.0);  // t = 0.1 s: not yet turning
  const auto last = frames.read(3).bodies.at("plate");
  ASSERT_TRUE(last.load);
  // The contact lies a = y − y_axis from the axis and moves at Ω a along the plate's normal;
  // the normal force is the weight to cos(0.01 rad) and the centripetal Ω² a / g ≈ 3e-4.
  const double a = frames.read(3).positions[0].y() - kAxisY;
  const double expected = -ball_weight() * kOmega * a;
  EXPECT_NEAR(last.load->power / expected, 1.0, 1e-3);
  // Without its ω·τ part the power would miss the ball's 2 % offset from the origin's y.
  EXPECT_GT(std::abs(last.load->power / (-ball_weight() * kOmega * -kAxisY) - 1.0), 0.015);
  // The analysis's mean over the frames at 0.2 and 0.3 s, with a at the frame of 0.3 s (the
  // ball's y moves by 5e-5 of a in between).
  EXPECT_EQ(run.load["mean"]["samples"], 2);
  EXPECT_NEAR(run.load["mean"]["power"].get<double>() / expected, 1.0, 1e-3);
  EXPECT_EQ(run.load["power"].get<double>(), last.load->power);
}

// The quickstart's 250 pebbles and 2500 sand grains filled at once and left to settle, the
// shaft at rest: the drum and the shaft together carry the charge's weight, Σ F = −M g ẑ,
// to the charge's remaining acceleration (0.14 % at 0.3 and 0.6 s when this was written).
TEST(BodyLoads, TheBodiesCarryTheWeightOfASettledCharge) {
  const auto dir = scratch_dir("loads_quickstart");
  const auto r = run_wetmix(
      "run " + (source_dir() / "cases/quickstart/case.toml").string() +
          " --quiet --threads 1 --output '" + (dir / "out").string() +
          "' --set simulation.duration=0.6 --set fill.sand.start=0.05"
          " --set output.every=0.3 --set render.enabled=false"
          " --set bodies.shaft.motion.0.start=10.0 --set bodies.shaft.motion.0.stop=11.0",
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const wetmix::io::FrameReader frames(dir / "out");
  const auto last = frames.read(frames.frame_count() - 1);
  ASSERT_NEAR(last.time, 0.6, 1e-4);  // within half a step of 55 µs
  // Densities of cases/quickstart/case.toml, by the material order of the file.
  const std::map<std::string, double> density = {{"pebble", 2680.0}, {"sand", 2500.0}};
  double mass = 0.0;
  for (std::size_t i = 0; i < last.radii.size(); ++i)
    mass += density.at(frames.materials()[last.materials[i]]) * 4.0 / 3.0 * kPi *
            std::pow(last.radii[i], 3);
  ASSERT_EQ(last.radii.size(), 2750u);
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const auto& [name, body] : last.bodies) {
    ASSERT_TRUE(body.load) << name;
    total += body.load->force;
  }
  const double weight = mass * kG;
  EXPECT_NEAR(total.z() / -weight, 1.0, 0.005) << total.transpose() << " N, weight " << weight;
  EXPECT_LT(total.head<2>().norm() / weight, 0.005);
}
