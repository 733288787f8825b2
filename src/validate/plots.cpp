#include "validate/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "validate/atomic_file.hpp"
#include "validate/subprocess.hpp"

namespace wetmix::validate {
namespace {

std::string gnuplot_text(std::string text) {  // single-quoted gnuplot string
  std::replace(text.begin(), text.end(), '\'', '"');
  return "'" + text + "'";
}

double x_of(const Comparison& c, std::size_t i) {
  return c.condition_columns.size() == 1 ? c.points[i].point.condition_values[0]
                                         : static_cast<double>(i + 1);
}

std::string comparison_data(const Comparison& c) {
  std::vector<std::size_t> order(c.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return x_of(c, a) < x_of(c, b); });
  std::string data = "# x meas_mean meas_sd sim_mean sim_sd band_lo band_hi failing peer\n";
  for (std::size_t i : order) {
    const auto& p = c.points[i];
    const double m = p.point.measured.mean, half = c.tolerance * std::abs(m);
    data += fmt::format("{} {} {} {} {} {} {} {} {}\n", x_of(c, i), m, p.point.measured.sd,
                        p.simulated.mean, p.simulated.sd, m - half, m + half, p.pass ? 0 : 1,
                        p.peer ? fmt::format("{}", *p.peer) : "NaN");
  }
  return data;
}

std::string reference_data(const Comparison& c, ReferenceCurve curve) {
  double lo = x_of(c, 0), hi = lo;
  for (std::size_t i = 0; i < c.points.size(); ++i)
    lo = std::min(lo, x_of(c, i)), hi = std::max(hi, x_of(c, i));
  std::string data;
  constexpr int kSamples = 100;
  for (int k = 0; k <= kSamples; ++k) {
    const double x = lo + (hi - lo) * k / kSamples;
    data += fmt::format("{} {}\n", x, reference_curve_value(curve, x));
  }
  return data;
}

}  // namespace

void run_gnuplot(const std::filesystem::path& script_file, const std::string& script,
                 const std::filesystem::path& output) {
  std::filesystem::path tmp = output;
  tmp += ".tmp";
  const std::string full = fmt::format(
      "set terminal pngcairo size 960,640 noenhanced\n"
      "set output {}\n{}",
      gnuplot_text(tmp.string()), script);
  write_file_atomic(script_file, full);
  std::filesystem::path log = script_file;
  log += ".log";
  const int code = run_command({{"gnuplot", script_file.string()}, log});
  if (code != 0 || !std::filesystem::exists(tmp)) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);  // gnuplot may leave an empty one behind
    throw std::runtime_error(fmt::format("gnuplot failed (exit {}), see {}", code, log.string()));
  }
  std::filesystem::rename(tmp, output);
}

void plot_comparison(const std::filesystem::path& dir, const Comparison& c,
                     const std::string& observable, std::optional<ReferenceCurve> curve) {
  const auto data = dir / "comparison_plot.dat";
  write_file_atomic(data, comparison_data(c));
  const std::string d = gnuplot_text(data.string());
  const std::string x_label =
      c.condition_columns.size() == 1 ? c.condition_columns[0] : "point (see report.md)";
  std::string plot = fmt::format(
      "set xlabel {}\nset ylabel {}\nset key outside bottom center horizontal\nset grid\n"
      "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"
      "plot {} using 1:6:7 with filledcurves fc rgb '#dde6f0' title 'tolerance band', \\\n"
      " {} using 1:2:3 with yerrorbars pt 7 lc rgb 'black' title 'measured (mean ± s.d.)', \\\n"
      " {} using 1:4:5 with yerrorlines pt 5 lc rgb '#1f5fbf' title 'model (mean ± s.d.)', \\\n"
      " {} using 1:($8 > 0 ? $4 : 1/0) with points pt 6 ps 3 lw 2 lc rgb 'red' title "
      "'failing'",
      gnuplot_text(x_label), gnuplot_text(observable), d, d, d, d);
  if (std::any_of(c.points.begin(), c.points.end(), [](const auto& p) { return p.peer; }))
    plot += fmt::format(
        ", \\\n {} using 1:9 with points pt 9 ps 1.5 lc rgb '#2a9d2a' title "
        "'peer (EDEM)'",
        d);
  if (curve) {
    const auto ref = dir / "reference_curve.dat";
    write_file_atomic(ref, reference_data(c, *curve));
    plot += fmt::format(", \\\n {} using 1:2 with lines dt 2 lc rgb '#555555' title 'paper {}'",
                        gnuplot_text(ref.string()), to_string(*curve));
  }
  run_gnuplot(dir / "comparison.gp", plot + "\n", dir / "comparison.png");
}

void plot_error_history(const std::filesystem::path& file, const std::vector<LedgerRow>& rows) {
  const auto dir = file.parent_path();
  const auto data = dir / "error_history.dat";
  std::string text = "# compare rmse failing\n";
  for (std::size_t i = 0; i < rows.size(); ++i)
    text += fmt::format("{} {} {}\n", i + 1, rows[i].rmse, rows[i].failing);
  write_file_atomic(data, text);
  const std::string d = gnuplot_text(data.string());
  // A compare whose runs all failed has no RMSE (NaN); gnuplot refuses a series with no
  // defined point, so the RMSE series is drawn only when some row has one.
  const bool any_rmse = std::any_of(rows.begin(), rows.end(),
                                    [](const LedgerRow& r) { return std::isfinite(r.rmse); });
  const std::string rmse_series =
      any_rmse
          ? fmt::format("{} using 1:2 with linespoints pt 7 lc rgb '#1f5fbf' title 'RMSE', ", d)
          : std::string();
  const std::string plot = fmt::format(
      "set xlabel 'compare (ledger row)'\nset ylabel 'RMSE'\nset y2label 'failing points'\n"
      "set ytics nomirror\nset y2tics\nset y2range [0:*]\nset yrange [0:*]\nset grid\n"
      "set xtics 1\nset offsets 0.5, 0.5, 0, 0\n"
      "plot {}{} using 1:3 axes x1y2 with linespoints pt 5 lc rgb 'red' title 'failing points'\n",
      rmse_series, d);
  std::filesystem::path script = file;
  script.replace_extension(".gp");
  run_gnuplot(script, plot, file);
}

}  // namespace wetmix::validate
