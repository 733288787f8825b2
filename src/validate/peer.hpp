#pragma once
// A peer code's values (the paper's EDEM tables) matched to the measured points.

#include <filesystem>
#include <string>

#include "validate/comparison.hpp"

namespace wetmix::validate {

// Sets point.peer from FILE's VALUE_COLUMN for every point whose cells equal a peer row in all
// the columns both tables share (VALUE_COLUMN excluded). Throws casefile::InputError when the
// column is missing or the tables share no column.
void attach_peer_values(Comparison& comparison, const std::filesystem::path& file,
                        const std::string& value_column);

}  // namespace wetmix::validate
