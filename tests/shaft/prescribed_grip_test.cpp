// Deflection outputs (thesis Sec. 4.1.5) and the prescribed-grip mode
// (thesis Sec. 4.2): rigid club zero, modal coordinates read back, static
// pause at the gravity equilibrium, quasi-static lag under a steady
// angular acceleration about the butt.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>

#include "core/input_error.h"
#include "shaft/shaft.h"

using golfdrive::shaft::ClubBodies;
using golfdrive::shaft::ClubDescription;
using golfdrive::shaft::FlexibleClub;
using golfdrive::shaft::GripMotion;
using golfdrive::shaft::PrescribedGripOptions;
using golfdrive::shaft::shaftDeflection;
using golfdrive::shaft::simulatePrescribedGrip;
using SimTK::Vec3;

namespace {

Vec3 tipOf(const ClubDescription& d) {
  return {d.head.p_HShaftTip_InH.x, d.head.p_HShaftTip_InH.y, d.head.p_HShaftTip_InH.z};
}

Vec3 yxzOf(const SimTK::Rotation& R_GK) {
  return R_GK.convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::YAxis, SimTK::XAxis,
                                                     SimTK::ZAxis);
}

// Rotation about Z_G through the butt by θ(t): α ramps smoothly from 0 to
// `alpha` over `ramp_s` (θ'' = α·s(t/ramp), s = smoothstep), then holds.
GripMotion rotationAboutButt(const ClubDescription& d, double alpha, double ramp_s, double duration_s) {
  const FlexibleClub club(d);
  const Vec3 p_KButt = club.geometry().p_KButt;
  GripMotion m;
  double theta = 0.0, omega = 0.0;
  const double dt = 1e-3;
  for (int i = 0; i * dt <= duration_s + 1e-12; ++i) {
    const double t = i * dt;
    m.time_s.push_back(t);
    const SimTK::Rotation R(theta, SimTK::ZAxis);
    m.p_GK.push_back(p_KButt - R * p_KButt);  // the butt stays at p_KButt in Ground
    m.yxz_rad.push_back(yxzOf(R));
    // Exact integration is not needed: any smooth θ(t) is a valid motion;
    // the test reads the acceleration it produced from the same samples.
    const double u = std::min(t / ramp_s, 1.0);
    const double a = alpha * u * u * (3.0 - 2.0 * u);
    omega += a * dt;
    theta += omega * dt;
  }
  return m;
}

}  // namespace

// The rigid club never deflects; the flexible club's deflection reads the
// modal coordinates back: lead = δy, toe-down = −δz, twist = φ.
TEST(ShaftDeflection, ReadsTheModalCoordinates) {
  const ClubDescription d;
  for (const char* model : {"rigid", "flexible"}) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    const auto club = golfdrive::shaft::makeClubModel(model, d);
    const SimTK::Transform X_GK(SimTK::Rotation(0.3, SimTK::XAxis), Vec3(0.1, 1.2, -0.4));
    const ClubBodies b = club->addTo(matter, forces, matter.updGround(), X_GK);
    SimTK::State s = system.realizeTopology();
    if (std::string(model) == "flexible") {
      setModalCoordinate(b, s, 0, 0.012);   // lead
      setModalCoordinate(b, s, 2, -0.007);  // toe down
    }
    system.realize(s, SimTK::Stage::Position);
    auto def = shaftDeflection(b, club->geometry(), tipOf(d), s);
    if (std::string(model) == "rigid") {
      EXPECT_NEAR(def.lead_m, 0.0, 1e-12);
      EXPECT_NEAR(def.toe_down_m, 0.0, 1e-12);
      EXPECT_NEAR(def.twist_rad, 0.0, 1e-12);
      continue;
    }
    EXPECT_NEAR(def.lead_m, 0.012, 1e-9);
    EXPECT_NEAR(def.toe_down_m, 0.007, 1e-9);
    EXPECT_NEAR(def.twist_rad, 0.0, 1e-9);  // bending alone turns no twist
    setModalCoordinate(b, s, 0, 0.0);
    setModalCoordinate(b, s, 2, 0.0);
    setModalCoordinate(b, s, 4, 0.05);
    system.realize(s, SimTK::Stage::Position);
    def = shaftDeflection(b, club->geometry(), tipOf(d), s);
    EXPECT_NEAR(def.twist_rad, 0.05, 1e-9);
    EXPECT_NEAR(def.lead_m, 0.0, 1e-9);
  }
}

// A held grip: the shaft starts at its static equilibrium under gravity
// (the FE deflection, within the modal element's 2 % of
// FlexibleClub.StaticDeflectionUnderGravityMatchesFe) and stays there
// through the pause and the held samples: no transient (< 1 µm).
TEST(PrescribedGrip, StaticPauseStartsAtGravityEquilibrium) {
  const ClubDescription d;
  // Shaft horizontal along −X_G from the grip, toe-up axis z_K = +Y_G: the
  // head's weight bends it toe-down.
  const SimTK::Rotation R_GK(SimTK::Mat33(0, -1, 0, 0, 0, 1, -1, 0, 0), true);
  GripMotion m;
  for (int i = 0; i < 200; ++i) {
    m.time_s.push_back(i * 1e-3);
    m.p_GK.push_back(Vec3(0, 1, 0));
    m.yxz_rad.push_back(yxzOf(R_GK));
  }
  PrescribedGripOptions o;
  const auto r = simulatePrescribedGrip(d, "flexible", m, o);
  ASSERT_GT(r.time_s.size(), 1000u);
  EXPECT_NEAR(r.time_s.front(), -1.0, 1e-12);
  const double droop0 = r.deflection.front().toe_down_m;
  double drift = 0.0;
  for (const auto& def : r.deflection) drift = std::max(drift, std::fabs(def.toe_down_m - droop0));
  EXPECT_LT(drift, 1e-6);
  const FlexibleClub club(d);
  // Gravity in beam axes: x_B = −y_K, y_B = x_K, z_B = z_K.
  const Vec3 g_K = ~R_GK * Vec3(0, -9.81, 0);
  const auto fe = golfdrive::shaft::feStaticTipUnderGravity(club.installedProfile(), club.tipBody(), club.clamp(),
                                                            120, {-g_K[1], g_K[0], g_K[2]});
  EXPECT_GT(droop0, 0.0);
  EXPECT_NEAR(droop0, -fe[2], 0.02 * std::fabs(fe[2]));
  EXPECT_TRUE(r.within_valid_range);
}

// Steady angular acceleration α about the butt (no gravity): the head lags
// behind the motion (lead < 0) by the quasi-static deflection of the
// d'Alembert load. Estimate: the head's load m_h·α·r_cg on the FE tip
// compliance, plus the shaft's own share; the estimate ignores the head's
// rotary inertia and the load's offset from the tip, hence ±25 %.
TEST(PrescribedGrip, AngularAccelerationAboutTheButtGivesLag) {
  ClubDescription d;
  d.bending_damping_ratio = 0.3;  // let the takeaway transient die within the run
  const double alpha = 20.0;
  GripMotion m = rotationAboutButt(d, alpha, 0.2, 0.5);
  PrescribedGripOptions o;
  o.gravity_mps2 = 0.0;
  const auto r = simulatePrescribedGrip(d, "flexible", m, o);
  const double lead_end = r.deflection.back().lead_m;
  EXPECT_LT(lead_end, 0.0);
  // By the end ω ≈ 8 rad/s: the centrifugal pull on the head's CG, which
  // sits ~57 mm toe-ward of the shaft line, bends the shaft toe-down.
  EXPECT_GT(r.deflection.back().toe_down_m, 0.0);

  const FlexibleClub club(d);
  const auto fe = golfdrive::shaft::feModes(club.installedProfile(), club.tipBody(), club.clamp(), 80);
  const double r_head = golfdrive::shaft::installedShaftLength_m(d) + 0.03;  // head CG ~3 cm beyond the tip
  const double estimate = -d.head.mass_kg * alpha * r_head * fe.tip_compliance_y_mpN;
  EXPECT_NEAR(lead_end, estimate, 0.25 * std::fabs(estimate)) << "estimate " << estimate;
}

TEST(PrescribedGrip, BadMotionIsAnInputError) {
  GripMotion m;
  m.time_s = {0.0, 0.001, 0.001, 0.003};
  m.p_GK.assign(4, Vec3(0));
  m.yxz_rad.assign(4, Vec3(0));
  EXPECT_THROW(simulatePrescribedGrip(ClubDescription{}, "flexible", m, {}), golfdrive::InputError);
  m.time_s.resize(3);
  EXPECT_THROW(simulatePrescribedGrip(ClubDescription{}, "flexible", m, {}), golfdrive::InputError);
}
