#pragma once
// The modal shaft element on Simbody (internal to shaft/): a clubhead body
// carried on five modal coordinates by MobilizedBody::FunctionBased, with
// the modal stiffness and damping as a Force::Custom.
#include <Simbody.h>


#include "shaft/beam.h"
#include "shaft/geometric_stiffness.h"
#include "shaft/shaft.h"  // kValidTipDeflectionFraction

namespace golfdrive::shaft {

/// Modal coordinates, in this order: lead tip displacement δy (m) and tip
/// slope θy (rad), toe-up tip displacement δz (m) and slope θz (rad),
/// tip twist φ (rad).
inline constexpr int kModalCoordinates = 5;
/// The mobility of modal coordinate i in the head's mobilizer, whose own
/// order puts the three rotation angles first (θy, θz, φ: the order the
/// FunctionBased mobilizer turns through them), then δy, δz. Simbody 3.7's
/// MobilizedBody::FunctionBased builds the rotation part of Ḣ as if
/// mobility k were the rate of the k-th rotation (FunctionBasedImpl::
/// buildHdot takes the first frame's angular velocity from u₀ alone and the
/// second's from every u but u₂); in any other order its Coriolis
/// accelerations are wrong once the shaft bends, and a free spinning club
/// gains or loses about 1 % of its energy in 0.5 s
/// (tests/shaft/flexible_club_test.cpp).
inline constexpr int kModalMobility[kModalCoordinates] = {3, 0, 4, 1, 2};

struct ModalElementParams {
  ModalShaft modal;             ///< stiffness, foreshortening, add-on mass
  TipBody tip;                  ///< the clubhead in beam axes at the tip
  double bending_damping_ratio = 0.02;   ///< ζ of the first bending mode
  double torsion_damping_ratio = 0.02;   ///< ζ of the twist mode
  double first_bending_rad_s = 0.0;      ///< ω1 for stiffness-proportional damping
  double torsion_rad_s = 0.0;
  /// The shaft's own centrifugal tension (geometric_stiffness.h), with the
  /// axial load estimated from the clamp's motion at force time: spin
  /// Ω⊥ from its angular velocity ω, and its outward axial acceleration
  /// from the steady-rotation estimate −(ω × v)·x (its true acceleration is
  /// not known when forces are computed), tension only. On by default:
  /// against a converged rigid-slice chain at 40 rad/s the plain element is
  /// −7.8 % in lead and −2.4 % in droop, the corrected one +2.1 % and
  /// +2.7 % (tests/shaft/nonlinear_spin_test.cpp).
  /// The correction is not a potential force: it does (small) work.
  bool geometric_stiffness = true;
  GeometricStiffness geometric;
};

/// Watches a run for tip deflections outside the element's valid range:
/// call check() with each accepted step's state (e.g. from a step
/// observer); read the counts after the run. A rigid club's head has no
/// modal coordinates and is never out of range.
class ModalRangeMonitor {
public:
  /// `valid_tip_deflection_m`: the largest trusted |(δy, δz)|.
  ModalRangeMonitor(const SimTK::MobilizedBody& head, double valid_tip_deflection_m)
      : m_head(head), m_valid_m(valid_tip_deflection_m) {}
  void check(const SimTK::State& state);
  bool exceeded() const { return m_steps_out > 0; }
  int stepsChecked() const { return m_steps; }
  int stepsOutOfRange() const { return m_steps_out; }
  double maxTipDeflection_m() const { return m_max_m; }
  double validTipDeflection_m() const { return m_valid_m; }
  double firstOutOfRange_s() const { return m_first_out_s; }  ///< < 0: never

private:
  SimTK::MobilizedBody m_head;
  double m_valid_m;
  int m_steps = 0, m_steps_out = 0;
  double m_max_m = 0.0, m_first_out_s = -1.0;
};

/// Mass properties of the head body in the tip frame: the clubhead plus the
/// rigid add-on that carries the shaft's modal mass (beam.h).
SimTK::MassProperties modalHeadBodyMass(const ModalElementParams& params);

/// Adds the head body on its modal mobilizer to `clamp_body`, whose frame
/// X_ClampF is the clamp (origin on the axis, axes = beam axes B). The head
/// body's frame is the tip frame (origin at the undeformed-shape tip, beam
/// axes); it carries the clubhead and the add-on. Returns the head body;
/// `work` is where the element's force integrates its damping and
/// tension-correction work (filled at topology).
SimTK::MobilizedBody::FunctionBased addModalHead(SimTK::SimbodyMatterSubsystem& matter,
                                                 SimTK::GeneralForceSubsystem& forces,
                                                 SimTK::MobilizedBody& clamp_body,
                                                 const SimTK::Transform& X_ClampF,
                                                 const ModalElementParams& params,
                                                 std::shared_ptr<ShaftWorkSlot> work);

}  // namespace golfdrive::shaft
