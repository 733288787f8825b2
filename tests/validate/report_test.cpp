// Reports and plots of a hand-made comparison over the paper's pebble measurements (Table 1)
// with its EDEM values (Table 7) as the peer.
#include "validate/report.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "case/input_error.hpp"
#include "validate/peer.hpp"
#include "validate/plots.hpp"

using namespace wetmix::validate;
namespace fs = std::filesystem;

namespace {

const fs::path kCase = fs::path(WETMIX_SOURCE_DIR) / "cases/repose_pebble";

// The measured points with every simulated replicate 10 % above the measured mean.
Comparison pebble_comparison() {
  Comparison c;
  c.tolerance = 0.05;
  c.condition_paths = {"materials.pebble.moisture"};
  c.condition_columns = {"moisture"};
  for (const auto& m : read_measurements(kCase / "measurements.csv", {"moisture"}, "value")) {
    PointComparison p{m};
    p.replicates = {1.1 * m.measured.mean, 1.1 * m.measured.mean};
    c.points.push_back(p);
  }
  evaluate(c);
  return c;
}

}  // namespace

TEST(ValidateReport, PeerValuesMatchTheirRows) {
  Comparison c = pebble_comparison();
  attach_peer_values(c, kCase / "edem_table7.csv", "simulated_deg");
  ASSERT_TRUE(c.points[0].peer.has_value());
  EXPECT_DOUBLE_EQ(*c.points[0].peer, 15.51);  // Table 7, ω = 0
  EXPECT_DOUBLE_EQ(*c.points[1].peer, 18.19);  // ω = 0.001
  EXPECT_THROW(attach_peer_values(c, kCase / "edem_table7.csv", "no_column"),
               wetmix::casefile::InputError);
}

TEST(ValidateReport, FilesCarryTheVerdict) {
  Comparison c = pebble_comparison();
  attach_peer_values(c, kCase / "edem_table7.csv", "simulated_deg");
  c.points[0].regime = "pendular";
  EXPECT_EQ(c.failing_count(), static_cast<int>(c.points.size()));  // 10 % > 5 %
  const ReportContext ctx{"study.toml", "angle_of_repose.mean_deg", "hertz_mindlin", true, 6, 6};
  const std::string md = report_markdown(c, ctx);
  EXPECT_NE(md.find("| peer (EDEM) |"), std::string::npos);
  EXPECT_NE(md.find("15.51"), std::string::npos);
  EXPECT_NE(md.find("moisture=0 (CSV line 2): relative error 0.1000 > tolerance 0.05; "
                    "liquid-bridge regime: pendular"),
            std::string::npos)
      << md;
  const auto j = summary_json(c, ctx);
  EXPECT_NEAR(j["max_rel_error"].get<double>(), 0.1, 1e-12);
  EXPECT_EQ(j["failing_points"].size(), c.points.size());
  EXPECT_EQ(j["failing_points"][0]["regime"], "pendular");
  const std::string csv = comparison_csv(c);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "moisture,measured_mean,measured_sd,simulated_mean,simulated_sd,rel_error,pass");
}

TEST(ValidateReport, ComparisonPlotWithReferenceCurve) {
  const fs::path dir =
      fs::temp_directory_path() / ("wetmix_validate_plot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Comparison c = pebble_comparison();
  attach_peer_values(c, kCase / "edem_table7.csv", "simulated_deg");
  plot_comparison(dir, c, "angle_of_repose.mean_deg", ReferenceCurve::eq11);
  std::ifstream png(dir / "comparison.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_FALSE(fs::exists(dir / "comparison.png.tmp"));
  fs::remove_all(dir);
}

// Paper §3.1.2: the linear cohesion model is meant for pendular to capillary bridges; failing
// points in the slurry regime are counted and named as outside its range, others are not.
TEST(ValidateReport, FailingPointsAreCountedByRegimeAndSlurryIsNamed) {
  Comparison c = pebble_comparison();  // every point fails (10 % > 5 %)
  const ReportContext ctx{"study.toml", "angle_of_repose.mean_deg", "hertz_mindlin", false, 6, 6};
  for (auto& p : c.points) p.regime = "capillary";
  std::string md = report_markdown(c, ctx);
  EXPECT_NE(md.find(fmt::format("Failing points by liquid-bridge regime: capillary {}.",
                                c.points.size())),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("slurry regime"), std::string::npos) << md;
  c.points[0].regime = "pendular";
  c.points[c.points.size() - 1].regime = "slurry";
  c.points[c.points.size() - 2].regime = "slurry";
  md = report_markdown(c, ctx);
  EXPECT_NE(
      md.find(fmt::format("regime: pendular 1, capillary {}, slurry 2.", c.points.size() - 3)),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("2 failing points lie in the slurry regime"), std::string::npos) << md;
  const auto j = summary_json(c, ctx);
  EXPECT_EQ(j["failing_by_regime"]["slurry"], 2);
  EXPECT_EQ(j["failing_by_regime"]["pendular"], 1);
  c.points[c.points.size() - 1].replicates = {c.points[c.points.size() - 1].point.measured.mean};
  c.points[c.points.size() - 2].replicates = {c.points[c.points.size() - 2].point.measured.mean};
  evaluate(c);  // the two slurry points now pass: no sentence about the slurry
  EXPECT_EQ(report_markdown(c, ctx).find("slurry regime"), std::string::npos);
}
