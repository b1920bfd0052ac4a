// The flexible club on Simbody: exact mass distribution, the modal
// element's dynamics against the linear reduced model and the FE
// reference, and energy conservation.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>

#include "shaft/shaft.h"

using golfdrive::shaft::BeamModes;
using golfdrive::shaft::ClubBodies;
using golfdrive::shaft::ClubDescription;
using golfdrive::shaft::ClubGeometry;
using golfdrive::shaft::FlexibleClub;
using golfdrive::shaft::TipBody;
using SimTK::Vec3;
using golfdrive::shaft::toSimTK;

namespace {

struct Rig {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  ClubBodies bodies;
};

// The club held by a hand welded to Ground, K rotated by R_GK.
std::unique_ptr<Rig> clampedClub(const FlexibleClub& club, const SimTK::Rotation& R_GK, bool gravity) {
  auto rig = std::make_unique<Rig>();
  if (gravity) SimTK::Force::UniformGravity gravity_force(rig->forces, rig->matter, Vec3(0, -9.81, 0));
  rig->bodies = club.addTo(rig->matter, rig->forces, rig->matter.updGround(), SimTK::Transform(R_GK));
  rig->system.realizeTopology();
  return rig;
}

}  // namespace

// Total mass, balance point and moment of inertia about the butt equal
// those of the continuous club: head + grip tube + ∫ρA along the axis.
TEST(FlexibleClub, MassDistributionIsExact) {
  const ClubDescription d;
  const FlexibleClub club(d);
  const ClubGeometry g = club.geometry();
  const double butt_y = g.p_KButt[1];
  const auto grip = club.gripBodyMassInK();
  const auto head = club.headBodyMassInT();
  const SimTK::Transform X_KT = g.X_K_H * ~club.X_T_H();
  const double m = grip.getMass() + head.getMass();
  const Vec3 first = grip.getMass() * grip.getMassCenter() + head.getMass() * (X_KT * head.getMassCenter());
  // About the butt, about K's z axis (perpendicular to the shaft and the lead direction).
  const SimTK::MassProperties head_in_K = head.calcTransformedMassProps(~X_KT);
  const double moi = grip.calcShiftedInertia(g.p_KButt).getMoments()[2] +
                     head_in_K.calcShiftedInertia(g.p_KButt).getMoments()[2];

  const Vec3 p_KHeadCg = g.X_K_H * toSimTK(d.head.p_HCg_InH);
  const double L = club.installedProfile().length_m;
  double ms = 0, s1 = 0, s2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) * L / n, dm = club.installedProfile().massPerLength(x) * L / n;
    ms += dm;
    s1 += dm * x;
    s2 += dm * x * x;
  }
  const double m_true = d.head.mass_kg + d.grip_mass_kg + ms;
  EXPECT_NEAR(m, m_true, 1e-9);
  const double balance_true =
      (d.head.mass_kg * (butt_y - p_KHeadCg[1]) + d.grip_mass_kg * 0.5 * d.grip_length_m + s1) / m_true;
  EXPECT_NEAR(butt_y - first[1] / m, balance_true, 1e-6);
  // Head inertia about the butt (its CG offset from the axis included) plus
  // the grip tube and the shaft's ∫ρA x² (thin shaft: its own section
  // inertia is negligible, < 1e-6 kg·m²).
  const SimTK::Inertia I_head_K =
      SimTK::Inertia(d.head.inertia_about_cg_InH.xx, d.head.inertia_about_cg_InH.yy, d.head.inertia_about_cg_InH.zz,
                     d.head.inertia_about_cg_InH.xy, d.head.inertia_about_cg_InH.xz, d.head.inertia_about_cg_InH.yz)
          .reexpress(~g.X_K_H.R());
  const Vec3 r = p_KHeadCg - g.p_KButt;
  const double head_about_butt = I_head_K.toMat33()(2, 2) + d.head.mass_kg * (r[0] * r[0] + r[1] * r[1]);
  const double lg = d.grip_length_m, rg = 0.5 * d.shaft_butt_diameter_m;
  const double grip_about_butt = d.grip_mass_kg * (lg * lg / 3.0 + rg * rg / 2.0);
  EXPECT_NEAR(moi, head_about_butt + grip_about_butt + s2, 2e-6);
}

// Small free vibration of the clamped club without gravity or damping: the
// first bending frequency measured from the simulation equals the reduced
// model's (a check of the Simbody element's mass and stiffness), and the
// mechanical energy is conserved.
TEST(FlexibleClub, FreeVibrationMatchesModalModel) {
  ClubDescription d;
  d.bending_damping_ratio = d.torsion_damping_ratio = 0.0;
  const FlexibleClub club(d);
  const BeamModes modes = golfdrive::shaft::modalModes(club.modal(), club.installedProfile(), club.tipBody(), club.clamp());
  auto rig = clampedClub(club, SimTK::Rotation(), false);
  SimTK::State s = rig->system.getDefaultState();
  // Start in the static tip-force shape (mostly the first mode).
  const auto& K = club.modal().stiffness_y;
  const double det = K[0][0] * K[1][1] - K[0][1] * K[1][0];
  const double scale = 0.001 / (K[1][1] / det);
  golfdrive::shaft::setModalCoordinate(rig->bodies, s, 0, scale * K[1][1] / det);
  golfdrive::shaft::setModalCoordinate(rig->bodies, s, 1, -scale * K[1][0] / det);
  rig->system.realize(s, SimTK::Stage::Dynamics);
  const double e0 = rig->system.calcEnergy(s);
  SimTK::RungeKuttaMersonIntegrator integ(rig->system);
  integ.setAccuracy(1e-9);
  SimTK::TimeStepper ts(rig->system, integ);
  ts.initialize(s);
  double prev = golfdrive::shaft::modalCoordinates(rig->bodies, s)[0], t_prev = 0, t_first = -1, t_last = 0;
  int crossings = 0;
  for (int i = 1; i <= 3000; ++i) {
    ts.stepTo(i * 0.0005);
    const double q = golfdrive::shaft::modalCoordinates(rig->bodies, integ.getState())[0], t = integ.getTime();
    if ((prev > 0) != (q > 0)) {
      const double tc = t_prev + (t - t_prev) * prev / (prev - q);
      if (t_first < 0) t_first = tc;
      t_last = tc;
      ++crossings;
    }
    prev = q;
    t_prev = t;
  }
  ASSERT_GT(crossings, 10);
  const double measured_hz = (crossings - 1) / 2.0 / (t_last - t_first);
  // 1 mm amplitude: nonlinear and mode-mixing effects are below 0.5 %.
  EXPECT_NEAR(measured_hz, modes.lead_lag_hz[0], 0.005 * modes.lead_lag_hz[0]);
  rig->system.realize(integ.getState(), SimTK::Stage::Dynamics);
  EXPECT_NEAR(rig->system.calcEnergy(integ.getState()), e0, 1e-6 * std::fabs(e0) + 1e-9);
}

// The club held horizontal under gravity (lead direction down) settles to
// the FE model's static deflection: tip displacement within 2 % (the
// modal add-on carries the shaft's weight at one point, which costs about
// 1.7 % of tip displacement here), twist within 2 %.
TEST(FlexibleClub, StaticDeflectionUnderGravityMatchesFe) {
  ClubDescription d;
  d.bending_damping_ratio = d.torsion_damping_ratio = 0.4;  // settle quickly
  const FlexibleClub club(d);
  const SimTK::Rotation R_GK(SimTK::Pi / 2, SimTK::ZAxis);  // K's y along −X: shaft horizontal
  auto rig = clampedClub(club, R_GK, true);
  SimTK::State s = rig->system.getDefaultState();
  SimTK::RungeKuttaMersonIntegrator integ(rig->system);
  integ.setAccuracy(1e-8);
  SimTK::TimeStepper ts(rig->system, integ);
  ts.initialize(s);
  ts.stepTo(4.0);
  const std::array<double, 5> q = golfdrive::shaft::modalCoordinates(rig->bodies, integ.getState());
  // Gravity in beam axes: x_B = −y_K, y_B = x_K, z_B = z_K.
  const Vec3 g_K = ~R_GK * Vec3(0, -9.81, 0);
  const golfdrive::Vec3 g_B{-g_K[1], g_K[0], g_K[2]};
  TipBody tip = club.tipBody();
  const auto fe = golfdrive::shaft::feStaticTipUnderGravity(club.installedProfile(), tip, club.clamp(), 120, g_B);
  EXPECT_NEAR(q[0], fe[0], 0.02 * std::fabs(fe[0]));
  EXPECT_NEAR(q[1], fe[1], 0.02 * std::fabs(fe[1]));
  EXPECT_NEAR(q[4], fe[4], 0.02 * std::fabs(fe[4]));
  EXPECT_LT(std::fabs(q[2]), 0.01 * std::fabs(fe[0]));  // no toe-plane load
}

TEST(FlexibleClub, IsAClubModelByName) {
  const auto club = golfdrive::shaft::makeClubModel("flexible", ClubDescription{});
  EXPECT_EQ(club->name(), "flexible");
  ClubDescription bad;
  bad.bending_damping_ratio = -0.1;
  EXPECT_THROW(golfdrive::shaft::makeClubModel("flexible", bad), std::exception);
}

// A club thrown spinning through space (a hand on a free joint, no
// gravity), bent at the start (80-100 mm, 0.1 rad) and undamped: no
// external force, so its kinetic + elastic energy changes only by the
// tension correction's work, the one non-potential force of the element
// (shaftWork()). Measured 1e-11 relative at accuracy 1e-10; with the
// element's mobilities in their old order (docs/shaft.md, "Energy") it
// gained 1.1 %, the same at every accuracy.
TEST(FlexibleClub, SpinningFreeClubBalancesEnergyWithItsWorkLedger) {
  ClubDescription d;
  d.bending_damping_ratio = d.torsion_damping_ratio = 0.0;
  const FlexibleClub club(d);
  Rig rig;
  SimTK::MobilizedBody::Free hand(rig.matter.updGround(), SimTK::Transform(),
                                  SimTK::Body::Rigid(SimTK::MassProperties(0.5, Vec3(0), SimTK::Inertia(1e-3))),
                                  SimTK::Transform());
  rig.bodies = club.addTo(rig.matter, rig.forces, hand, SimTK::Transform());
  rig.system.realizeTopology();
  SimTK::State s = rig.system.getDefaultState();
  hand.setUToFitAngularVelocity(s, Vec3(3.0, -25.0, 18.0));
  hand.setUToFitLinearVelocity(s, Vec3(2.0, 0.0, -1.0));
  const double q0[5] = {0.08, 0.10, -0.05, -0.06, 0.02};  // δy, θy, δz, θz, φ
  for (int i = 0; i < 5; ++i) golfdrive::shaft::setModalCoordinate(rig.bodies, s, i, q0[i]);
  rig.system.realize(s, SimTK::Stage::Acceleration);
  const double e0 = rig.system.calcEnergy(s);
  SimTK::RungeKuttaMersonIntegrator integ(rig.system);
  integ.setAccuracy(1e-10);
  SimTK::TimeStepper ts(rig.system, integ);
  ts.initialize(s);
  ts.stepTo(0.5);
  const SimTK::State& end = integ.getState();
  rig.system.realize(end, SimTK::Stage::Acceleration);
  const golfdrive::shaft::ShaftWork w = golfdrive::shaft::shaftWork(rig.bodies, end);
  EXPECT_EQ(w.damping_J, 0.0);
  EXPECT_NE(w.tension_correction_J, 0.0);  // spinning: the correction works
  const double e1 = rig.system.calcEnergy(end);
  std::printf("  free spinning club: E0 %.6f J, E1 %.6f J, tension work %.3e J, residual %.3e\n", e0, e1,
              w.tension_correction_J, (e1 - e0 - w.tension_correction_J) / std::fabs(e0));
  // 1e-9: three orders above the measured round-off, six below the defect.
  EXPECT_NEAR(e1 - e0 - w.tension_correction_J, 0.0, 1e-9 * std::fabs(e0));
}
