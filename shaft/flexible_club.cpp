// The flexible club (shaft.h): grip body carried by the lead hand, the
// clubhead on the modal shaft element from the trail-hand clamp, and the
// shaft's distributed mass split exactly between the two (beam.h).
#include <array>
#include <cmath>

#include "core/input_error.h"
#include "shaft/shaft.h"
#include "shaft/modal_element.h"

namespace golfdrive::shaft {
namespace {

using SimTK::Inertia;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

// ∫ρA x^k dx over [0, L] by composite Gauss–Legendre (cubic ρA: exact).
double massMoment(const ShaftProfile& s, double L, int k) {
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  const int n = 64;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (double xi : g) {
      const double x = (i + xi) * L / n;
      sum += 0.5 * (L / n) * s.massPerLength(x) * std::pow(x, k);
    }
  return sum;
}

}  // namespace

FlexibleClub::FlexibleClub(const ClubDescription& d) : m_rigid(d) {
  const ClubGeometry g = m_rigid.geometry();
  const double butt_y = g.p_KButt[1];
  // Installed shaft: from the butt down to the hosel tip.
  const Vec3 p_KTip = g.X_K_H * toSimTK(d.head.p_HShaftTip_InH);
  // The profile is given over the raw shaft from its butt; the club uses
  // its first `installed` metres (a shaft trimmed at the tip).
  m_installed = d.shaft_profile;
  m_installed.length_m = butt_y - p_KTip[1];
  if (m_installed.length_m > d.shaft_profile.length_m + 0.0254)
    throw InputError("club: the installed shaft (" + std::to_string(m_installed.length_m) +
                     " m) is longer than the shaft profile (" +
                     std::to_string(d.shaft_profile.length_m) + " m)");
  if (!(d.bending_damping_ratio >= 0.0 && d.bending_damping_ratio <= 1.0) ||
      !(d.torsion_damping_ratio >= 0.0 && d.torsion_damping_ratio <= 1.0))
    throw InputError("club: shaft damping ratios must be in [0, 1]");
  m_clamp.position_m = d.lead_grip_from_butt_m + d.hand_spacing_m;

  // Beam axes in K: x from butt to tip = −y_K, y (lead) = x_K, z = z_K.
  const Rotation R_KB(SimTK::Mat33(Vec3(0, -1, 0), Vec3(1, 0, 0), Vec3(0, 0, 1)), true);
  m_X_K_Clamp = Transform(R_KB, Vec3(0, butt_y - m_clamp.position_m, 0));
  // Head body frame T = the tip frame (beam axes at the tip).
  m_X_T_H = (~Transform(R_KB, p_KTip)) * g.X_K_H;
  // The clubhead as the tip body, in T.
  const Vec3 p_TCg = m_X_T_H * toSimTK(d.head.p_HCg_InH);
  const auto& J = d.head.inertia_about_cg_InH;
  const Inertia I_T = Inertia(J.xx, J.yy, J.zz, J.xy, J.xz, J.yz).reexpress(~m_X_T_H.R());
  const SimTK::Mat33 IT = I_T.toMat33();
  m_tip.mass_kg = d.head.mass_kg;
  m_tip.p_TipCg_InB = {p_TCg[0], p_TCg[1], p_TCg[2]};
  m_tip.inertia_about_cg_InB = {IT(0, 0), IT(1, 1), IT(2, 2), IT(0, 1), IT(0, 2), IT(1, 2)};
  m_modal = modalShaft(m_installed, m_tip, m_clamp);
  const BeamModes modes = modalModes(m_modal, m_installed, m_tip, m_clamp);
  m_first_bending_rad_s = 2.0 * SimTK::Pi * modes.lead_lag_hz.front();
  m_torsion_rad_s = 2.0 * SimTK::Pi * modes.torsion_hz;
  m_params = std::make_shared<const ModalElementParams>(computeElementParams());
  m_grip_mass = computeGripBodyMass();
}

SimTK::MassProperties FlexibleClub::computeGripBodyMass() const {
  const ClubDescription& d = m_rigid.description();
  const double butt_y = m_rigid.geometry().p_KButt[1];
  const double L = m_installed.length_m;
  // The whole shaft's mass, first and second moments about the butt; the
  // add-on (on the head body) takes its share at x_a = L − d; the rest sits
  // on the grip body as a point mass with the transverse inertia that keeps
  // the club's moment of inertia about the butt exact.
  const double m_s = massMoment(m_installed, L, 0), s1 = massMoment(m_installed, L, 1),
               s2 = massMoment(m_installed, L, 2);
  const double m_a = m_modal.addon_mass_kg, x_a = L - m_modal.addon_inboard_m;
  const double m_r = m_s - m_a;
  if (!(m_r > 0.0)) throw InputError("club: the shaft's modal mass exceeds its mass");
  const double x_r = (s1 - m_a * x_a) / m_r;
  const double I_r = s2 - m_a * x_a * x_a - m_modal.addon_inertia_kgm2 - m_r * x_r * x_r;
  if (I_r < -1e-12) throw InputError("club: the shaft's mass cannot be split exactly (negative inertia)");
  const Vec3 p_KRest(0, butt_y - x_r, 0);
  const Inertia rest = Inertia(std::max(I_r, 0.0), 0.0, std::max(I_r, 0.0)).shiftFromMassCenter(-p_KRest, m_r);
  // Grip: a uniform thin tube over grip_length from the butt.
  const double r = 0.5 * d.shaft_butt_diameter_m, lg = d.grip_length_m;
  const Vec3 p_KGrip(0, butt_y - 0.5 * lg, 0);
  const double transverse = d.grip_mass_kg * (lg * lg / 12.0 + r * r / 2.0);
  const Inertia grip =
      Inertia(transverse, d.grip_mass_kg * r * r, transverse).shiftFromMassCenter(-p_KGrip, d.grip_mass_kg);
  // Butt counterweight: a point mass on the axis at the grip end.
  const Vec3 p_KButt(0, butt_y, 0);
  const double m_cw = d.butt_counterweight_kg;
  const Inertia counterweight = Inertia(0.0).shiftFromMassCenter(-p_KButt, m_cw);
  const double m = m_r + d.grip_mass_kg + m_cw;
  const Vec3 com = (m_r * p_KRest + d.grip_mass_kg * p_KGrip + m_cw * p_KButt) / m;
  return SimTK::MassProperties(m, com, rest + grip + counterweight);
}

ModalElementParams FlexibleClub::computeElementParams() const {
  ModalElementParams p;
  p.modal = m_modal;
  p.tip = m_tip;
  p.bending_damping_ratio = m_rigid.description().bending_damping_ratio;
  p.torsion_damping_ratio = m_rigid.description().torsion_damping_ratio;
  p.first_bending_rad_s = m_first_bending_rad_s;
  p.torsion_rad_s = m_torsion_rad_s;
  p.geometric = geometricStiffness(m_installed, m_tip, m_clamp, m_modal);
  return p;
}

SimTK::MassProperties FlexibleClub::headBodyMassInT() const { return modalHeadBodyMass(elementParams()); }

ClubBodies FlexibleClub::addTo(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
                               const SimTK::MobilizedBody& lead_hand, const Transform& X_HandK) const {
  SimTK::MobilizedBody::Weld grip(const_cast<SimTK::MobilizedBody&>(lead_hand), X_HandK,
                                  SimTK::Body::Rigid(gripBodyMassInK()), Transform());
  ClubBodies b;
  b.shaft_work = std::make_shared<ShaftWorkSlot>();
  SimTK::MobilizedBody::FunctionBased head =
      addModalHead(matter, forces, grip, m_X_K_Clamp, elementParams(), b.shaft_work);
  b.grip = grip;
  b.X_GripBody_LeadGrip = Transform();
  b.X_GripBody_TrailGrip = Transform(Vec3(0, -m_rigid.description().hand_spacing_m, 0));
  b.head = head;
  b.X_HeadBody_H = m_X_T_H;
  b.total_mass_kg = gripBodyMassInK().getMass() + m_tip.mass_kg + m_modal.addon_mass_kg;
  b.flexible_length_m = m_modal.flexible_length_m;
  return b;
}

// quasiStaticTipCoordinates (deflection.h): the head body (clubhead + the
// shaft's modal add-on) loaded by gravity and by the inertial load of the
// clamp's rigid motion,
// F = m (g − a_rigid), at its CG; q = K⁻¹ Q with Q = (F⊥, F⊥·r_x) per
// plane. What the shaft would bend to if its modes were infinitely fast.
std::array<double, 4> quasiStaticTipCoordinates(const FlexibleClub& club, const ClubBodies& b,
                                                const SimTK::State& st) {
  const SimTK::MassProperties mp = club.headBodyMassInT();
  const double L = club.modal().flexible_length_m;
  const SimTK::Transform X_GripF = b.X_GripBody_LeadGrip * club.X_K_Clamp();
  const SimTK::Vec3 p_F_cg = SimTK::Vec3(L, 0, 0) + mp.getMassCenter();
  const SimTK::Vec3 a_G = b.grip.findStationAccelerationInGround(st, X_GripF * p_F_cg);
  const SimTK::Rotation R_GF = b.grip.getBodyRotation(st) * X_GripF.R();
  const SimTK::Vec3 F_F = ~R_GF * (mp.getMass() * (SimTK::Vec3(0, -9.81, 0) - a_G));
  const double r_x = mp.getMassCenter()[0];
  std::array<double, 4> q{};
  for (int plane = 0; plane < 2; ++plane) {
    const auto& K = plane == 0 ? club.modal().stiffness_y : club.modal().stiffness_z;
    const double f = F_F[1 + plane], m = f * r_x;
    const double det = K[0][0] * K[1][1] - K[0][1] * K[1][0];
    q[2 * plane] = (K[1][1] * f - K[0][1] * m) / det;
    q[2 * plane + 1] = (-K[1][0] * f + K[0][0] * m) / det;
  }
  return q;
}

}  // namespace golfdrive::shaft
