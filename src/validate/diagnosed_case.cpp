// --apply: the study's case with the diagnosis's winner enabled at its fitted values, and a study
// that compares it (same folder, so its ledger rows join the study's history).
#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "case/case_spec.hpp"
#include "case/overrides.hpp"
#include "models/contact.hpp"
#include "validate/atomic_file.hpp"
#include "validate/diagnose.hpp"
#include "validate/run_plan.hpp"

namespace wetmix::validate {
namespace {

std::string toml_text(const toml::table& t) {
  std::ostringstream out;
  out << t;
  return out.str();
}

// E* of the interaction PAIR ("a-b") of SPEC (paper eq. 3).
double pair_e_star(const casefile::CaseSpec& spec, const std::string& pair) {
  const auto props = [&](const std::string& name) {
    for (const auto& m : spec.materials)
      if (m.name.value == name)
        return models::MaterialProps{m.density.value, m.shear_modulus.value, m.poisson_ratio.value};
    throw std::runtime_error("diagnose --apply: no material " + name);
  };
  for (const auto& i : spec.interactions)
    if (i.pair_name() == pair)
      return models::effective_young_modulus(props(i.materials.value[0]),
                                             props(i.materials.value[1]));
  throw std::runtime_error("diagnose --apply: no interaction " + pair);
}

// The winner's overrides for the study's case. Ranked on a probe of other stiffness, a parameter
// that scales with the stiffness (ParameterInfo::stiffness_exponent: the cohesion energy density,
// k ∝ E*^(2/3) at equal forces) is carried by (E*_case / E*_probe)^exponent per pair; NOTES
// gets one line per carried value.
std::vector<std::string> winner_overrides(const Diagnosis& d, const CandidateResult& w,
                                          std::vector<std::string>& notes) {
  const Candidate& c = w.candidate;
  const bool from_probe = d.case_used != d.study.case_file;
  std::optional<casefile::CaseSpec> probe, full;
  if (from_probe) {
    probe = casefile::load_case(d.case_used, d.study.fixed);
    full = casefile::load_case(d.study.case_file, d.study.fixed);
  }
  std::vector<std::string> out = c.base_overrides;
  for (std::size_t k = 0; k < c.parameters.size(); ++k)
    for (const auto& pair : c.pairs) {
      const auto& p = c.parameters[k];
      double value = w.estimates[k].value;
      if (from_probe && p.stiffness_exponent != 0.0) {
        const double e_case = pair_e_star(*full, pair), e_probe = pair_e_star(*probe, pair);
        const double factor = std::pow(e_case / e_probe, p.stiffness_exponent);
        notes.push_back(fmt::format(
            "# {}.{}: the probe's {:.6g} {} times (E*_case / E*_probe)^{:.4g} = ({:.6g} / {:.6g} "
            "Pa)^{:.4g} = {:.6g}\n",
            pair, p.key, value, p.unit, p.stiffness_exponent, e_case, e_probe, p.stiffness_exponent,
            factor));
        value *= factor;
      }
      out.push_back(number_override("interactions." + pair + "." + p.key, value));
    }
  return out;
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
  std::vector<std::string> notes;
  const auto overrides = winner_overrides(d, winner, notes);
  std::string text = fmt::format(
      "# Written by `wetmix diagnose {}` --apply: {} ({}), at the fitted values.\n",
      d.study.file.filename().string(), winner.candidate.description(), winner.candidate.id);
  if (!notes.empty())
    text += fmt::format("# Fitted on {}; carried to {} with the stiffness (docs/validation.md):\n",
                        d.case_used.filename().string(), case_file.filename().string());
  for (const auto& n : notes) text += n;
  text +=
      fmt::format("extends = {}\n\n[set]\n", casefile::toml_quoted(case_file.filename().string()));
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
