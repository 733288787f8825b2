#include "validate/candidates.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "case/input_error.hpp"
#include "validate/run_plan.hpp"

namespace wetmix::validate {
namespace {

using casefile::CaseSpec;
using casefile::InteractionSpec;

// Materials of particles (fills, explicit particles) and of walls (planes, mesh bodies).
struct MaterialRoles {
  std::set<std::string> particle, wall;
};

MaterialRoles material_roles(const CaseSpec& spec) {
  MaterialRoles r;
  for (const auto& f : spec.fills) r.particle.insert(f.material.value);
  for (const auto& p : spec.particles) r.particle.insert(p.material);
  for (const auto& w : spec.walls) r.wall.insert(w.material.value);
  for (const auto& b : spec.bodies) r.wall.insert(b.material.value);
  return r;
}

// The scope of a pair: particle when both meet as particles, wall when one is only a wall.
std::optional<PairScope> scope_of(const InteractionSpec& i, const MaterialRoles& roles) {
  const auto& [a, b] = i.materials.value;
  const bool pa = roles.particle.count(a) > 0, pb = roles.particle.count(b) > 0;
  if (pa && pb) return PairScope::particle;
  if ((pa && roles.wall.count(b)) || (pb && roles.wall.count(a))) return PairScope::wall;
  return std::nullopt;  // a pair of materials that never meet
}

std::string unquoted(std::string s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

// The interaction's value of KEY as text ("" when unset), numbers as the case holds them.
std::optional<std::string> interaction_text(const InteractionSpec& i, const std::string& key) {
  if (key == "cohesion_energy_density") {
    const auto& k = i.cohesion_energy_density.value;
    return k.from_moisture ? std::string("from_moisture") : fmt::format("{}", k.joule_per_m3);
  }
  const auto it = i.extra.find(key);
  if (it == i.extra.end()) return std::nullopt;
  return unquoted(casefile::to_toml_text(it->second));
}

double interaction_number(const InteractionSpec& i, const std::string& key) {
  if (key == "restitution") return i.restitution.value;
  if (key == "static_friction") return i.static_friction.value;
  if (key == "rolling_friction") return i.rolling_friction.value;
  if (key == "cohesion_energy_density" && !i.cohesion_energy_density.value.from_moisture)
    return i.cohesion_energy_density.value.joule_per_m3;
  const auto it = i.extra.find(key);
  if (it != i.extra.end() && it->second.is_number()) return it->second.number();
  return std::nan("");
}

bool enabled(const CaseSpec& spec, const std::string& effect) {
  const auto& e = spec.model.effects.value;
  return std::find(e.begin(), e.end(), effect) != e.end();
}

// Does any interaction of the case hold every fixed key of FORM?
bool case_matches_form(const CaseSpec& spec, const models::CandidateForm& form) {
  if (form.fixed.empty()) return true;
  for (const auto& i : spec.interactions) {
    bool all = true;
    for (const auto& [key, text] : form.fixed)
      all = all && interaction_text(i, key) == unquoted(text);
    if (all) return true;
  }
  return false;
}

// The nominal radius of each material's grains (0 for wall-only materials), averaged over its
// fills (the fixed or normal mean diameter, the midpoint of a uniform or sieve range) and
// explicit particles; the app averages the drawn sizes instead.
std::vector<double> nominal_radii(const CaseSpec& spec) {
  std::vector<double> sum(spec.materials.size(), 0.0), count(spec.materials.size(), 0.0);
  for (const auto& f : spec.fills) {
    const auto& d = f.size.value;
    const double mean = d.type == casefile::DistributionType::fixed    ? d.diameter
                        : d.type == casefile::DistributionType::normal ? d.mean
                                                                       : 0.5 * (d.min + d.max);
    sum[f.material_index] += 0.5 * mean, count[f.material_index] += 1;
  }
  for (const auto& p : spec.particles)
    sum[p.material_index] += 0.5 * p.diameter, count[p.material_index] += 1;
  for (std::size_t k = 0; k < sum.size(); ++k) sum[k] = count[k] > 0 ? sum[k] / count[k] : 0.0;
  return sum;
}

// What an effect's natural_scale reads of one pair: the two materials and the effect's options.
models::PairInputs pair_inputs(const CaseSpec& spec, const std::vector<double>& radii,
                               const InteractionSpec& i, const std::string& effect) {
  const auto props = [&](const std::string& name) {
    const int k = spec.material_index(name);
    models::MaterialProps m;
    m.density = spec.materials[k].density.value;
    m.shear_modulus = spec.materials[k].shear_modulus.value;
    m.poisson_ratio = spec.materials[k].poisson_ratio.value;
    m.nominal_radius = radii[k];
    m.is_wall = radii[k] == 0.0;
    return m;
  };
  models::PairInputs in{props(i.materials.value[0]), props(i.materials.value[1])};
  if (const auto it = spec.model.options.find(effect); it != spec.model.options.end())
    for (const auto& [key, v] : it->second.values)
      in.options[key] =
          v.kind == casefile::Value::Kind::string ? v.text : casefile::to_toml_text(v);
  return in;
}

// The geometric mean of P's natural scale over the pairs (NaN when any pair has none).
double natural_scale(const models::ParameterInfo& p, const CaseSpec& spec,
                     const std::string& effect, const std::vector<const InteractionSpec*>& pairs) {
  if (!p.natural_scale || pairs.empty()) return std::nan("");
  const std::vector<double> radii = nominal_radii(spec);
  double log_sum = 0.0;
  for (const auto* i : pairs) {
    const double v = p.natural_scale(pair_inputs(spec, radii, *i, effect));
    if (!(v > 0.0) || !std::isfinite(v)) return std::nan("");
    log_sum += std::log(v);
  }
  return std::exp(log_sum / static_cast<double>(pairs.size()));
}

// Search bounds: the physical range cut to the prior mean ± 3 s.d. (linear) or to a factor
// 100 either side of it (log scale; centred on the pairs' natural scale when the parameter
// declares one), widened to hold the case's own value.
FitParameter fit_parameter(const models::ParameterInfo& p, double baseline, double scale) {
  FitParameter f{p.key,       p.unit,       p.min,
                 p.max,       p.prior_mean, p.prior_sd,
                 p.log_scale, baseline,     p.stiffness_exponent};
  if (p.log_scale && std::isfinite(scale)) f.prior_mean = scale, f.prior_from_case = true;
  if (p.log_scale) {
    f.low = std::max({p.min, f.prior_mean / 100.0, p.max * 1e-12});
    f.high = std::min(p.max, f.prior_mean * 100.0);
  } else {
    f.low = std::max(p.min, p.prior_mean - 3.0 * p.prior_sd);
    f.high = std::min(p.max, p.prior_mean + 3.0 * p.prior_sd);
  }
  if (std::isfinite(baseline) && baseline > 0.0) {
    f.low = std::min(f.low, baseline);
    f.high = std::max(f.high, baseline);
  }
  return f;
}

const models::ParameterInfo& parameter_info(const models::EffectInfo& e, const std::string& key) {
  for (const auto& p : e.parameters)
    if (p.key == key) return p;
  throw std::logic_error("effect " + e.name + ": diagnose form fits undeclared key " + key);
}

std::string effects_override(const CaseSpec& spec, const std::string& added) {
  std::string list;
  for (const auto& e : spec.model.effects.value) list += "\"" + e + "\",";
  return "model.effects=[" + list + "\"" + added + "\"]";
}

Candidate make_candidate(const CaseSpec& spec, const models::EffectInfo& e,
                         const models::CandidateForm& form, PairScope scope,
                         const std::vector<const InteractionSpec*>& pairs, bool moisture_base) {
  Candidate c;
  c.effect = e.name;
  c.form = form.label;
  c.scope = scope;
  c.control = enabled(spec, e.name);
  c.reads_moisture = moisture_base || form.reads_moisture;
  const std::string what = e.base_model ? form.fitted.front() : e.name;
  c.id = what + (form.label.empty() ? "" : "/" + form.label) + "@" + to_string(scope);
  if (!c.control) c.base_overrides.push_back(effects_override(spec, e.name));
  for (const auto* i : pairs) {
    c.pairs.push_back(i->pair_name());
    for (const auto& [key, text] : form.fixed)
      c.base_overrides.push_back(fmt::format("interactions.{}.{}={}", i->pair_name(), key, text));
  }
  for (const auto& key : form.fitted) {
    double sum = 0.0;
    int n = 0;
    for (const auto* i : pairs)
      if (const double v = interaction_number(*i, key); std::isfinite(v)) sum += v, ++n;
    const double baseline = c.control && n > 0 ? sum / n : std::nan("");
    const models::ParameterInfo& info = parameter_info(e, key);
    c.parameters.push_back(fit_parameter(info, baseline, natural_scale(info, spec, e.name, pairs)));
  }
  return c;
}

}  // namespace

std::string to_string(PairScope scope) {
  return scope == PairScope::particle ? "particle" : "wall";
}

double FitParameter::at(double u) const {
  if (log_scale) return low * std::pow(high / low, u);
  return low + u * (high - low);
}

std::string Candidate::description() const {
  const std::string pairs_text =
      scope == PairScope::particle ? "particle–particle pairs" : "particle–wall pairs";
  const std::string name = parameters.size() == 1 && control ? parameters.front().key : effect;
  return fmt::format("{} {}{} on {}", control ? "re-calibrate" : "add", name,
                     form.empty() ? "" : " (" + form + ")", pairs_text);
}

std::vector<std::string> Candidate::overrides(const std::vector<double>& values) const {
  std::vector<std::string> out = base_overrides;
  for (std::size_t k = 0; k < parameters.size(); ++k)
    for (const auto& pair : pairs)
      out.push_back(number_override("interactions." + pair + "." + parameters[k].key, values[k]));
  return out;
}

bool case_reads_moisture(const CaseSpec& spec, const std::vector<models::EffectInfo>& effects) {
  for (const auto& e : effects) {
    if (!enabled(spec, e.name)) continue;
    for (const auto& form : e.diagnose_forms)
      if (form.reads_moisture && case_matches_form(spec, form)) return true;
  }
  return false;
}

std::vector<Candidate> enumerate_candidates(const CaseSpec& spec,
                                            const std::vector<models::EffectInfo>& effects) {
  const MaterialRoles roles = material_roles(spec);
  const bool moisture_base = case_reads_moisture(spec, effects);
  std::vector<Candidate> out;
  for (const auto& e : effects) {
    for (const auto& form : e.diagnose_forms) {
      const bool prerequisites =
          std::all_of(form.requires_effects.begin(), form.requires_effects.end(),
                      [&](const auto& r) { return enabled(spec, r); });
      if (!prerequisites) continue;
      for (PairScope scope : {PairScope::particle, PairScope::wall}) {
        if (scope == PairScope::particle && e.attachment == models::Attachment::WallPairs) continue;
        if (scope == PairScope::wall && e.attachment == models::Attachment::ParticlePairs) continue;
        std::vector<const InteractionSpec*> pairs;
        for (const auto& i : spec.interactions)
          if (scope_of(i, roles) == scope) pairs.push_back(&i);
        if (pairs.empty()) continue;
        out.push_back(make_candidate(spec, e, form, scope, pairs, moisture_base));
      }
    }
  }
  return out;
}

std::vector<Candidate> select_candidates(std::vector<Candidate> all,
                                         const std::vector<std::string>& names) {
  if (names.empty()) return all;
  std::vector<Candidate> out;
  for (const auto& name : names) {
    bool found = false;
    for (const auto& c : all) {
      const bool match =
          c.id == name || c.effect == name || (c.control && c.parameters.front().key == name);
      if (match &&
          std::none_of(out.begin(), out.end(), [&](const auto& o) { return o.id == c.id; }))
        out.push_back(c);
      found = found || match;
    }
    if (!found) {
      std::string known;
      for (const auto& c : all) known += (known.empty() ? "" : ", ") + c.id;
      throw casefile::InputError(
          "command line", 0, "--candidates",
          "no candidate '" + name + "' for this case (candidates: " + known + ")");
    }
  }
  return out;
}

}  // namespace wetmix::validate
