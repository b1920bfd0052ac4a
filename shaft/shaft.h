#pragma once
/// @file
/// The club interface (thesis Sections 3.1 and 3.2): how a golf club joins a
/// Simbody golfer. The golfer knows the club only through ClubModel: it hands
/// the club its lead hand and the pose of the grip in that hand, and gets
/// back the bodies and frames it (and the impact event) needs. A rigid club
/// (RigidClub, here) and a flexible shaft (modal coordinates) implement the
/// same interface, so a scenario swaps them by configuration only.
///
/// Club grip frame K (every club): origin on the shaft axis at the centre of
/// the lead hand's grip; +y along the shaft axis from the tip toward the
/// butt; +x is the clubhead frame H's x axis (impact/impact.h) made
/// perpendicular to the shaft, so with the club undeformed and soled square
/// at address K's x points at the target and z = x × y leans away from the
/// golfer and up.

#include <Simbody.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "impact/impact.h"
#include "shaft/beam.h"

namespace golfdrive::shaft {

/// core's plain vector (module interfaces) as a Simbody vector.
inline SimTK::Vec3 toSimTK(const golfdrive::Vec3& v) { return {v.x, v.y, v.z}; }

/// What a club added to a multibody system gives back to the golfer and to
/// the impact event. The bodies are valid for the system they were added to.
struct ClubBodies {
  SimTK::MobilizedBody grip;             ///< body carrying the grip (and butt)
  SimTK::Transform X_GripBody_LeadGrip;  ///< frame K of the lead hand in `grip`
  SimTK::Transform X_GripBody_TrailGrip; ///< K moved hand_spacing down the shaft
  SimTK::MobilizedBody head;             ///< body carrying the clubhead
  SimTK::Transform X_HeadBody_H;         ///< clubhead frame H in `head`
  double total_mass_kg = 0.0;            ///< grip + shaft + head (+ any extra)
  /// Bending length of a flexible club (trail-hand clamp to tip); 0 for a
  /// rigid club. Sets the element's valid range (shaftRange()).
  double flexible_length_m = 0.0;
};

/// The undeformed club in its grip frame K, for setting up address: where
/// the clubhead frame and the butt are when nothing bends.
struct ClubGeometry {
  SimTK::Transform X_K_H;       ///< clubhead frame H in K (undeformed)
  SimTK::Vec3 p_KButt;          ///< grip end on the shaft axis, in K
  double hand_spacing_m = 0.0;  ///< lead to trail grip point along the shaft
  double length_m = 0.0;        ///< club length (definition in RigidClub)
  double lie_rad = 0.0;         ///< the head's lie angle
};

/// Abstract Simbody-facing club. Implementations are immutable after
/// construction; addTo may be called for any number of systems.
class ClubModel {
public:
  virtual ~ClubModel() = default;
  /// Registered name of the variant ("rigid", ...).
  virtual std::string name() const = 0;
  /// Adds the club's bodies to `matter` (and its internal forces, if any, to
  /// `forces`), carried by `lead_hand` with K placed at X_HandK in the hand.
  virtual ClubBodies addTo(SimTK::SimbodyMatterSubsystem& matter,
                           SimTK::GeneralForceSubsystem& forces,
                           const SimTK::MobilizedBody& lead_hand,
                           const SimTK::Transform& X_HandK) const = 0;
  virtual ClubGeometry geometry() const = 0;
};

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

/// One rigid body: grip, shaft and head welded to the lead hand.
class RigidClub final : public ClubModel {
public:
  /// Throws InputError if the description is not a physical club.
  explicit RigidClub(const ClubDescription& description);
  std::string name() const override { return "rigid"; }
  ClubBodies addTo(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
                   const SimTK::MobilizedBody& lead_hand,
                   const SimTK::Transform& X_HandK) const override;
  ClubGeometry geometry() const override;
  /// Mass properties of the whole club about K's origin, expressed in K.
  SimTK::MassProperties massPropertiesInK() const;
  const ClubDescription& description() const { return m_description; }

private:
  ClubDescription m_description;
  SimTK::Transform m_X_K_H;
  double m_tip_to_butt_m = 0.0;
};

struct ModalElementParams;

/// A club whose shaft bends in both planes and twists: the grip body welded
/// to the lead hand, the clubhead on five modal coordinates (tip
/// displacement and slope in the lead and toe planes, tip twist; beam.h)
/// from a clamp at the trail-hand grip point. The shaft's distributed mass
/// is split exactly between the two bodies (total mass, balance point and
/// moment of inertia about the butt as the continuous shaft's).
class FlexibleClub final : public ClubModel {
public:
  explicit FlexibleClub(const ClubDescription& description);
  std::string name() const override { return "flexible"; }
  ClubBodies addTo(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
                   const SimTK::MobilizedBody& lead_hand,
                   const SimTK::Transform& X_HandK) const override;
  ClubGeometry geometry() const override { return m_rigid.geometry(); }
  const ModalShaft& modal() const { return m_modal; }
  /// The flexible part between the clamp and the tip, for checks.
  const ShaftProfile& installedProfile() const { return m_installed; }
  const Clamp& clamp() const { return m_clamp; }
  const TipBody& tipBody() const { return m_tip; }
  /// Everything the modal element is built from (modal_element.h).
  const ModalElementParams& elementParams() const { return *m_params; }
  const SimTK::MassProperties& gripBodyMassInK() const { return m_grip_mass; }
  /// Head body (tip frame T: beam axes at the undeformed tip).
  SimTK::MassProperties headBodyMassInT() const;
  const SimTK::Transform& X_K_Clamp() const { return m_X_K_Clamp; }
  const SimTK::Transform& X_T_H() const { return m_X_T_H; }

private:
  ModalElementParams computeElementParams() const;
  SimTK::MassProperties computeGripBodyMass() const;
  RigidClub m_rigid;          // the same geometry (K, H, butt) as the rigid club
  ShaftProfile m_installed;   // the profile over the installed length
  Clamp m_clamp;
  TipBody m_tip;
  ModalShaft m_modal;
  double m_first_bending_rad_s = 0.0, m_torsion_rad_s = 0.0;
  SimTK::Transform m_X_K_Clamp, m_X_T_H;
  // Built once in the constructor (the geometric-stiffness table costs an
  // FE analysis): addTo then only builds the Simbody bodies.
  std::shared_ptr<const ModalElementParams> m_params;
  SimTK::MassProperties m_grip_mass;
};

/// Club variants by name: "rigid", "flexible".
std::vector<std::string> clubModelNames();
std::unique_ptr<ClubModel> makeClubModel(const std::string& name, const ClubDescription& d);


// ---- Club properties, deflection outputs -----------------------------------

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


// ---- The element's valid range, the shaft at rest ----------------------------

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
};
/// The range reading of `bodies` in `state` (any stage: only q is read), for
/// a per-sample `shaft_within_valid_range` flag next to shaftDeflection().
ShaftRange shaftRange(const ClubBodies& bodies, const SimTK::State& state);

/// Puts the shaft of `bodies` at its static equilibrium under gravity with
/// the grip held where `state` has it: every speed of the head set to zero,
/// its coordinates solved (Newton) so the gravity and elastic forces on them
/// balance. The start of a swing from a still address (a shaft released
/// undeformed at address rings at its first bending frequency through the
/// backswing). `state` must hold the rest of the system's pose; the system
/// is realised to Dynamics. No-op for a rigid club.
void settleShaftAtRest(const ClubBodies& bodies, SimTK::State& state);


// ---- Prescribed-grip mode (thesis Sec. 4.2: the shaft validation set-up) ----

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


// ---- Shaft tuning from measured deflections (thesis Sec. 4.2, Table 4.3) ----

/// One measured swing: the grip motion that drove it and the deflections
/// measured at `time_s` (the same clock), with the instant of impact.
struct MeasuredSwing {
  GripMotion grip;
  std::vector<double> time_s;
  std::vector<ShaftDeflection> deflection;
  double impact_time_s = 0.0;
  bool has_twist = true;  ///< false: the record carries no twist (twist_rad ignored)
};

struct ShaftTuningOptions {
  double train_fraction = 0.8;   ///< the rest are the test swings (at least one)
  std::uint64_t seed = 1;        ///< which swings are train and test
  bool fit_torsion = true;       ///< GJ scale (the twist record must carry it)
  bool fit_damping = true;       ///< the bending damping ratio
  int max_iterations = 25;       ///< Levenberg–Marquardt iterations
  int threads = 1;               ///< swings simulated in parallel
  PrescribedGripOptions simulation{0.2, 1e-5, 2e-3, 9.81};
};

/// Mean absolute error of the deflections at impact over a set of swings,
/// and the standard deviation of the absolute errors (thesis Table 4.3
/// gives MAE ± SD). Twist over the swings that carry it (twist_swings).
struct DeflectionError {
  double toe_down_mm = 0.0, lead_mm = 0.0, twist_deg = 0.0;
  double toe_down_sd_mm = 0.0, lead_sd_mm = 0.0, twist_sd_deg = 0.0;
  std::size_t twist_swings = 0;
};

struct ShaftTuningResult {
  ClubDescription fitted;             ///< the start club with the fitted EI, GJ, damping
  std::vector<double> ei_nodes_Nm2;   ///< fitted EI at the nodes below
  std::vector<double> node_x_m;       ///< nodes: clamp to tip of the installed shaft
  std::vector<std::size_t> train, test;
  DeflectionError train_mae, test_mae;  ///< at impact, as thesis Table 4.3
  DeflectionError start_test_mae;       ///< the start club's, for comparison
  DeflectionError start_train_mae;
  double gj_scale = 1.0;                ///< fitted GJ(x) / start GJ(x)
  int iterations = 0, simulations = 0;
  bool converged = false;
};

/// Fits EI(x) (a cubic: log EI at four nodes from the trail-hand clamp to
/// the tip; the butt end inside the hands cannot be seen by the swing and
/// keeps the start profile's shape), a GJ scale and the bending damping
/// ratio of `start` to the deflection histories of the training swings by
/// Levenberg–Marquardt (optim), with a smoothness prior on the third
/// difference of ln EI at the nodes (tuning.cpp: the EI fit alone is a flat
/// valley), then reports the impact MAE on train and test.
ShaftTuningResult tuneShaft(const ClubDescription& start, const std::vector<MeasuredSwing>& swings,
                            const ShaftTuningOptions& options);

}  // namespace golfdrive::shaft
