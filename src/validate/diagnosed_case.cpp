// --apply: the study's case with the diagnosis's winner enabled at its fitted values, and a study
// that compares it (same folder, so its ledger rows join the study's history).
#include <fmt/format.h>
#include <toml++/toml.h>

#include <sstream>

#include "case/case_spec.hpp"
#include "case/overrides.hpp"
#include "validate/atomic_file.hpp"
#include "validate/diagnose.hpp"

namespace wetmix::validate {
namespace {

std::string toml_text(const toml::table& t) {
  std::ostringstream out;
  out << t;
  return out.str();
}

std::vector<std::string> winner_overrides(const CandidateResult& w) {
  std::vector<double> values;
  for (const auto& e : w.estimates) values.push_back(e.value);
  return w.candidate.overrides(values);
}

}  // namespace

std::filesystem::path apply_diagnosis(const Diagnosis& d, const CandidateResult& winner) {
  const auto& case_file = d.study.case_file;
  toml::table root = toml::parse_file(case_file.string());
  const auto overrides = winner_overrides(winner);
  casefile::apply_overrides(root, overrides, case_file.string());
  std::string header = fmt::format(
      "# Written by `wetmix diagnose {}` --apply: {} ({}).\n# Overrides applied to {}:\n",
      d.study.file.filename().string(), winner.candidate.description(), winner.candidate.id,
      case_file.filename().string());
  for (const auto& o : overrides) header += "#   " + o + "\n";
  const auto diagnosed_case =
      case_file.parent_path() / (case_file.stem().string() + ".diagnosed.toml");
  write_file_atomic(diagnosed_case, header + toml_text(root) + "\n");
  casefile::load_case(diagnosed_case);  // it must read back as a valid case

  toml::table study = toml::parse_file(d.study.file.string());
  auto* s = study["study"].as_table();
  const auto relative = std::filesystem::relative(diagnosed_case, d.study.dir);
  s->insert_or_assign("case", relative.generic_string());
  const auto diagnosed_study = d.study.dir / (d.study.file.stem().string() + ".diagnosed.toml");
  write_file_atomic(diagnosed_study,
                    fmt::format("# {} with the case diagnosed by `wetmix diagnose --apply`.\n",
                                d.study.file.filename().string()) +
                        toml_text(study) + "\n");
  return diagnosed_study;
}

}  // namespace wetmix::validate
