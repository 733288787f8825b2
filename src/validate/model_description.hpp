#pragma once
// What the ledger records about the model a compare ran: its fingerprint, the enabled effects
// and their parameter values, read from the case after the study's fixed overrides.

#include <string>

#include "case/case_spec.hpp"

namespace wetmix::validate {

struct ModelDescription {
  std::string fingerprint;  // CaseSpec::model_fingerprint()
  std::string effects;      // "hertz_mindlin+rolling_friction"
  // "ball-floor.restitution=0.5; ball-floor.static_friction=0.3; sand.moisture=0.02; ..."
  std::string parameters;
};

ModelDescription describe_model(const casefile::CaseSpec& spec);

}  // namespace wetmix::validate
