// scripts/long_run_report.py, the figures a run carried across sessions closes with
// (long_runs/README.md): its totals and S_mh by hand on a made-up run, and its series read
// from the checkpoint (plain and xz-packed) equal to those of the run's own summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "run_support.hpp"

using namespace wetmix::testing;
namespace fs = std::filesystem;

namespace {

// Runs the report on FOLDER with --json; the parsed output, or null when it failed.
nlohmann::json report(const fs::path& folder, const std::string& args = "") {
  const fs::path out = folder.parent_path() / (folder.filename().string() + "_report.json");
  const std::string cmd = "/usr/bin/python3 '" +
                          (source_dir() / "scripts/long_run_report.py").string() + "' '" +
                          folder.string() + "' --json " + args + " > '" + out.string() + "'";
  if (std::system(cmd.c_str()) != 0) return nullptr;
  return read_json(out);
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

const char* kSegments =
    "date,commit,cpu,threads,t_from_s,t_to_s,steps,wall_s,steps_per_s,particles_at_end,status\n"
    "2026-12-22,aaaaaaa,AMD EPYC,2,0,1.5,1000,10,100,100,interrupted\n"
    "2026-12-22,bbbbbbb,AMD EPYC,2,1.5,2.0,3000,20,150,200,finished\n";

}  // namespace

// Totals: 4000 steps in 30 s; particle-steps (1000·100 + 3000·200)/30. The sampler's cells
// X = 0.2, 0.4, 0.6, 0.8 (5, 50, 500, 5000 grains) and one empty: S_mh (paper eq. 13, the
// sample standard deviation) over ≥ 1 grain √(0.2/3), ≥ 10: 0.2, ≥ 100: √0.02, ≥ 1000: one
// cell, none.
TEST(LongRunReport, TotalsAndSamplerSmhAsByHand) {
  const fs::path dir = scratch_dir("report_hand") / "run";
  fs::create_directories(dir);
  write(dir / "segments.csv", kSegments);
  nlohmann::json cells = nlohmann::json::array();
  const double x[] = {0.2, 0.4, 0.6, 0.8};
  const int n[] = {5, 50, 500, 5000};
  for (int k = 0; k < 4; ++k) cells.push_back({{"particles", n[k]}, {"pebble_mass_ratio", x[k]}});
  cells.push_back({{"particles", 0}, {"pebble_mass_ratio", nullptr}});
  nlohmann::json series = {{"time", {0.0, 0.5, 0.9995, 1.5, 2.0}},
                           {"value", nlohmann::json::array()}};
  for (double s : {0.3, 0.25, 0.2, 0.15, 0.1}) series["value"].push_back({{"smh", s}});
  nlohmann::json summary = {{"status", "completed"},
                            {"sampler_smh",
                             {{"smh", 0.25},
                              {"cells_used", 4},
                              {"particles_inside", 5555},
                              {"particles_outside", 7},
                              {"cells", cells}}},
                            {"mixing_index", {{"smh", 0.1}, {"series", series}}}};
  write(dir / "summary.json", summary.dump());
  const auto r = report(dir);
  ASSERT_FALSE(r.is_null());
  EXPECT_EQ(r["totals"]["steps"], 4000);
  EXPECT_DOUBLE_EQ(r["totals"]["wall_s"].get<double>(), 30.0);
  EXPECT_NEAR(r["totals"]["particle_steps_per_s"].get<double>(), 700000.0 / 30.0, 1e-9);
  EXPECT_EQ(r["totals"]["status"], "finished");
  const auto& by = r["sampler"]["by_min_particles"];
  ASSERT_EQ(by.size(), 4u);
  EXPECT_EQ(by[0]["cells"], 4);
  EXPECT_NEAR(by[0]["smh"].get<double>(), std::sqrt(0.2 / 3.0), 1e-12);
  EXPECT_NEAR(by[1]["smh"].get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(by[2]["smh"].get<double>(), std::sqrt(0.02), 1e-12);
  EXPECT_TRUE(by[3]["smh"].is_null());
  // One point a second: 0, 0.9995 (within a thousandth of the mark), 2.0.
  const auto& mi = r["mixing_index"];
  ASSERT_EQ(mi.size(), 3u);
  EXPECT_DOUBLE_EQ(mi[1][0].get<double>(), 0.9995);
  EXPECT_DOUBLE_EQ(mi[2][1].get<double>(), 0.1);
}

// A run not yet finished has its series only in the checkpoint's run state.
TEST(LongRunReport, SeriesFromTheCheckpointEqualTheSummarys) {
  const fs::path dir = scratch_dir("report_checkpoint");
  const fs::path run = dir / "run";
  const auto r = run_wetmix("run " + (source_dir() / "cases/quickstart/case.toml").string() +
                                " --output '" + run.string() +
                                "' --quiet --threads 1 --set simulation.duration=0.3"
                                " --set fill.sand.start=0.05 --set output.every=0.05"
                                " --set render.enabled=false",
                            dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const auto summary = read_json(run / "summary.json");
  for (const bool packed : {false, true}) {
    const fs::path keep = dir / (packed ? "packed" : "plain");
    fs::create_directories(keep);
    write(keep / "segments.csv", kSegments);
    fs::copy_file(run / "checkpoint.h5", keep / "checkpoint.h5");
    const std::string xz = "xz '" + (keep / "checkpoint.h5").string() + "'";
    if (packed) {
      ASSERT_EQ(std::system(xz.c_str()), 0);
    }
    const auto rep = report(keep, "--every 0");
    ASSERT_FALSE(rep.is_null()) << keep;
    const auto& times = summary["mixing_index"]["series"]["time"];
    const auto& values = summary["mixing_index"]["series"]["value"];
    const auto& got = rep["mixing_index"];
    ASSERT_EQ(got.size(), times.size()) << keep;
    for (std::size_t k = 0; k < times.size(); ++k) {
      EXPECT_EQ(got[k][0], times[k]);
      EXPECT_EQ(got[k][1], values[k]["smh"]);
    }
    EXPECT_FALSE(rep.contains("sampler"));
  }
}
