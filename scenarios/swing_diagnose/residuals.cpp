// Residuals of a model swing against the measured one on the normalised
// grid: z per point, block losses, the noise estimate and the structure per
// channel and phase.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/units.h"
#include "scenarios/swing_diagnose/swing_diagnose_internal.h"

namespace golfdrive::scenarios::swingdiag {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double displayFactor(bool is_length) { return is_length ? 1e3 : 1.0 / units::kRadPerDegree; }

ResidualSummary summarise(const std::string& phase, const std::vector<double>& r, const std::vector<double>& z,
                          const std::vector<double>& measured, const std::vector<double>& percent, double from,
                          double to, bool is_length) {
  ResidualSummary s;
  s.phase = phase;
  double sum = 0, sum2 = 0, sumz2 = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (percent[i] < from || percent[i] > to || !std::isfinite(r[i])) continue;
    const double v = r[i] * displayFactor(is_length);
    s.measured_mean_abs += std::fabs(measured[i]) * displayFactor(is_length);
    s.model_mean_abs += std::fabs(measured[i] - r[i]) * displayFactor(is_length);
    sum += v;
    sum2 += v * v;
    sumz2 += z[i] * z[i];
    s.max_abs = std::max(s.max_abs, std::fabs(v));
    ++s.count;
  }
  if (s.count > 0) {
    s.measured_mean_abs /= s.count;
    s.model_mean_abs /= s.count;
    s.bias = sum / s.count;
    s.rms = std::sqrt(sum2 / s.count);
    s.rms_sd = std::sqrt(sumz2 / s.count);
  }
  return s;
}

// What the residual says in the joint's own words (golfer/joints.cpp's
// positive direction), at its worst phase.
std::string reading(const std::string& channel, bool is_length, const ResidualSummary& w) {
  std::string positive = "toward the target";
  for (const auto& j : golfer::jointTable())
    if (channel == j.name) positive = j.positive;
  char b[400];
  std::snprintf(b, sizeof b,
                "%s, %s: measured - model %+.1f %s on average (+ = %s); mean |%s| measured %.1f, model %.1f: the "
                "model %s",
                channel.c_str(), w.phase.c_str(), w.bias, is_length ? "mm" : "deg", positive.c_str(),
                is_length ? "shift" : "angle", w.measured_mean_abs, w.model_mean_abs,
                w.model_mean_abs < w.measured_mean_abs ? (is_length ? "moves too little" : "under-rotates")
                                                       : (is_length ? "moves too far" : "over-rotates"));
  return b;
}

}  // namespace

std::vector<std::vector<double>> zResiduals(const Comparison& c, const ModelSwing& model) {
  std::vector<std::vector<double>> z;
  for (std::size_t ch = 0; ch < c.channels.size(); ++ch) {
    const NormalisedChannel& m = *c.measured->channel(c.channels[ch]);
    std::vector<double> zc(m.value.size(), kNaN);
    const NormalisedChannel* s = model.ok ? model.swing.channel(c.channels[ch]) : nullptr;
    for (std::size_t i = 0; i < m.value.size(); ++i) {
      if (!std::isfinite(m.value[i])) continue;
      const double r = s && std::isfinite(s->value[i]) ? (m.value[i] - s->value[i]) / c.scale[ch][i] : kFailedZ;
      zc[i] = r;
    }
    z.push_back(std::move(zc));
  }
  return z;
}

std::vector<double> blockLoss(const Comparison& c, const std::vector<std::vector<double>>& z) {
  std::vector<double> loss(c.fold_of_block.size(), 0.0);
  for (const auto& zc : z)
    for (std::size_t i = 0; i < zc.size(); ++i)
      if (std::isfinite(zc[i])) loss[std::size_t(c.block_of_point[i])] += zc[i] * zc[i];
  return loss;
}

double noiseSd(const std::vector<double>& r, bool is_length) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 1; i + 1 < r.size(); ++i) {
    if (!std::isfinite(r[i - 1]) || !std::isfinite(r[i]) || !std::isfinite(r[i + 1])) continue;
    const double e = (r[i - 1] - 2 * r[i] + r[i + 1]) / std::sqrt(6.0);
    sum += e * e;
    ++n;
  }
  const double floor = is_length ? kNoiseFloorLength_m : kNoiseFloorAngle_rad;
  return n > 0 ? std::max(floor, std::sqrt(sum / n)) : floor;
}

ResidualStructure residualStructure(const Comparison& c, const NormalisedSwing& model) {
  ResidualStructure out;
  double sumz2 = 0;
  int n = 0;
  for (std::size_t ch = 0; ch < c.channels.size(); ++ch) {
    const NormalisedChannel& m = *c.measured->channel(c.channels[ch]);
    const NormalisedChannel* s = model.channel(c.channels[ch]);
    std::vector<double> r(m.value.size(), kNaN), z(m.value.size(), kNaN);
    for (std::size_t i = 0; i < r.size(); ++i)
      if (s && std::isfinite(m.value[i]) && std::isfinite(s->value[i])) {
        r[i] = m.value[i] - s->value[i];
        z[i] = r[i] / c.scale[ch][i];
        sumz2 += z[i] * z[i];
        ++n;
      }
    ChannelResiduals cr;
    cr.name = c.channels[ch];
    cr.unit = m.is_length ? "mm" : "deg";
    cr.swing = summarise("swing", r, z, m.value, c.measured->percent, 0.0, 100.0, m.is_length);
    const ResidualSummary* worst = nullptr;
    for (const SwingPhase& p : swingPhases()) cr.phases.push_back(summarise(p.name, r, z, m.value, c.measured->percent, p.from_percent, p.to_percent, m.is_length));
    for (const auto& p : cr.phases)
      if (!worst || p.rms_sd > worst->rms_sd) worst = &p;
    if (worst) {
      if (worst->rms_sd > 1.0) cr.reading = reading(cr.name, m.is_length, *worst);
      if (worst->rms_sd > out.worst_rms_sd) {
        out.worst_rms_sd = worst->rms_sd;
        out.worst_channel = cr.name;
        out.worst_phase = worst->phase;
      }
    }
    out.channels.push_back(std::move(cr));
  }
  out.total_rms_sd = n > 0 ? std::sqrt(sumz2 / n) : 0.0;
  return out;
}

}  // namespace golfdrive::scenarios::swingdiag
