#pragma once
/// @file
/// The shaft in a swing: its deflection as the thesis measures it (Sec.
/// 4.1.5), where it sits against the modal element's valid range, and its
/// static equilibrium at address.

#include <array>

#include "shaft/club_model.h"

namespace golfdrive::shaft {

/// Shaft deflection as the thesis measures it (Section 4.1.5): the
/// displacement of the lower shaft (the point where the shaft enters the
/// hosel) relative to the grip frame K, against where the undeformed club
/// puts it, expressed in K; and the twist between the two frames.
struct ShaftDeflection {
  double toe_down_m = 0.0;  ///< along −z_K (droop, toward the sole: +)
  double lead_m = 0.0;      ///< along x_K (toward the target at address: +)
  double twist_rad = 0.0;   ///< head rotation about the butt-to-tip axis (−y_K)
};
/// Deflection of the club in `state` (realised to Position); `p_HTip` is
/// the shaft tip in the clubhead frame H (impact::Clubhead::p_HShaftTip_InH).
/// Zero for a rigid club.
ShaftDeflection shaftDeflection(const ClubBodies& bodies, const ClubGeometry& geometry,
                                const SimTK::Vec3& p_HTip, const SimTK::State& state);

/// The modal element's small-deflection kinematics hold for tip slopes up to
/// ~0.25 rad (geometric stiffening and foreshortening are second order
/// beyond it) and tip deflections up to ~0.15 of the flexible length
/// (shaft-notes: every modal variant failed for larger deflections, while
/// real swings deflect the tip by tens of millimetres).
inline constexpr double kModalSlopeLimit_rad = 0.25;
inline constexpr double kValidTipDeflectionFraction = 0.15;

/// Where a club's state sits against the element's valid range.
struct ShaftRange {
  double tip_deflection_m = 0.0;   ///< |(δy, δz)|: tip off the clamp's axis
  double bending_slope_rad = 0.0;  ///< |(θy, θz)|: tip slope from the clamp's axis
  /// Both under their limits (kValidTipDeflectionFraction · flexible
  /// length, kModalSlopeLimit_rad). Always true for a rigid club.
  bool within_valid_range = true;
  /// The larger of deflection / its limit and slope / its limit: at most 1
  /// inside the range (0 for a rigid club).
  double fraction_of_range = 0.0;
};
/// A flexible club's five modal coordinates in `state`: lead tip
/// displacement δy (m) and slope θy (rad), toe-up δz (m) and θz (rad),
/// twist φ (rad). All zero for a rigid club.
std::array<double, 5> modalCoordinates(const ClubBodies& bodies, const SimTK::State& state);
/// Sets modal coordinate `index` (modalCoordinates()'s order) of a flexible
/// club; no-op for a rigid club.
void setModalCoordinate(const ClubBodies& bodies, SimTK::State& state, int index, double value);

/// The range reading of `bodies` in `state` (any stage: only q is read), for
/// a per-sample `shaft_within_valid_range` flag next to shaftDeflection().
ShaftRange shaftRange(const ClubBodies& bodies, const SimTK::State& state);

/// The shaft's non-conservative work since the swing's start, J: its
/// stiffness-proportional damping (≤ 0) and the tension correction K_g q,
/// whose stiffness follows the clamp's motion (geometric_stiffness.h) and
/// so is not a potential force. With the elastic energy ½ qᵀKq in the
/// system's potential energy, these close the swing's power balance. Zero
/// for a rigid club. `state` realised to Dynamics or later (any stage for z).
struct ShaftWork {
  double damping_J = 0.0;
  double tension_correction_J = 0.0;
};
ShaftWork shaftWork(const ClubBodies& bodies, const SimTK::State& state);

/// Puts the shaft of `bodies` at its static equilibrium under gravity with
/// the grip held where `state` has it: every speed of the head set to zero,
/// its coordinates solved (Newton) so the gravity and elastic forces on them
/// balance. The start of a swing from a still address (a shaft released
/// undeformed at address rings at its first bending frequency through the
/// backswing). `state` must hold the rest of the system's pose; the system
/// is realised to Dynamics. No-op for a rigid club.
void settleShaftAtRest(const ClubBodies& bodies, SimTK::State& state);

/// The quasi-static tip coordinates (δy, θy, δz, θz; m and rad, beam.h) of
/// `club` in `state` (realised to Acceleration): what the shaft would bend
/// to if its modes were infinitely fast, loaded by gravity and the inertial
/// load of the clamp's rigid motion. Against the modal coordinates it tells
/// a deflection from load from one from ringing (golfdrive bench flexible).
std::array<double, 4> quasiStaticTipCoordinates(const FlexibleClub& club, const ClubBodies& bodies,
                                                const SimTK::State& state);

}  // namespace golfdrive::shaft
