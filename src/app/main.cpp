// The wetmix command line (design.md "Command line").
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "app/effect_schema.hpp"
#include "app/render_command.hpp"
#include "app/run_case.hpp"
#include "validate/compare_command.hpp"
#include "validate/diagnose_command.hpp"

namespace {

CLI::App* add_diagnose(CLI::App& cli, wetmix::validate::DiagnoseCommandOptions& o) {
  auto* cmd = cli.add_subcommand("diagnose", "find the physical effect a study's model lacks");
  cmd->add_option("study", o.study, "study.toml")->required();
  cmd->add_option("--jobs", o.diagnose.jobs, "parallel runs (default: all cores)");
  cmd->add_option("--threads", o.diagnose.threads,
                  "threads per run (default: the cores over the parallel runs)");
  cmd->add_option("--output", o.diagnose.output, "output directory (default: STUDY_DIR/diagnose)");
  cmd->add_option("--budget", o.diagnose.budget, "most runs to execute (default 2000)");
  cmd->add_option("--design-points", o.diagnose.design_points, "values per parameter (default 5)");
  cmd->add_option("--replicates", o.diagnose.replicates, "seeds per design point (default 1)");
  cmd->add_option("--refine-rounds", o.diagnose.refine_rounds, "refinement rounds (default 2)");
  cmd->add_option("--refine-top", o.diagnose.refine_top,
                  "candidates refined per round (default 3)");
  cmd->add_option("--criterion", o.criterion, "aic|bic (default aic)");
  cmd->add_option("--candidates", o.diagnose.candidates,
                  "only these candidates: ids, effect or parameter names (default: all)")
      ->delimiter(',');
  cmd->add_flag("--full-case", o.full_case, "rank with the full case, not the study's probe");
  cmd->add_flag("--apply", o.diagnose.apply, "write case.diagnosed.toml and study.diagnosed.toml");
  return cmd;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wetmix::app;
  CLI::App cli{"wetmix: DEM of wet and dry concrete aggregates in mixers"};
  cli.require_subcommand(1);

  RunOptions run;
  std::string output;
  auto* run_cmd = cli.add_subcommand("run", "run a case");
  run_cmd->add_option("case", run.case_file, "case.toml")->required();
  run_cmd->add_option("--set", run.overrides, "override PATH=VALUE (repeatable)");
  run_cmd->add_option("--output", output,
                      "output directory (default: the case's [output] directory)");
  run_cmd->add_flag("--resume", run.resume, "continue from OUTPUT/checkpoint.h5");
  run_cmd->add_option("--threads", run.threads, "threads (default: the case's)");
  run_cmd->add_flag("--quiet", run.quiet, "no progress lines");

  RenderOptions render;
  auto* render_cmd = cli.add_subcommand("render", "render a run's frames to PNG");
  render_cmd->add_option("input", render.input, "run directory or particles.h5")->required();
  render_cmd->add_option("--every", render.every, "render every K-th frame");
  render_cmd->add_option("--color-by", render.color_by, "material|speed|moisture");
  render_cmd->add_option("--camera", render.camera, "front|side|top|iso");
  render_cmd->add_option("--output", render.output, "output directory (default: INPUT/frames)");
  render_cmd->add_option("--size", render.size, "WIDTHxHEIGHT");
  render_cmd->add_flag("--video", render.video, "also write an mp4 when ffmpeg is installed");
  render_cmd->add_option("--view", render.view, "heap|mixing|discharge|sampler: a figure view");
  render_cmd->add_option("--time", render.time, "--view: the frame nearest this time (s)");

  wetmix::validate::CompareOptions compare;
  auto* compare_cmd = cli.add_subcommand("compare", "compare a case with measurements (a study)");
  compare_cmd->add_option("study", compare.study, "study.toml")->required();
  compare_cmd->add_option("--jobs", compare.jobs, "parallel runs (default: all cores)");
  compare_cmd->add_option("--threads", compare.threads,
                          "threads per run (default: the cores over the parallel runs)");
  compare_cmd->add_option("--output", compare.output,
                          "output directory (default: STUDY_DIR/compare)");

  wetmix::validate::DiagnoseCommandOptions diagnose;
  auto* diagnose_cmd = add_diagnose(cli, diagnose);

  cli.add_subcommand("effects", "list the registered effects with their parameters");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (run_cmd->parsed()) {
    if (!output.empty()) run.output = output;
    return run_case(run);
  }
  if (render_cmd->parsed()) return render_command(render);
  if (compare_cmd->parsed()) return wetmix::validate::compare_command(compare);
  if (diagnose_cmd->parsed()) return wetmix::validate::diagnose_command(diagnose);
  std::cout << describe_effects();
  return 0;
}
