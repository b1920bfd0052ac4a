// The rigid club (shaft.h): grip, shaft and clubhead as one body welded to
// the lead hand, built from a ClubDescription.
#include <cmath>

#include "core/input_error.h"
#include "shaft/shaft.h"

namespace golfdrive::shaft {
namespace {

using SimTK::Inertia;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

void requireIn(const char* name, double v, double lo, double hi, const char* unit) {
  if (!(v >= lo && v <= hi))
    throw InputError(std::string("club: ") + name + " = " + std::to_string(v) + " " + unit +
                     " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

// Inertia about K's origin of mass m whose central inertia (in K) is I_cg
// and whose centre is at p_KCg.
Inertia aboutOrigin(const Inertia& I_cg, double m, const Vec3& p_KCg) {
  return I_cg.shiftFromMassCenter(-p_KCg, m);
}

}  // namespace

RigidClub::RigidClub(const ClubDescription& d) : m_description(d) {
  // Ranges: the length's are club_description.h's; anything outside the
  // others is a typing error, not a club.
  requireIn("length_m", d.length_m, kMinClubLength_m, kMaxClubLength_m, "m");
  requireIn("shaft_mass_kg", d.shaft_mass_kg, 0.02, 0.2, "kg");
  requireIn("grip_mass_kg", d.grip_mass_kg, 0.0, 0.15, "kg");
  requireIn("grip_length_m", d.grip_length_m, 0.1, 0.4, "m");
  requireIn("butt_counterweight_kg", d.butt_counterweight_kg, 0.0, 0.1, "kg");
  requireIn("lead_grip_from_butt_m", d.lead_grip_from_butt_m, 0.0, 0.2, "m");
  requireIn("hand_spacing_m", d.hand_spacing_m, 0.0, 0.15, "m");
  requireIn("head.mass_kg", d.head.mass_kg, 0.1, 0.4, "kg");
  requireIn("head.lie_rad", d.head.lie_rad, 0.7, 1.3, "rad");

  const impact::Clubhead& h = d.head;
  // Shaft axis in H, tip toward grip (impact.h): (0, sin lie, -cos lie),
  // turned with the address face angle about the vertical.
  const Vec3 u_H = Rotation(-h.face_angle_rad, SimTK::YAxis) *
                   Vec3(0.0, std::sin(h.lie_rad), -std::cos(h.lie_rad));
  const Vec3 p_HTip = toSimTK(h.p_HShaftTip_InH);
  // Club length: along the shaft axis from the grip end to where the axis
  // meets the ground with the club soled at its lie; the sole sits half a
  // face height below the face centre. For a driver this is within a few mm
  // of the USGA 60-degree gauge reading.
  const double sole_y_H = -h.face_half_height_m;
  const double s_ground = (sole_y_H - p_HTip[1]) / u_H[1];  // < 0: below the tip
  m_tip_to_butt_m = d.length_m + s_ground;
  requireIn("length_m (tip to butt)", m_tip_to_butt_m, 0.6, 1.3, "m");
  const Vec3 p_HButt = p_HTip + m_tip_to_butt_m * u_H;
  const Vec3 p_HK = p_HButt - d.lead_grip_from_butt_m * u_H;
  const Vec3 x_H(1, 0, 0);
  const Vec3 x_K = (x_H - SimTK::dot(x_H, u_H) * u_H).normalize();
  const Rotation R_HK(SimTK::Mat33(x_K, u_H, SimTK::cross(x_K, u_H)), true);
  m_X_K_H = Transform(R_HK, p_HK).invert();
}

SimTK::MassProperties RigidClub::massPropertiesInK() const {
  const ClubDescription& d = m_description;
  const impact::Clubhead& h = d.head;
  // Head: its CG and central inertia given in H (impact.h).
  const Vec3 p_KHeadCg = m_X_K_H * toSimTK(h.p_HCg_InH);
  const auto& J = h.inertia_about_cg_InH;
  const Inertia I_head_H(J.xx, J.yy, J.zz, J.xy, J.xz, J.yz);
  const Inertia I_head_K = I_head_H.reexpress(~m_X_K_H.R());
  // Shaft: the profile's ρA(x) over the installed length (butt to hosel
  // tip), scaled to shaft_mass_kg; its CG and central inertia from the
  // mass moments about the butt, the tube's section inertia kept.
  const double y_butt = d.lead_grip_from_butt_m;
  const double r = 0.5 * d.shaft_butt_diameter_m;
  const auto tube = [r](double m, double len) {
    const double transverse = m * (len * len / 12.0 + r * r / 2.0);
    return Inertia(transverse, m * r * r, transverse);
  };
  const ShaftMassMoments mm = shaftMassMoments(d.shaft_profile, m_tip_to_butt_m);
  if (!(mm.mass_kg > 0.0))
    throw InputError("club: the shaft profile's mass per length integrates to a non-positive mass");
  const double scale = d.shaft_mass_kg / mm.mass_kg;
  const double x_cg = mm.first_kgm / mm.mass_kg;
  const double transverse =
      scale * (mm.second_kgm2 - mm.mass_kg * x_cg * x_cg + mm.section_transverse_kgm2);
  const Inertia shaft_central(transverse, scale * mm.section_polar_kgm2, transverse);
  const Vec3 p_KShaftCg(0, y_butt - x_cg, 0);
  // Grip: a uniform tube over grip_length from the butt.
  const Vec3 p_KGripCg(0, y_butt - 0.5 * d.grip_length_m, 0);

  // Butt counterweight: a point mass on the axis at the grip end.
  const Vec3 p_KButt(0, y_butt, 0);
  const double m_cw = d.butt_counterweight_kg;

  const double m = h.mass_kg + d.shaft_mass_kg + d.grip_mass_kg + m_cw;
  const Vec3 com = (h.mass_kg * p_KHeadCg + d.shaft_mass_kg * p_KShaftCg +
                    d.grip_mass_kg * p_KGripCg + m_cw * p_KButt) / m;
  const Inertia I_K = aboutOrigin(I_head_K, h.mass_kg, p_KHeadCg) +
                      aboutOrigin(shaft_central, d.shaft_mass_kg, p_KShaftCg) +
                      aboutOrigin(tube(d.grip_mass_kg, d.grip_length_m), d.grip_mass_kg, p_KGripCg) +
                      aboutOrigin(Inertia(0.0), m_cw, p_KButt);
  return SimTK::MassProperties(m, com, I_K);
}

ClubBodies RigidClub::addTo(SimTK::SimbodyMatterSubsystem& /*matter*/,
                            SimTK::GeneralForceSubsystem& /*forces*/,
                            const SimTK::MobilizedBody& lead_hand,
                            const Transform& X_HandK) const {
  SimTK::Body::Rigid body(massPropertiesInK());
  SimTK::MobilizedBody::Weld club(const_cast<SimTK::MobilizedBody&>(lead_hand), X_HandK, body,
                                  Transform());
  ClubBodies b;
  b.grip = club;
  b.X_GripBody_LeadGrip = Transform();
  b.X_GripBody_TrailGrip = Transform(Vec3(0, -m_description.hand_spacing_m, 0));
  b.head = club;
  b.X_HeadBody_H = m_X_K_H;
  b.total_mass_kg = massPropertiesInK().getMass();
  return b;
}

ClubGeometry RigidClub::geometry() const {
  ClubGeometry g;
  g.X_K_H = m_X_K_H;
  g.p_KButt = Vec3(0, m_description.lead_grip_from_butt_m, 0);
  g.hand_spacing_m = m_description.hand_spacing_m;
  g.length_m = m_description.length_m;
  g.lie_rad = m_description.head.lie_rad;
  return g;
}

// The registry of club models by name: adding a variant is adding an entry
// here; a scenario's club.model picks it, and nothing else names them.
namespace {

struct NamedClubModel {
  const char* name;
  std::unique_ptr<ClubModel> (*make)(const ClubDescription&);
};

const std::vector<NamedClubModel>& clubModelRegistry() {
  static const std::vector<NamedClubModel> models = {
      // Thesis Sec. 3.1: the club as one rigid body (the golfer's own tests).
      {"rigid", [](const ClubDescription& d) -> std::unique_ptr<ClubModel> { return std::make_unique<RigidClub>(d); }},
      // Thesis Sec. 3.2: the shaft as a modal element (flexible_club.cpp).
      {"flexible", [](const ClubDescription& d) -> std::unique_ptr<ClubModel> { return std::make_unique<FlexibleClub>(d); }},
  };
  return models;
}

}  // namespace

std::vector<std::string> clubModelNames() {
  std::vector<std::string> names;
  for (const auto& m : clubModelRegistry()) names.emplace_back(m.name);
  return names;
}

std::unique_ptr<ClubModel> makeClubModel(const std::string& name, const ClubDescription& d) {
  for (const auto& m : clubModelRegistry())
    if (name == m.name) return m.make(d);
  throw InputError("club model '" + name + "' is unknown; known: " + knownNames(clubModelNames()));
}

}  // namespace golfdrive::shaft
