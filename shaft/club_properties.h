#pragma once
/// @file
/// What a clubmaker measures on a club (thesis Sec. 4.2): mass, balance,
/// swingweight, moment of inertia and shaft frequency, from its
/// description alone.

#include <string>

#include "shaft/beam.h"
#include "shaft/club_description.h"

namespace golfdrive::shaft {

/// What a clubmaker measures on the assembled, undeformed club: mass, balance
/// point and swingweight on a 14 in (Lorythmic) fulcrum scale, moment of
/// inertia about the butt, and the shaft frequency on a 5 in analyser clamp.
struct ClubProperties {
  double total_mass_kg = 0.0;
  double shaft_mass_kg = 0.0;              ///< installed shaft, ∫ρA over its length
  double installed_shaft_length_m = 0.0;   ///< butt to hosel tip along the axis
  double balance_point_from_butt_m = 0.0;  ///< CG projected on the shaft axis
  double swingweight_inoz = 0.0;           ///< weight moment about the 14 in fulcrum
  double swingweight_points = 0.0;         ///< Lorythmic points from A0 (D0 = 30)
  double moi_about_butt_kgm2 = 0.0;        ///< about K's z axis through the butt (swing plane)
  double analyser_cpm = 0.0;               ///< first bending, 5 in clamp (FE, lead plane)
};

/// Swingweight scale (Lorythmic, fulcrum 14 in from the butt): D0 = 214
/// in·oz, 1.75 in·oz per point (about 50 g·in; Tutelman, "Estimating heft").
inline constexpr double kSwingweightFulcrum_m = 0.3556;
inline constexpr double kSwingweightD0_inoz = 214.0;
inline constexpr double kSwingweightInozPerPoint = 1.75;

/// Properties of `d` (throws InputError for a non-physical club).
ClubProperties clubProperties(const ClubDescription& d);
/// Length of the installed shaft, butt to hosel tip (m).
double installedShaftLength_m(const ClubDescription& d);
/// ∫ρA dx over [0, length_m] of the profile (kg).
double shaftMass_kg(const ShaftProfile& profile, double length_m);
/// The shaft's mass integrals over [0, length_m] from the butt: ∫ρA,
/// ∫ρA x, ∫ρA x² (the moments about the butt), and the thin tube's section
/// inertias ∫½ρJ (transverse) and ∫ρJ (polar) per beam.h.
struct ShaftMassMoments {
  double mass_kg = 0.0, first_kgm = 0.0, second_kgm2 = 0.0;
  double section_transverse_kgm2 = 0.0, section_polar_kgm2 = 0.0;
};
ShaftMassMoments shaftMassMoments(const ShaftProfile& profile, double length_m);
/// "D3", "C9.5": the Lorythmic label of a point count from A0 (to 0.5).
std::string swingweightLabel(double points);

}  // namespace golfdrive::shaft
