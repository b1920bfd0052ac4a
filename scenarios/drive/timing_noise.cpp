// Timing noise on an activation schedule (timing_noise.h).
#include "scenarios/drive/timing_noise.h"

#include <algorithm>
#include <random>
#include <stdexcept>

#include "scenarios/drive/schedule_space.h"

namespace golfdrive::scenarios {
namespace {

using golfer::ActivationSchedule;

// The 21 timings are the time variables of the optimisation's space
// (schedule_space.h: Table 3.4's variables in its order, and its sequencing
// pairs, the ones the schedule reader checks); the four shoulder torque
// ratios are not timings.
const ScheduleSpace& timingSpace() {
  static const ScheduleSpace space;
  return space;
}

const std::array<std::size_t, kNumTimings>& timingIndices() {
  static const std::array<std::size_t, kNumTimings> indices = [] {
    std::array<std::size_t, kNumTimings> idx{};
    std::size_t n = 0;
    const auto& vars = timingSpace().variables();
    for (std::size_t i = 0; i < vars.size(); ++i)
      if (vars[i].is_time) {
        if (n == idx.size()) throw std::logic_error("noise: more timings than kNumTimings");
        idx[n++] = i;
      }
    if (n != idx.size()) throw std::logic_error("noise: fewer timings than kNumTimings");
    return idx;
  }();
  return indices;
}

}  // namespace

const std::array<const char*, kNumTimings>& timingNames() {
  static const std::array<const char*, kNumTimings> names = [] {
    std::array<const char*, kNumTimings> n{};
    for (int i = 0; i < kNumTimings; ++i)
      n[i] = timingSpace().variables()[timingIndices()[i]].name.c_str();
    return n;
  }();
  return names;
}

Timings timingsOf(const ActivationSchedule& s) {
  const std::vector<double> x = timingSpace().toVector(s);
  Timings t{};
  for (int i = 0; i < kNumTimings; ++i) t[i] = x[timingIndices()[i]];
  return t;
}

void setTimings(ActivationSchedule& s, const Timings& t_s) {
  std::vector<double> x = timingSpace().toVector(s);
  for (int i = 0; i < kNumTimings; ++i) x[timingIndices()[i]] = t_s[i];
  s = timingSpace().toSchedule(x);
}

std::vector<Timings> drawTimingOffsets(int count, double halfwidth_s, std::uint64_t seed) {
  // The thesis drew its noise with MATLAB's rand (uniform); one generator
  // in swing order makes every swing's offsets independent of who runs it.
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Timings> offsets(static_cast<std::size_t>(std::max(count, 0)));
  for (auto& swing : offsets)
    for (double& dt : swing) dt = halfwidth_s * unit(rng);
  return offsets;
}

NoisySchedule noisySchedule(const ActivationSchedule& nominal, const Timings& offsets_s) {
  NoisySchedule out;
  out.schedule = nominal;  // the shoulder torque ratios stay
  Timings t = timingsOf(nominal);
  for (int i = 0; i < kNumTimings; ++i) {
    t[i] += offsets_s[i];
    if (t[i] < 0.0) t[i] = 0.0, ++out.sequencing_clamps;  // nothing switches before the swing starts
  }
  setTimings(out.schedule, t);
  // Each chain front to back, so a moved time carries on down its chain.
  std::vector<double> x = timingSpace().toVector(out.schedule);
  for (const ScheduleSpace::Pair& q : timingSpace().constraints())
    if (x[q.later] < x[q.earlier]) x[q.later] = x[q.earlier], ++out.sequencing_clamps;
  out.schedule = timingSpace().toSchedule(x);
  return out;
}

}  // namespace golfdrive::scenarios
