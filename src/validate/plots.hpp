#pragma once
// The compare plots, drawn by gnuplot (the `gnuplot` program, pngcairo terminal).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "validate/comparison.hpp"
#include "validate/ledger.hpp"
#include "validate/study.hpp"

namespace wetmix::validate {

// DIR/comparison.png: measurements with error bars, the model with its spread, the tolerance
// band, failing points circled, the peer's values and the reference curve when given. The x
// axis is the first condition (the point number when there are several).
void plot_comparison(const std::filesystem::path& dir, const Comparison& comparison,
                     const std::string& observable, std::optional<ReferenceCurve> curve);

// FILE (error_history.png): RMSE and failing points of every ledger row, in order.
void plot_error_history(const std::filesystem::path& file, const std::vector<LedgerRow>& rows);

// Runs gnuplot on SCRIPT, writing to OUTPUT.tmp and renaming it to OUTPUT. Throws
// std::runtime_error naming the log when gnuplot fails.
void run_gnuplot(const std::filesystem::path& script_file, const std::string& script,
                 const std::filesystem::path& output);

}  // namespace wetmix::validate
