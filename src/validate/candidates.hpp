#pragma once
// The candidates of `wetmix diagnose`: every registered effect the case does not enable, and as
// controls the re-calibration of what it has, each on one scope of pairs with one value shared
// by those pairs. Effects declare their forms (models::EffectInfo::diagnose_forms), so a newly
// registered effect becomes a candidate with no change here.

#include <limits>
#include <string>
#include <vector>

#include "case/case_spec.hpp"
#include "models/effect.hpp"

namespace wetmix::validate {

enum class PairScope { particle, wall };  // particle–particle or particle–wall pairs
std::string to_string(PairScope scope);

struct FitParameter {
  std::string key;  // interaction key
  std::string unit;
  double low = 0.0, high = 0.0;  // search bounds: physical range ∩ prior (candidates.cpp)
  double prior_mean = 0.0, prior_sd = 0.0;
  bool log_scale = false;
  double baseline = std::numeric_limits<double>::quiet_NaN();  // the case's value (controls)
  double stiffness_exponent = 0.0;  // models::ParameterInfo::stiffness_exponent
  // prior_mean is the pairs' natural scale (models::ParameterInfo::natural_scale), not the
  // effect's fixed prior.
  bool prior_from_case = false;

  // The parameter at u in [0, 1] of its search range (log-uniform when log_scale).
  double at(double u) const;
};

struct Candidate {
  std::string id;      // "rolling_friction@wall", "linear_cohesion/from_moisture@particle"
  std::string effect;  // registry name
  std::string form;    // form label ("" for the plain form)
  PairScope scope = PairScope::particle;
  bool control = false;                     // re-calibrates an effect the case already has
  bool reads_moisture = false;              // the candidate model's result depends on the moisture
  std::vector<std::string> pairs;           // interaction names "a-b" in the scope
  std::vector<FitParameter> parameters;     // fitted, one value for all pairs of the scope
  std::vector<std::string> base_overrides;  // model.effects and the form's fixed keys

  // "add rolling_friction on particle–wall pairs" / "re-calibrate static_friction on …".
  std::string description() const;
  // Every override that sets the candidate at VALUES (one per parameter).
  std::vector<std::string> overrides(const std::vector<double>& values) const;
};

// The candidates for a case, in registry order, particle scope before wall scope. A scope
// without pairs gives no candidate.
std::vector<Candidate> enumerate_candidates(const casefile::CaseSpec& spec,
                                            const std::vector<models::EffectInfo>& effects);

// Whether the case's own model reads the materials' moisture (an enabled form that reads it and
// whose fixed keys the case's interactions match).
bool case_reads_moisture(const casefile::CaseSpec& spec,
                         const std::vector<models::EffectInfo>& effects);

// The candidates `--candidates` names, in the order named: by id, by effect (every scope and
// form of it) or by a control's parameter key. An unknown name throws casefile::InputError
// (key --candidates) listing the candidates there are; no names keeps them all.
std::vector<Candidate> select_candidates(std::vector<Candidate> all,
                                         const std::vector<std::string>& names);

}  // namespace wetmix::validate
