#pragma once
/// @file
/// Shaft tasks behind `golfdrive shaft`: the measured grip-motion CSV of the
/// prescribed-grip mode and the deflection time-series CSV it writes.
///
/// Grip CSV (header row, one row per sample, thesis Sec. 4.1.5 frames):
///   time_s, x_m, y_m, z_m            grip frame K's origin in Ground
///   euler_y_deg, euler_x_deg, euler_z_deg
///                                    body-fixed Y-X-Z Euler angles of K
/// Every cell required and finite; time strictly increasing.
///
/// Deflection CSV: time_s, toe_down_mm, lead_mm, twist_deg, tip_speed_mps
/// (thesis Sec. 4.1.5 definitions, shaft.h ShaftDeflection).
///
/// Measured swings for `golfdrive shaft tune` (a folder DIR):
///   DIR/swings.csv      index: file, impact_time_s (one row per swing; file
///                       relative to DIR; impact within the swing's times)
///   DIR/<file>          one swing: the grip columns above (angles as
///                       euler_*_deg or euler_*_rad), and the deflections
///                       measured at the same instants: lead_mm, toe_down_mm
///                       (|.| <= 500 mm), optional twist_deg (|.| <= 90 deg).
/// Every cell required and finite; a bad cell is an InputError naming the
/// file, line and column, and the expected range.

#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/config/club_config.h"

#include "shaft/shaft.h"

namespace golfdrive::scenarios {

shaft::GripMotion loadGripMotionCsv(const std::string& path);
std::string deflectionCsv(const shaft::PrescribedGripResult& r);

/// A swing-like grip motion (for benchmarks and synthetic measured data):
/// a planar downswing of duration T in a plane tilted `tilt_rad` about the
/// target line (X_G). The lead arm (0.6 m from a fixed hub 1.5 m up) turns
/// from −2.2 s rad to straight down along a smoothstep (the hands slow into
/// impact); the club turns from −3.8 s rad (s = backswing_scale) as
/// 1 − (2u³ − u⁴), u = t/T, reaching full speed with zero angular
/// acceleration at impact (u = 1, t = T): ~25 rad/s for T = 0.3 s. Runs
/// `run_past` × T, sampled every 1 ms.
shaft::GripMotion syntheticDownswing(double downswing_s, double backswing_scale, double tilt_rad,
                                     double run_past = 1.1);

/// The shape of one syntheticDownswing.
struct SwingShape {
  double downswing_s = 0.3, backswing_scale = 1.0, tilt_rad = 0.8;
};
/// `count` shapes drawn uniformly (seeded, the same on every platform):
/// downswing 0.27-0.33 s, backswing scale 0.9-1.1, plane tilt 0.7-0.9 rad.
std::vector<SwingShape> randomSwingShapes(int count, std::uint64_t seed);

/// A synthetic measured swing: `club` driven through the shape's grip
/// motion at a tight accuracy (1e-7, tighter than a fit uses) with the
/// pause and gravity of `options`; the deflections "measured" at every
/// grip sample from t = 0; impact at the end of the downswing.
shaft::MeasuredSwing syntheticMeasuredSwing(const shaft::ClubDescription& club, const SwingShape& shape,
                                            const shaft::PrescribedGripOptions& options);

/// One measured swing as CSV (time_s, x_m, y_m, z_m, euler_y_rad,
/// euler_x_rad, euler_z_rad, lead_mm, toe_down_mm[, twist_deg]).
std::string measuredSwingCsv(const shaft::MeasuredSwing& swing);
/// Writes DIR/swing_NN.csv and DIR/swings.csv.
void writeMeasuredSwings(const std::string& dir, const std::vector<shaft::MeasuredSwing>& swings);
/// Reads DIR/swings.csv and the swings it lists (`files`: their paths).
std::vector<shaft::MeasuredSwing> loadMeasuredSwings(const std::string& dir,
                                                     std::vector<std::string>* files = nullptr);

/// A club file (the keys of club_config.h, head inline) that loadClubFile
/// reads back to `club`'s description (the butt trim already applied).
std::string clubYaml(const ClubConfig& club);

}  // namespace golfdrive::scenarios
