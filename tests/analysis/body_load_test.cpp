// The body-load means over a window of frames, by hand, and the options' refusals.

#include "analysis/body_load.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/input_error.hpp"

namespace wetmix::analysis {
namespace {

std::vector<BodyLoadSample> four_frames() {
  std::vector<BodyLoadSample> s;
  const double power[] = {1.0, 2.0, 4.0, 8.0};
  for (int k = 0; k < 4; ++k)
    s.push_back({static_cast<double>(k), Eigen::Vector3d(k, 0.0, -10.0),
                 Eigen::Vector3d(0.0, 2.0 * k, 0.0), power[k]});
  return s;
}

std::string key_of(const nlohmann::json& options) {
  try {
    body_load_options(options);
  } catch (const InputError& e) {
    return e.key();
  }
  return "";
}

}  // namespace

// Frames at t = 1 and 2 s: power (2 + 4)/2 = 3 W, sd √((1 + 1)/1) = √2; force (1.5, 0, −10),
// torque (0, 3, 0). Both ends of the window count.
TEST(BodyLoad, MeansOverTheWindowByHand) {
  const auto samples = four_frames();
  const BodyLoadMeans m = body_load_means(samples, 1.0, 2.0);
  EXPECT_EQ(m.samples, 2);
  EXPECT_DOUBLE_EQ(m.power, 3.0);
  ASSERT_TRUE(m.power_sd);
  EXPECT_DOUBLE_EQ(*m.power_sd, std::sqrt(2.0));
  EXPECT_EQ(m.force, Eigen::Vector3d(1.5, 0.0, -10.0));
  EXPECT_EQ(m.torque, Eigen::Vector3d(0.0, 3.0, 0.0));
  const BodyLoadMeans all = body_load_means(samples, 0.0, INFINITY);
  EXPECT_EQ(all.samples, 4);
  EXPECT_DOUBLE_EQ(all.power, 15.0 / 4.0);
}

TEST(BodyLoad, OneFrameHasNoSpreadAndNoneHasNoMean) {
  const auto samples = four_frames();
  const BodyLoadMeans one = body_load_means(samples, 2.5, 3.5);
  EXPECT_EQ(one.samples, 1);
  EXPECT_DOUBLE_EQ(one.power, 8.0);
  EXPECT_FALSE(one.power_sd);
  const nlohmann::json none = body_load_means(samples, 5.0, 6.0);
  EXPECT_EQ(none["samples"], 0);
  EXPECT_TRUE(none["power"].is_null());
}

TEST(BodyLoad, SampleRoundTripsThroughJson) {
  const BodyLoadSample s = four_frames()[3];
  const nlohmann::json j = s;
  const BodyLoadSample back = sample_from_json(3.0, j);
  EXPECT_EQ(back.time, 3.0);
  EXPECT_EQ(back.force, s.force);
  EXPECT_EQ(back.torque, s.torque);
  EXPECT_EQ(back.power, s.power);
}

TEST(BodyLoad, BadOptionsNameTheirKey) {
  EXPECT_EQ(key_of({{"body", "shaft"}}), "");
  EXPECT_EQ(key_of(nlohmann::json::object()), "body_load.body");
  EXPECT_EQ(key_of({{"body", 3}}), "body_load.body");
  EXPECT_EQ(key_of({{"body", "shaft"}, {"from", -1.0}}), "body_load.from");
  EXPECT_EQ(key_of({{"body", "shaft"}, {"from", 2.0}, {"to", 2.0}}), "body_load.to");
  EXPECT_EQ(key_of({{"body", "shaft"}, {"axis", {0, 1, 0}}}), "body_load.axis");
  const BodyLoadOptions o = body_load_options({{"body", "shaft"}, {"from", 0.5}, {"to", 2.0}});
  EXPECT_EQ(o.body, "shaft");
  EXPECT_EQ(o.from, 0.5);
  EXPECT_EQ(o.to, 2.0);
}
}  // namespace wetmix::analysis
