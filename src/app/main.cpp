// The wetmix command line (design.md "Command line").
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "app/effect_schema.hpp"
#include "app/run_case.hpp"

int main(int argc, char** argv) {
  using namespace wetmix::app;
  CLI::App cli{"wetmix: DEM of wet and dry concrete aggregates in mixers"};
  cli.require_subcommand(1);

  RunOptions run;
  std::string output;
  auto* run_cmd = cli.add_subcommand("run", "run a case");
  run_cmd->add_option("case", run.case_file, "case.toml")->required();
  run_cmd->add_option("--set", run.overrides, "override PATH=VALUE (repeatable)");
  run_cmd->add_option("--output", output, "output directory (default: the case's [output] directory)");
  run_cmd->add_flag("--resume", run.resume, "continue from OUTPUT/checkpoint.h5");
  run_cmd->add_option("--threads", run.threads, "threads (default: the case's)");
  run_cmd->add_flag("--quiet", run.quiet, "no progress lines");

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
  std::cout << describe_effects();
  return 0;
}
