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

// `"PATH" = VALUE` for the [set] table of an extending case; VALUE as --set reads it (TOML, or
// a bare word as a string).
std::string set_line(const std::string& override_text) {
  const auto equals = override_text.find('=');
  const std::string path = override_text.substr(0, equals);
  std::string value = override_text.substr(equals + 1);
  try {
    (void)toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    value = casefile::toml_quoted(value);
  }
  return casefile::toml_quoted(path) + " = " + value + "\n";
}

}  // namespace

// The diagnosed case extends the study's case (docs/case-format.md, "extends"): what the
// diagnosis changed stands in its [set] table, and later edits of the case carry over.
std::filesystem::path apply_diagnosis(const Diagnosis& d, const CandidateResult& winner) {
  const auto& case_file = d.study.case_file;
  const auto overrides = winner_overrides(winner);
  std::string text = fmt::format(
      "# Written by `wetmix diagnose {}` --apply: {} ({}), at the fitted values.\n"
      "extends = {}\n\n[set]\n",
      d.study.file.filename().string(), winner.candidate.description(), winner.candidate.id,
      casefile::toml_quoted(case_file.filename().string()));
  for (const auto& o : overrides) text += set_line(o);
  const auto diagnosed_case =
      case_file.parent_path() / (case_file.stem().string() + ".diagnosed.toml");
  write_file_atomic(diagnosed_case, text);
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
