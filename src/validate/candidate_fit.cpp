#include "validate/candidate_fit.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "validate/pchip.hpp"

namespace wetmix::validate {
namespace {

double simulated_variance(const Spread& s) {
  return s.count > 0 ? s.sd * s.sd / s.count : 0.0;
}

// Per measured point: the interpolated mean, and the simulated variance of the mean pooled
// over the design (the replicate spread hardly depends on the parameter; pooling steadies it).
struct Response {
  std::vector<Pchip> mean;
  std::vector<double> variance;
};

Response response_of(const std::vector<DesignResult>& design, std::size_t n_points) {
  Response r;
  std::vector<double> u;
  for (const auto& d : design) u.push_back(d.u);
  for (std::size_t p = 0; p < n_points; ++p) {
    std::vector<double> y;
    double var = 0.0;
    for (const auto& d : design) {
      y.push_back(d.points[p].mean);
      var += simulated_variance(d.points[p]);
    }
    r.mean.emplace_back(u, y);
    r.variance.push_back(var / static_cast<double>(design.size()));
  }
  return r;
}

std::vector<PointFit> predict(const Response& r, const std::vector<MeasuredPoint>& measured,
                              double u, double tolerance) {
  std::vector<Spread> sim;
  std::vector<double> var;
  for (std::size_t p = 0; p < measured.size(); ++p) {
    sim.push_back({r.mean[p](u), 0.0, 0});
    var.push_back(r.variance[p]);
  }
  std::vector<PointFit> out = evaluate_points(measured, sim, tolerance);
  for (std::size_t p = 0; p < out.size(); ++p) {
    out[p].variance = difference_variance(measured[p].measured, var[p], tolerance);
  }
  return out;
}

// Golden-section refinement of a bracketed minimum (Press et al., Numerical Recipes §10.2).
double golden_minimum(const std::function<double(double)>& f, double a, double b) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < 60 && b - a > 1e-7; ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

// The edge of the connected set around U0 where CHI2 <= LIMIT, walking towards DIR (±1) in
// steps of 1e-3 and bisecting the last step; returns the bound when the set reaches it.
double interval_edge(const std::function<double(double)>& chi2, double u0, double limit,
                     double dir) {
  constexpr double kStep = 1e-3;
  const double bound = dir > 0 ? 1.0 : 0.0;
  double inside = u0;
  while (true) {
    const double next = std::clamp(inside + dir * kStep, 0.0, 1.0);
    if (chi2(next) > limit) {
      double outside = next;
      for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (inside + outside);
        (chi2(mid) <= limit ? inside : outside) = mid;
      }
      return inside;
    }
    if (next == bound) return bound;
    inside = next;
  }
}

Interval profile_interval(const std::function<double(double)>& chi2, double u0, double delta) {
  const double limit = chi2(u0) + delta;
  Interval iv{interval_edge(chi2, u0, limit, -1.0), interval_edge(chi2, u0, limit, +1.0)};
  iv.open_low = iv.low <= 0.0;
  iv.open_high = iv.high >= 1.0;
  return iv;
}

}  // namespace

double difference_variance(const Spread& measured, double simulated_variance, double tolerance) {
  const double v =
      (measured.count > 0 ? measured.sd * measured.sd / measured.count : 0.0) + simulated_variance;
  if (v > 0.0) return v;
  const double scale = measured.mean != 0.0 ? tolerance * std::abs(measured.mean) : tolerance;
  return scale * scale;
}

std::vector<PointFit> evaluate_points(const std::vector<MeasuredPoint>& measured,
                                      const std::vector<Spread>& simulated, double tolerance) {
  std::vector<PointFit> out;
  for (std::size_t p = 0; p < measured.size(); ++p) {
    PointFit f;
    f.predicted = simulated[p].mean;
    f.variance =
        difference_variance(measured[p].measured, simulated_variance(simulated[p]), tolerance);
    f.residual = f.predicted - measured[p].measured.mean;
    f.relative_error = relative_error(f.predicted, measured[p].measured.mean);
    f.pass = f.relative_error <= tolerance;
    out.push_back(f);
  }
  return out;
}

double chi2_of(const std::vector<PointFit>& points) {
  double s = 0.0;
  for (const auto& p : points) s += p.residual * p.residual / p.variance;
  return s;
}

double deviance_of(const std::vector<PointFit>& points) {
  double s = 0.0;
  for (const auto& p : points) s += p.residual * p.residual / p.variance + std::log(p.variance);
  return s;
}

FitResult fit_one_parameter(const std::vector<DesignResult>& design,
                            const std::vector<MeasuredPoint>& measured, double tolerance) {
  if (design.size() < 2) throw std::invalid_argument("fit: need at least two design points");
  const Response r = response_of(design, measured.size());
  const auto deviance = [&](double u) { return deviance_of(predict(r, measured, u, tolerance)); };
  const auto chi2 = [&](double u) { return chi2_of(predict(r, measured, u, tolerance)); };
  // A grid finds the basin (the interpolant may have several), golden section polishes it.
  constexpr int kGrid = 400;
  int best = 0;
  double best_value = deviance(0.0);
  for (int i = 1; i <= kGrid; ++i) {
    const double value = deviance(static_cast<double>(i) / kGrid);
    if (value < best_value) best_value = value, best = i;
  }
  const double a = std::max(0, best - 1) / static_cast<double>(kGrid);
  const double b = std::min(kGrid, best + 1) / static_cast<double>(kGrid);
  FitResult out;
  out.u = golden_minimum(deviance, a, b);
  if (deviance(out.u) > best_value) out.u = static_cast<double>(best) / kGrid;
  out.points = predict(r, measured, out.u, tolerance);
  out.chi2 = chi2_of(out.points);
  out.deviance = deviance_of(out.points);
  out.interval68 = profile_interval(chi2, out.u, 1.0);  // Δχ² = 1: one s.d. (Press et al. §15.6)
  out.interval95 = profile_interval(chi2, out.u, 3.84);  // Δχ² = 3.84: 95 % for one parameter
  return out;
}

}  // namespace wetmix::validate
