// Structure of residuals against features: correlations and quantile-binned
// means for numeric features, per-category means for categories. A pattern
// is flagged when it is beyond chance at a Bonferroni-corrected level over
// every (output, feature) pair examined.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "optim/optim.h"
#include "scenarios/diagnose/diagnose_internal.h"

namespace golfdrive::scenarios::diagnosis {
namespace {

constexpr int kBins = 5;

std::string rangeLabel(double lo, double hi) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "[%.4g, %.4g]", lo, hi);
  return buf;
}

FeatureStructure numericStructure(const NumericFeature& f, const std::string& output, const std::vector<double>& r_all) {
  FeatureStructure s;
  s.feature = f.name;
  s.output = output;
  std::vector<std::pair<double, double>> xy;
  for (std::size_t i = 0; i < r_all.size(); ++i)
    if (std::isfinite(r_all[i]) && std::isfinite(f.values[i])) xy.push_back({f.values[i], r_all[i]});
  if (xy.size() < 3) return s;
  std::vector<double> x, y;
  for (const auto& p : xy) x.push_back(p.first), y.push_back(p.second);
  s.correlation = optim::correlation(x, y);
  // Under no structure r·√n is approximately standard normal.
  s.z = std::fabs(s.correlation) * std::sqrt(double(xy.size()));
  std::stable_sort(xy.begin(), xy.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (int b = 0; b < kBins; ++b) {
    const std::size_t lo = xy.size() * b / kBins, hi = xy.size() * (b + 1) / kBins;
    if (hi <= lo) continue;
    double sum = 0.0;
    for (std::size_t k = lo; k < hi; ++k) sum += xy[k].second;
    s.bin_labels.push_back(rangeLabel(xy[lo].first, xy[hi - 1].first));
    s.bin_means.push_back(sum / double(hi - lo));
    s.bin_counts.push_back(static_cast<int>(hi - lo));
  }
  return s;
}

FeatureStructure categoricalStructure(const CategoricalFeature& f, const std::string& output,
                                      const std::vector<double>& r_all) {
  FeatureStructure s;
  s.feature = f.name;
  s.output = output;
  s.categorical = true;
  std::map<std::string, std::pair<double, int>> groups;
  double sum = 0.0, sq = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < r_all.size(); ++i) {
    if (!std::isfinite(r_all[i]) || f.values[i].empty()) continue;
    auto& g = groups[f.values[i]];
    g.first += r_all[i];
    g.second += 1;
    sum += r_all[i], sq += r_all[i] * r_all[i], ++n;
  }
  if (n < 3) return s;
  const double mean = sum / n, sd = std::sqrt(std::max(0.0, sq / n - mean * mean));
  for (const auto& [name, g] : groups) {
    const double m = g.first / g.second;
    s.bin_labels.push_back(name);
    s.bin_means.push_back(m);
    s.bin_counts.push_back(g.second);
    // Deviation of the group mean from the overall mean, in standard errors.
    if (sd > 0.0) s.z = std::max(s.z, std::fabs(m - mean) / (sd / std::sqrt(double(g.second))));
  }
  return s;
}

}  // namespace

std::vector<FeatureStructure> residualStructure(const ShotData& d,
                                                const std::vector<std::array<double, kOutputCount>>& residual,
                                                double alpha) {
  std::vector<FeatureStructure> out;
  for (int o = 0; o < kOutputCount; ++o) {
    if (!d.present[o]) continue;
    std::vector<double> r(residual.size());
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = residual[i][o];
    for (const auto& f : d.numeric) out.push_back(numericStructure(f, d.output_names[o], r));
    for (const auto& f : d.categorical) out.push_back(categoricalStructure(f, d.output_names[o], r));
  }
  // Two-sided tests; a category feature counts once per group.
  int tests = 0;
  for (const auto& s : out) tests += s.categorical ? std::max<int>(1, int(s.bin_labels.size())) : 1;
  const double z_crit = optim::bonferroniCriticalZ(alpha / 2.0, std::max(1, tests));
  for (auto& s : out) s.significant = s.z > z_crit;
  return out;
}

}  // namespace golfdrive::scenarios::diagnosis
