#pragma once
/// @file
/// Timing noise on an activation schedule (thesis Sec. 5.2): the 21 timings
/// of Table 3.4, seeded uniform offsets in [-h, +h] on each of them, and the
/// noisy schedule with its sequencing kept. One home for the perturbation
/// that `golfdrive noise` (tasks/noise_task.h) studies and that the robust
/// swing cost (robust_cost.h) averages over.

#include <array>
#include <cstdint>
#include <vector>

#include "golfer/golfer.h"

namespace golfdrive::scenarios {

/// The 21 timing variables of Table 3.4 (the schedule's `..._s` keys).
inline constexpr int kNumTimings = 21;
using Timings = std::array<double, kNumTimings>;
/// Their schedule key names, in ActivationSchedule's order.
const std::array<const char*, kNumTimings>& timingNames();
Timings timingsOf(const golfer::ActivationSchedule& s);
void setTimings(golfer::ActivationSchedule& s, const Timings& t_s);

/// `count` sets of offsets (s), drawn set after set, timing after timing,
/// from one std::mt19937_64(seed), each uniform in [-halfwidth_s,
/// +halfwidth_s]: the same seed gives the same offsets whoever asks and
/// whatever the thread count (the first k sets of a longer draw are the
/// k sets of a shorter one).
std::vector<Timings> drawTimingOffsets(int count, double halfwidth_s, std::uint64_t seed);

/// A noisy schedule and how many of its times had to be moved to keep the
/// sequencing (0: the noisy times as drawn).
struct NoisySchedule {
  golfer::ActivationSchedule schedule;
  int sequencing_clamps = 0;
};
/// `nominal` with its timings shifted by `offsets_s`; the shoulder torque
/// ratios stay. A time below zero becomes zero; a later time of a
/// sequencing pair that falls before its earlier one is moved to it
/// (each chain front to back).
NoisySchedule noisySchedule(const golfer::ActivationSchedule& nominal, const Timings& offsets_s);

}  // namespace golfdrive::scenarios
