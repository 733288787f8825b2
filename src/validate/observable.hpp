#pragma once
// Reading a study's observable from a run's summary.json.

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

namespace wetmix::validate {

// The number at a dotted PATH ("angle_of_repose.mean_deg"; array entries by index, "a.0.b"),
// or empty when a part is missing or the value is not a number.
std::optional<double> number_at(const nlohmann::json& summary, const std::string& path);

}  // namespace wetmix::validate
