#pragma once
/// @file
/// The `noise:` section of a task noise scenario (thesis Sec. 5.2): how
/// many noisy swings, how wide the timing noise, which seed and threads.
/// tasks/noise_task.h runs the study.
///
///   noise:
///     swings: 100                   1..10000
///     timing_halfwidth_ms: 6        0..50
///     seed: 1                       0..2147483647 (default: the top-level seed)
///     threads: 0                    0..256, 0 = every hardware thread

#include <cstdint>

#include "scenarios/config/yaml_reader.h"

namespace golfdrive::scenarios {

/// The `noise:` section, SI.
struct NoiseOptions {
  int swings = 100;                   ///< thesis Sec. 5.2: 100 noisy swings
  double timing_halfwidth_s = 0.006;  ///< thesis Sec. 5.2: ±6 ms
  std::uint64_t seed = 1;
  int threads = 0;                    ///< 0: optim::hardwareThreads()
};

/// Reads the section's keys, each defaulting to `defaults`; unknown keys
/// are an InputError (YamlMap::finish).
NoiseOptions readNoiseOptions(const YamlMap& section, NoiseOptions defaults);

}  // namespace golfdrive::scenarios
