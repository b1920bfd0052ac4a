#pragma once
/// @file
/// Prescribed-grip mode (thesis Sec. 4.2, the shaft validation set-up): a
/// club driven by a measured grip motion, its deflections recorded.

#include <string>
#include <vector>

#include "shaft/club_model.h"
#include "shaft/deflection.h"

namespace golfdrive::shaft {

/// A measured grip motion: samples of the grip frame K's pose in Ground,
/// body-fixed Y-X-Z Euler angles (R_GK = Ry(a)·Rx(b)·Rz(c)).
struct GripMotion {
  std::vector<double> time_s;        ///< strictly increasing
  std::vector<SimTK::Vec3> p_GK;     ///< K's origin in Ground (m)
  std::vector<SimTK::Vec3> yxz_rad;  ///< (a, b, c) (rad)
};

struct PrescribedGripOptions {
  double pause_s = 1.0;             ///< static hold of the first sample before it
  double accuracy = 1e-6;           ///< integrator (RungeKuttaMerson) accuracy
  double sample_interval_s = 1e-3;  ///< output sampling
  double gravity_mps2 = 9.81;       ///< along −Y_G (0: none)
};

/// The deflection time series of a prescribed-grip run; the pause runs
/// over [t0 − pause_s, t0] of the motion's own clock.
struct PrescribedGripResult {
  std::vector<double> time_s;
  std::vector<ShaftDeflection> deflection;
  std::vector<double> p_GTip_speed_mps;  ///< speed of the shaft tip
  int steps = 0;                         ///< integrator steps taken
  double max_bending_slope_rad = 0.0;    ///< largest tip slope reached
  bool within_valid_range = true;        ///< slopes stayed under kModalSlopeLimit_rad
};

/// Drives the grip of the club `model` ("rigid" | "flexible") built from
/// `d` by `motion` (natural cubic splines of each channel, the pause
/// prepended as held samples), the shaft starting at its static
/// equilibrium under gravity, and simulates shaft and head alone.
/// Throws InputError for a motion with fewer than 4 samples or
/// non-increasing times.
PrescribedGripResult simulatePrescribedGrip(const ClubDescription& d, const std::string& model,
                                            const GripMotion& motion, const PrescribedGripOptions& options);

}  // namespace golfdrive::shaft
