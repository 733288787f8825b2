#include "validate/diagnose_command.hpp"

#include <cstdio>

#include "case/input_error.hpp"
#include "validate/command_exit.hpp"
#include "validate/mpi_world.hpp"

namespace wetmix::validate {
namespace {

void check_options(const DiagnoseCommandOptions& o) {
  const auto bad = [&](const char* key, const char* what) {
    throw casefile::InputError("command line", 0, key, what);
  };
  if (o.criterion != "aic" && o.criterion != "bic") bad("--criterion", "must be aic or bic");
  if (o.diagnose.design_points < 2) bad("--design-points", "must be >= 2");
  if (o.diagnose.replicates < 1) bad("--replicates", "must be >= 1");
  if (o.diagnose.budget < 0) bad("--budget", "must be >= 0");
}

}  // namespace

int diagnose_command(DiagnoseCommandOptions o) {
  return exit_code_of("diagnose", [&] {
    check_options(o);
    start_mpi_if_launched();
    o.diagnose.criterion = o.criterion == "bic" ? Criterion::bic : Criterion::aic;
    o.diagnose.use_probe = !o.full_case;
    const Study study = load_study(o.study);
    const Diagnosis d = diagnose(study, o.diagnose);
    if (!writes_outputs()) return 0;
    std::fprintf(stderr, "diagnose: %s\ndiagnose: %d runs (%d executed), %.0f s; %s\n",
                 d.verdict.text.c_str(), d.runs_total, d.runs_executed, d.seconds,
                 (d.output_dir / "diagnosis.md").c_str());
    if (o.diagnose.apply) {
      if (d.verdict.kind == "effect" || d.verdict.kind == "indistinguishable" ||
          d.verdict.kind == "partial")
        std::fprintf(stderr, "diagnose: wrote %s; run `wetmix compare` on it\n",
                     (study.dir / (study.file.stem().string() + ".diagnosed.toml")).c_str());
      else
        std::fprintf(stderr, "diagnose: nothing applied (verdict: %s)\n", d.verdict.kind.c_str());
    }
    return 0;
  });
}

}  // namespace wetmix::validate
