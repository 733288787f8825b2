#pragma once
// Options of each analysis from the JSON form of its [[analysis]] case table (with `type`, `name`
// and `at` already taken out by the case reader). Material names are resolved against
// material_names (index i is material i). Unknown keys, wrong types and out-of-range values throw
// InputError with key "<analysis>.<option>"; the caller adds the case file and line
// (rethrow_with_location). The option names are listed in docs/analysis.md.

#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>

#include "analysis/angle_of_repose.hpp"
#include "analysis/kinetic_energy.hpp"
#include "analysis/mixing_index.hpp"
#include "analysis/sampler_smh.hpp"

namespace wetmix::analysis {

AngleOfReposeOptions angle_of_repose_options(const nlohmann::json& options,
                                             std::span<const std::string> material_names);
SamplerOptions sampler_options(const nlohmann::json& options,
                               std::span<const std::string> material_names);
MixingIndexOptions mixing_index_options(const nlohmann::json& options,
                                        std::span<const std::string> material_names);
KineticEnergyOptions kinetic_energy_options(const nlohmann::json& options);

}  // namespace wetmix::analysis
