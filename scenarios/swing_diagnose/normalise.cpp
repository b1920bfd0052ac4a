// Event normalisation (thesis Sec. 4.1.5 and Fig. 4.8's swing progression):
// address 0 %, top kTopPercent, impact 100 %, piecewise linear in time, and
// the phases on that clock.
#include <cmath>
#include <limits>

#include "scenarios/swing_diagnose/swing_diagnose.h"

namespace golfdrive::scenarios {
namespace {

// Linear interpolation of (t, v) at time `at` between the finite samples on
// either side; NaN when there is none on one side.
double interpolate(const std::vector<double>& t, const std::vector<double>& v, double at) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::size_t hi = 0;
  while (hi < t.size() && t[hi] < at) ++hi;
  if (hi < t.size() && t[hi] == at && std::isfinite(v[hi])) return v[hi];
  std::size_t lo = hi;
  while (lo > 0 && !std::isfinite(v[lo - 1])) --lo;
  while (hi < t.size() && !std::isfinite(v[hi])) ++hi;
  if (lo == 0 || hi >= t.size()) return nan;
  const double f = (at - t[lo - 1]) / (t[hi] - t[lo - 1]);
  return v[lo - 1] + f * (v[hi] - v[lo - 1]);
}

}  // namespace

double timeAtPercent(const SwingEventTimes& e, double percent) {
  if (percent <= kTopPercent) return e.address_s + percent / kTopPercent * (e.top_s - e.address_s);
  return e.top_s + (percent - kTopPercent) / (100.0 - kTopPercent) * (e.impact_s - e.top_s);
}

const NormalisedChannel* NormalisedSwing::channel(const std::string& name) const {
  for (const auto& c : channels)
    if (c.name == name) return &c;
  return nullptr;
}

NormalisedSwing normaliseSwing(const SwingKinematics& k, const SwingEventTimes& events) {
  NormalisedSwing n;
  n.events = events;
  std::vector<double> times;
  for (int i = 0; i < kSwingGridPoints; ++i) {
    n.percent.push_back(100.0 * i / (kSwingGridPoints - 1));
    times.push_back(timeAtPercent(events, n.percent.back()));
  }
  for (const KinematicChannel& c : k.channels) {
    NormalisedChannel out;
    out.name = c.name;
    out.is_length = c.is_length;
    for (double t : times) out.value.push_back(interpolate(k.time_s, c.value, t));
    if (!c.sd.empty())
      for (double t : times) out.sd.push_back(interpolate(k.time_s, c.sd, t));
    n.channels.push_back(std::move(out));
  }
  n.impact_clubhead_speed_mps = k.clubhead_speed_mps.empty()
                                    ? std::numeric_limits<double>::quiet_NaN()
                                    : interpolate(k.time_s, k.clubhead_speed_mps, events.impact_s);
  return n;
}

const std::vector<SwingPhase>& swingPhases() {
  static const std::vector<SwingPhase> phases = {
      {"backswing", 0.0, kTopPercent},
      {"early_downswing", kTopPercent, 0.5 * (kTopPercent + 100.0)},
      {"late_downswing", 0.5 * (kTopPercent + 100.0), 100.0},
  };
  return phases;
}

}  // namespace golfdrive::scenarios
