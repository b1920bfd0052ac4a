#pragma once
/// @file
/// A club as a buyer describes it (thesis Table 4.2): length, masses, grip,
/// head and the shaft's stiffness profile, SI. Every club model is built
/// from one; no Simbody here.

#include "core/units.h"
#include "impact/impact.h"
#include "shaft/beam.h"

namespace golfdrive::shaft {

/// The club lengths every club model and reader accepts (RigidClub's
/// definition of length): the Rules of Golf cap a club at 48 in (Equipment
/// Rules, Part 2, 1c); 30 in covers a putter. Exactly inToM() of the inch
/// figures, so a file's 48 in is inside.
inline constexpr double kMinClubLength_m = units::inToM(30.0);
inline constexpr double kMaxClubLength_m = units::inToM(48.0);

/// A club as a buyer describes it; SI inside (YAML in scenarios/ converts).
/// Defaults: a typical 45.75 in driver (sources in rigid_club.cpp).
struct ClubDescription {
  double length_m = 1.16205;           ///< 45.75 in, thesis Table 4.2 drivers A1/B1
  double shaft_mass_kg = 0.062;        ///< 55-70 g driver shafts (data.md)
  double grip_mass_kg = 0.050;         ///< standard rubber grip
  double grip_length_m = 0.267;        ///< 10.5 in standard grip
  double butt_counterweight_kg = 0.0;  ///< point mass in the butt end (thesis driver A1: 8 g)
  double lead_grip_from_butt_m = 0.055;///< lead-hand centre below the grip end
  double hand_spacing_m = 0.060;       ///< interlocked hands, thesis Sec. 3.1.1
  double shaft_butt_diameter_m = 0.0155;
  impact::Clubhead head = impact::defaultDriverHead();
  /// The flexible club's shaft: distributed mass and stiffness (beam.h),
  /// and stiffness-proportional modal damping, as the damping ratio of the
  /// first bending and of the twist mode. (The rigid club distributes
  /// shaft_mass_kg as the profile's ρA(x) over the installed length: exact
  /// when shaft_mass_kg is the profile's ∫ρA, as the club files set it.)
  ShaftProfile shaft_profile;
  double bending_damping_ratio = 0.02;
  double torsion_damping_ratio = 0.02;
};

}  // namespace golfdrive::shaft
