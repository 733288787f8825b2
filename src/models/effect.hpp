// What an effect declares about itself: parameters with physical ranges and
// priors (for diagnose), options, equations and sources (for `wetmix effects`).
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "models/contact.hpp"

namespace wetmix::models {

struct PairInputs;

// A per-pair parameter read from an `[[interactions]]` entry.
struct ParameterInfo {
  std::string key;   // interaction key, e.g. "rolling_friction"
  std::string unit;  // "1", "J/m^3", ...
  double default_value = 0.0;
  double min = 0.0;  // physical range (validation and diagnose bounds)
  double max = 0.0;
  double prior_mean = 0.0;  // prior for diagnose (normal, truncated to [min, max])
  double prior_sd = 0.0;
  bool log_scale = false;              // diagnose searches this parameter in log space
  bool accepts_from_moisture = false;  // value may be the string "from_moisture"
  std::string description;
  // The value scales as E*^stiffness_exponent between cases of different stiffness at equal
  // forces (0: it carries unchanged); diagnose --apply uses it to carry a probe's fit to the
  // study's case (docs/validation.md "Probe").
  double stiffness_exponent = 0.0;
  // The parameter's natural value for one pair of the case, or NaN when it has none (for the
  // cohesion energy density: the k whose force holds the lighter grain's weight). diagnose
  // centres a log-scale search on it (geometric mean over a scope's pairs) instead of
  // prior_mean, so the search follows the case's stiffness and grain size.
  std::function<double(const PairInputs&)> natural_scale = {};
};

// A model-wide option from `[model.<effect>]`.
struct OptionInfo {
  std::string key;
  std::vector<std::string> choices;  // allowed string values
  std::string default_value;
  std::string description;
};

// Which contacts an effect acts on.
enum class Attachment { AllPairs, ParticlePairs, WallPairs };

// One way `wetmix diagnose` may add the effect to a case (or re-calibrate it when the case has
// it already): interaction keys set to fixed values, and the parameters it fits, each with one
// value shared by the pairs of a scope (particle–particle or particle–wall, per attachment).
struct CandidateForm {
  std::string label;  // "" or a variant name, e.g. "from_moisture"
  std::vector<std::pair<std::string, std::string>> fixed;  // key -> TOML value text
  std::vector<std::string> fitted;  // keys declared in EffectInfo::parameters
  bool reads_moisture = false;      // results depend on the materials' moisture
  // Offered only to cases that enable these effects (an effect that modifies another's force).
  std::vector<std::string> requires_effects = {};
};

struct EffectInfo {
  std::string name;
  std::string summary;
  std::string equations;  // as implemented, with their sources
  Attachment attachment = Attachment::AllPairs;
  std::vector<ParameterInfo> parameters;
  std::vector<OptionInfo> options;
  bool base_model = false;  // the normal/tangential base every case needs
  // What diagnose offers; empty: the effect is never a candidate.
  std::vector<CandidateForm> diagnose_forms;
};

// Raised when an effect cannot configure a pair (bad option, missing value).
struct EffectConfigError : std::runtime_error {
  EffectConfigError(std::string key_, const std::string& what)
      : std::runtime_error(what), key(std::move(key_)) {}
  std::string key;
};

// The inputs one effect reads to configure one material pair.
struct PairInputs {
  MaterialProps a, b;
  std::map<std::string, double> numbers;       // interaction keys with numeric values
  std::map<std::string, std::string> strings;  // interaction keys with string values
  std::map<std::string, std::string> options;  // this effect's [model.<effect>] options

  double number(const std::string& key, double fallback) const {
    auto it = numbers.find(key);
    return it == numbers.end() ? fallback : it->second;
  }
  std::string option(const std::string& key, const std::string& fallback) const {
    auto it = options.find(key);
    return it == options.end() ? fallback : it->second;
  }
  bool is_string(const std::string& key, const std::string& value) const {
    auto it = strings.find(key);
    return it != strings.end() && it->second == value;
  }
  bool wall_pair() const { return a.is_wall || b.is_wall; }
};

// Default (empty) hooks. An effect derives from this and hides the hooks it
// implements; the kernel calls every hook of every enabled effect, so an
// unimplemented hook inlines to nothing.
struct EffectBase {
  struct State {};
  static constexpr bool acts_across_gap = false;
  template <class P, class S>
  static void normal(const ContactKinematics&, const P&, S&, ContactResult&) {}
  template <class P, class S>
  static void tangential(const ContactKinematics&, const P&, S&, ContactResult&) {}
  template <class P, class S>
  static void gap(const ContactKinematics&, const P&, S&, ContactResult&) {}
  template <class S>
  static void separated(S&) {}
  // Distance beyond contact over which the effect still acts (liquid bridges).
  template <class P>
  static double range(const P&) {
    return 0.0;
  }
};

}  // namespace wetmix::models
