#pragma once
// "Measured" swings for the diagnose-swing tests, made independently of the
// diagnosis: the drive of a golfer (with whatever hidden change the test
// sets on its GolferParams) read as its swing.csv would be, plus
// marker-like noise on the angles and offsets of a test's choosing.
#include <cstdint>
#include <functional>

#include "scenarios/config/scenario.h"
#include "scenarios/swing_diagnose/swing_diagnose.h"

namespace golfdrive::scenarios::testing {

struct GeneratedSwing {
  SwingKinematics kinematics;
  double top_s = 0.0, crossing_s = 0.0;   ///< the golfer's own tracker
  double clubhead_speed_mph = 0.0;   ///< at the crossing of the address face plane
  bool struck = false;
  double carry_yd = 0.0;
};

/// The nominal scenario's drive with `golfer` (default: the scenario's).
/// `angle_noise_deg`, `shift_noise_mm`: Gaussian white noise per 2 ms
/// sample (seeded). `edit(time_s, channel, value_si)` returns the value to
/// record (an offset the test plants).
GeneratedSwing generateSwing(const golfer::GolferParams& golfer, double angle_noise_deg, double shift_noise_mm,
                             std::uint64_t seed,
                             const std::function<double(double, const std::string&, double)>& edit = {});

const DriveSetup& nominalSetup();

}  // namespace golfdrive::scenarios::testing
