// Model-selection statistics: k-fold splits, paired tests, the normal
// quantile for multiple-comparison thresholds, information criteria.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "optim/optim.h"

namespace golfdrive::optim {

std::vector<int> kFoldAssignment(std::size_t count, int folds, std::uint64_t seed) {
  if (folds < 2) throw std::invalid_argument("kFoldAssignment: need at least 2 folds");
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Fisher–Yates with a fixed-width engine, so the split is the same on
  // every platform and library (std::shuffle's algorithm is unspecified).
  std::mt19937_64 rng(seed);
  for (std::size_t i = count; i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  std::vector<int> fold(count);
  for (std::size_t k = 0; k < count; ++k) fold[order[k]] = static_cast<int>(k % static_cast<std::size_t>(folds));
  return fold;
}

double pairedZ(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 2) throw std::invalid_argument("pairedZ: need two equal samples, n >= 2");
  const double n = static_cast<double>(a.size());
  double mean = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) mean += a[i] - b[i];
  mean /= n;
  double var = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) var += (a[i] - b[i] - mean) * (a[i] - b[i] - mean);
  var /= (n - 1.0);
  // Differences without spread (identical shots) give no estimate of their
  // own noise, so they are no evidence either way: z = 0, not ±infinity.
  if (!(var > 0.0) || !(std::sqrt(var) > 1e-12 * std::fabs(mean))) return 0.0;
  return mean / std::sqrt(var / n);
}

double normalQuantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("normalQuantile: p must be in (0, 1)");
  // Acklam (2003), rational approximations in three regions.
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01,  -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double plow = 0.02425;
  double x;
  if (p < plow) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= 1.0 - plow) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log(1.0 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  // One Halley step on Φ(x) − p, with Φ from erfc.
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2.0 * M_PI) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double bonferroniCriticalZ(double alpha, int comparisons) {
  if (!(alpha > 0.0 && alpha < 1.0) || comparisons < 1)
    throw std::invalid_argument("bonferroniCriticalZ: alpha in (0,1), comparisons >= 1");
  return normalQuantile(1.0 - alpha / comparisons);
}

double akaikeCriterion(double rss, std::size_t n, int k) {
  return static_cast<double>(n) * std::log(rss / static_cast<double>(n)) + 2.0 * k;
}

double bayesianCriterion(double rss, std::size_t n, int k) {
  return static_cast<double>(n) * std::log(rss / static_cast<double>(n)) +
         k * std::log(static_cast<double>(n));
}

double correlation(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.empty()) throw std::invalid_argument("correlation: sizes differ or empty");
  const double n = static_cast<double>(x.size());
  // Scaled by each sample's largest magnitude first (r does not change):
  // values near 1e308 would overflow the sums of squares.
  const auto scaled = [](const std::vector<double>& v) {
    double m = 0.0;
    for (double e : v) m = std::max(m, std::fabs(e));
    std::vector<double> out(v);
    if (m > 0.0 && std::isfinite(m))
      for (double& e : out) e /= m;
    return out;
  };
  const std::vector<double> xs = scaled(x), ys = scaled(y);
  const double mx = std::accumulate(xs.begin(), xs.end(), 0.0) / n;
  const double my = std::accumulate(ys.begin(), ys.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    sxy += (xs[i] - mx) * (ys[i] - my);
    sxx += (xs[i] - mx) * (xs[i] - mx);
    syy += (ys[i] - my) * (ys[i] - my);
  }
  // A sample whose spread is at the rounding level of its values is
  // constant: the mean of 30 equal values can miss them by an ulp, and
  // r of that rounding noise is any number in [-1, 1].
  const double round_off = 1e-12 * std::sqrt(n);
  if (!(std::sqrt(sxx) > round_off) || !(std::sqrt(syy) > round_off)) return 0.0;
  const double r = sxy / std::sqrt(sxx * syy);
  return std::isfinite(r) ? r : 0.0;
}

}  // namespace golfdrive::optim

namespace golfdrive::optim {

CatalogVerdict catalogVerdict(const std::vector<double>& baseline_loss,
                              const std::vector<std::vector<double>>& candidate_loss, double family_alpha) {
  CatalogVerdict v;
  const std::size_t k = candidate_loss.size();
  v.critical_z = bonferroniCriticalZ(family_alpha, std::max<int>(1, static_cast<int>(k)));
  std::vector<double> mean(k, 0.0);
  for (std::size_t c = 0; c < k; ++c) {
    for (double l : candidate_loss[c]) mean[c] += l;
    mean[c] /= static_cast<double>(std::max<std::size_t>(1, candidate_loss[c].size()));
    v.z.push_back(pairedZ(baseline_loss, candidate_loss[c]));
    v.significant.push_back(v.z.back() > v.critical_z);
    if (v.significant.back() && (v.cause < 0 || mean[c] < mean[static_cast<std::size_t>(v.cause)])) v.cause = int(c);
  }
  if (v.cause < 0) return v;
  for (std::size_t c = 0; c < k; ++c)
    if (int(c) != v.cause && (v.runner_up < 0 || mean[c] < mean[static_cast<std::size_t>(v.runner_up)])) v.runner_up = int(c);
  if (v.runner_up >= 0) {
    v.z_vs_runner_up = pairedZ(candidate_loss[static_cast<std::size_t>(v.runner_up)],
                               candidate_loss[static_cast<std::size_t>(v.cause)]);
    v.distinct_from_runner_up = v.z_vs_runner_up > v.critical_z;
  }
  return v;
}

}  // namespace golfdrive::optim
