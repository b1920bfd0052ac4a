#pragma once
/// @file
/// The timing-noise study (thesis Sec. 5.2, Tables 5.5-5.6, Figs 5.3-5.4):
/// the scenario's drive is swung once as given (the nominal swing), then N
/// times with every timing of its activation schedule shifted by its own
/// uniform random offset in [-h, +h] (the thesis: ±6 ms, 100 swings). The
/// ball stays where the scenario tees it for every swing, and each swing's
/// impact is the drive's own clubface-ball contact event (drive.h).
///
///   task: noise
///   golfer, club, schedule, tee,    the drive, as a task simulate scenario
///   impact, swing, ball, weather,   (drive_config.h, flight_config.h);
///   flight, outputs                 `outputs.plots` alone applies here
///   seed: 1                         the default of noise.seed
///   noise:
///     swings: 100                   1..10000
///     timing_halfwidth_ms: 6        0..50: each of the 21 timings of the
///                                   schedule moves by U(-h, +h); the four
///                                   shoulder torque ratios stay
///     seed: 1                       0..2147483647 (default: the top-level seed)
///     threads: 0                    0..256, 0 = every hardware thread
///
/// A noisy schedule that breaks Table 3.4's sequencing (a generator off
/// before it is on, a downswing phase before its backswing one) keeps its
/// noisy times and has each violating later time moved to the earlier one;
/// a time below zero becomes zero. Such swings are counted.
///
/// Outputs in DIR: noise.csv (one row per swing), summary.json (the
/// nominal's key numbers; mean and standard deviation over the struck
/// swings; counts; the strike pattern's principal axis), plots/.

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "golfer/golfer.h"
#include "scenarios/drive/drive.h"
#include "scenarios/drive/timing_noise.h"
#include "scenarios/config/scenario.h"

namespace golfdrive::scenarios {

/// Every swing's offsets (s), drawn in swing order, timing after timing,
/// from one std::mt19937_64(seed) (drive/timing_noise.h): the same seed
/// gives the same offsets whatever the thread count.
std::vector<Timings> drawTimingOffsets(const NoiseOptions& options);

/// One swing of the study.
struct NoiseSwing {
  Timings offsets_s{};
  int sequencing_clamps = 0;
  /// "face" (struck and flown), "off_face", "missed", or "error" (a module
  /// rejected the swing; `error` says why).
  std::string strike;
  std::string error;
  /// The swing's numbers (noiseNumbers), in noiseNumberKeys() order; empty
  /// where the swing has none (no contact, not flown).
  std::vector<std::optional<double>> numbers;
  bool struck() const { return strike == "face"; }
  /// numbers[k] of noiseNumberKeys()[k] == key; throws for an unknown key.
  std::optional<double> number(const std::string& key) const;
};

struct NoiseRunOptions {
  int threads = 0;                 ///< > 0 replaces the scenario's noise.threads
  int swings = 0;                  ///< > 0 replaces the scenario's noise.swings
  std::ostream* log = nullptr;     ///< the printed summary
};

struct NoiseStudy {
  DriveResult nominal;
  std::vector<NoiseSwing> swings;
  nlohmann::json summary;          ///< summary.json's content
  double wall_s = 0.0;
  int threads = 1;
};

/// Runs the nominal swing, then the noisy swings in parallel (one rig and
/// one golfer system per worker), and writes DIR/noise.csv,
/// DIR/summary.json and (with outputs.plots) DIR/plots/strike_locations.png
/// and DIR/plots/landing.png.
NoiseStudy runNoiseStudy(const Scenario& scenario, const std::string& out_dir,
                         const NoiseRunOptions& options = {});

/// noise.csv: index, the 21 offsets (ms), sequencing_clamps, strike,
/// struck, then the numbers of noiseNumberKeys().
std::string noiseCsv(const std::vector<NoiseSwing>& swings);
/// The per-swing numbers of noise.csv and summary.json, in column order:
/// impact_time_s, the delivery (clubhead_speed_mph ... dynamic_loft_deg),
/// the strike location (toe_mm, up_mm, strike_distance_mm), the launch,
/// carry_yd, offline_yd, abs_offline_yd, apex_yd, landing_x_m, landing_z_m.
const std::vector<std::string>& noiseNumberKeys();
/// A drive's numbers in noiseNumberKeys() order: driveKeyNumbers' values
/// plus the strike's distance from the face centre, |offline| and the
/// landing point in Ground (null where the drive has none).
std::vector<std::optional<double>> noiseNumbers(const DriveResult& r);

/// The strike pattern on the face: the principal axes of the (toe, up)
/// scatter of every contact (on the face or off it).
struct StrikePattern {
  int count = 0;
  double mean_toe_mm = 0, mean_up_mm = 0;
  /// Major axis angle from +toe toward +up, deg in (-90, 90]: > 0 runs from
  /// low heel to high toe (thesis Fig. 5.3's pattern).
  double major_axis_deg = 0;
  double major_sd_mm = 0, minor_sd_mm = 0;          ///< SD along each axis
  double major_extent_mm = 0, minor_extent_mm = 0;  ///< max − min along each axis
  double toe_up_correlation = 0;
};
StrikePattern strikePattern(const std::vector<double>& toe_mm, const std::vector<double>& up_mm);
/// The pattern of a study's contacts.
StrikePattern noiseStrikePattern(const std::vector<NoiseSwing>& swings);

/// plots/strike_locations.png (toe vs up on the face outline, thesis Fig.
/// 5.3) and plots/landing.png (offline vs carry, Fig. 5.4) into `dir`.
void writeNoisePlots(const std::string& dir, const Scenario& scenario, const NoiseStudy& study);

}  // namespace golfdrive::scenarios
