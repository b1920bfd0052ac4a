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

#include <memory>
#include <string>
#include <vector>

#include "impact/impact.h"
#include "shaft/beam.h"
#include "shaft/club_description.h"

namespace golfdrive::shaft {

/// core's plain vector (module interfaces) as a Simbody vector.
inline SimTK::Vec3 toSimTK(const golfdrive::Vec3& v) { return {v.x, v.y, v.z}; }

/// What a club added to a multibody system gives back to the golfer and to
/// the impact event. The bodies are valid for the system they were added to.
/// Where a flexible shaft integrates its non-conservative work: two Z
/// variables of the force subsystem (damping, then the tension correction),
/// allocated when the system's topology is realised.
struct ShaftWorkSlot {
  SimTK::SubsystemIndex subsystem;
  SimTK::ZIndex first;
};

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
  /// The flexible shaft's work ledger (shaftWork(), deflection.h); null
  /// for a rigid club.
  std::shared_ptr<ShaftWorkSlot> shaft_work;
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
  const SimTK::MassProperties& gripBodyMassInK() const { return m_grip_mass; }
  /// Head body (tip frame T: beam axes at the undeformed tip).
  SimTK::MassProperties headBodyMassInT() const;
  const SimTK::Transform& X_K_Clamp() const { return m_X_K_Clamp; }
  const SimTK::Transform& X_T_H() const { return m_X_T_H; }

private:
  /// Everything the modal element is built from (modal_element.h).
  const ModalElementParams& elementParams() const { return *m_params; }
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

}  // namespace golfdrive::shaft
