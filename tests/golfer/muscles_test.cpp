// Muscle torque generators (Eq. 3.1-3.4) and passive torques (Eq. 3.5).
#include <gtest/gtest.h>

#include <cmath>

#include "golfer/golfer.h"

namespace golfdrive::golfer {
namespace {

constexpr double kTau = 0.06;

TEST(Activation, Eq31SamplePoints) {
  // One time constant after switching on: (1 - e^-1)^3.
  EXPECT_NEAR(activation(0.1 + kTau, 0.1, 5.0, kTau, kTau, 3), std::pow(1 - std::exp(-1.0), 3), 1e-12);
  EXPECT_EQ(activation(0.05, 0.1, 5.0, kTau, kTau, 3), 0.0);           // before on
  EXPECT_NEAR(activation(1.0, 0.1, 5.0, kTau, kTau, 3), 1.0, 1e-6);      // plateau
  EXPECT_NEAR(activation(3.0, 0.1, 1.0, kTau, kTau, 3), 0.0, 1e-12);     // long after off
  // Off before fully on: the deactivation curve is subtracted from the rise.
  const double a = activation(0.2, 0.1, 0.15, kTau, kTau, 3);
  EXPECT_NEAR(a, std::pow(1 - std::exp(-0.1 / kTau), 3) - std::pow(1 - std::exp(-0.05 / kTau), 3), 1e-12);
  // n = 3 makes the onset smooth: the slope just after switching on ~ dt^2.
  EXPECT_LT(activation(0.1 + 1e-4, 0.1, 5.0, kTau, kTau, 3), 1e-8);
}

TEST(ForceVelocity, Fig33ElbowExample) {
  // Fig. 3.3: T_iso 90 N·m, omega_max 60 rad/s, Gamma 3, S 2, Tr 1.5.
  const auto T = [](double w) { return 90.0 * forceVelocityFactor(w, 60.0, 3.0, 1.5, 2.0); };
  EXPECT_NEAR(T(0.0), 90.0, 1e-12);
  EXPECT_NEAR(T(30.0), 90.0 * 30.0 / 150.0, 1e-12);   // (wmax - w)/(wmax + G w) = 0.2
  EXPECT_NEAR(T(60.0), 0.0, 1e-12);
  EXPECT_EQ(T(80.0), 0.0);                             // beyond omega_max: no torque
  // Eccentric: ((1-Tr) wmax + S w Tr (G+1)) / ((1-Tr) wmax + S w (G+1)) at -30.
  EXPECT_NEAR(T(-30.0), 90.0 * 390.0 / 270.0, 1e-9);
  EXPECT_NEAR(T(-1e7), 90.0 * 1.5, 1e-3);              // tends to Tr T_iso
  // Continuous at zero from both sides, and with slope ratio S between them.
  const double h = 1e-6;
  const double slope_conc = (T(h) - T(0)) / h, slope_ecc = (T(0) - T(-h)) / h;
  EXPECT_NEAR(slope_ecc / slope_conc, 2.0, 1e-3);
}

TEST(Passive, Table32Breakpoints) {
  const MuscleParams m;
  for (int c = kPelvisRotation; c < kNumCoords; ++c) {
    const PassiveCurve& p = m.passive[c];
    SCOPED_TRACE(jointTable()[c].name);
    ASSERT_LT(p.theta1_rad, 0.0);
    ASSERT_GT(p.theta2_rad, 0.0);
    // k1 and -k3 are roughly the torques at theta1 and theta2 (Sec. 3.1.2).
    EXPECT_NEAR(passiveTorque(p, 0, p.theta1_rad, 0),
                p.k1_Nm - p.k3_Nm * std::exp(-p.k4 * (p.theta2_rad - p.theta1_rad)), 1e-12);
    EXPECT_NEAR(passiveTorque(p, 0, p.theta2_rad, 0),
                p.k1_Nm * std::exp(-p.k2 * (p.theta2_rad - p.theta1_rad)) - p.k3_Nm, 1e-12);
    // Rises beyond each documented end, pushing back into the range.
    EXPECT_GT(passiveTorque(p, 0, p.theta1_rad - 0.3, 0), passiveTorque(p, 0, p.theta1_rad, 0));
    EXPECT_LT(passiveTorque(p, 0, p.theta2_rad + 0.3, 0), passiveTorque(p, 0, p.theta2_rad, 0));
    EXPECT_GT(passiveTorque(p, 0, jointTable()[c].min, 0), 0.0);
    EXPECT_LT(passiveTorque(p, 0, jointTable()[c].max, 0), 0.0);
    // Damping c1 = 0.1 N·m·s/rad.
    EXPECT_NEAR(passiveTorque(p, 0.1, 0.0, 2.0) - passiveTorque(p, 0.1, 0.0, 0.0), -0.2, 1e-12);
  }
  // The elbow stops just past straight: theta2 = 0.03 rad, so flexion is negative.
  EXPECT_LT(passiveTorque(m.passive[kTrailElbowFlexExt], 0, 0.1, 0), -10.0);
}

TEST(Generators, ShoulderRatioSplitsTheTotalTorque) {
  // Eq. 3.3-3.4 as printed (the default): T_add = T_s/(1+r), T_flex = r T_add.
  MuscleParams m;
  ActivationSchedule s;
  s.shoulder_ds_on_s = 0.0;
  s.shoulder_ds_off_s = 5.0;
  s.shoulder_bs_off_s = 0.0;  // backswing generator never on
  std::array<double, kNumCoords> q{}, u{};
  m.shoulder_split = MuscleParams::ShoulderSplit::kSum;  // Eq. 3.3 as printed
  const auto out = generatorOutputs(m, s, 1.0, q, u);
  const double r = s.lead_ratio_ds;
  EXPECT_NEAR(out.active[kLeadShoulderAddAbd], 160.0 / (1 + r), 1e-3);
  EXPECT_NEAR(out.active[kLeadShoulderFlexExt], r * 160.0 / (1 + r), 1e-3);
  EXPECT_NEAR(std::abs(out.active[kTrailShoulderAddAbd]) + out.active[kTrailShoulderFlexExt], 160.0,
              1e-3);
  // The vector split: the shoulder's torque vector has magnitude T_s.
  m.shoulder_split = MuscleParams::ShoulderSplit::kVector;
  const auto vec = generatorOutputs(m, s, 1.0, q, u);
  EXPECT_NEAR(vec.active[kLeadShoulderAddAbd], 160.0 / std::sqrt(1 + r * r), 1e-3);
  EXPECT_NEAR(vec.active[kLeadShoulderFlexExt], r * 160.0 / std::sqrt(1 + r * r), 1e-3);
  EXPECT_NEAR(std::hypot(vec.active[kTrailShoulderAddAbd], vec.active[kTrailShoulderFlexExt]),
              160.0, 1e-3);
  // Purely passive joints get no active torque.
  EXPECT_EQ(out.active[kTrailForearmProSup], 0.0);
  EXPECT_EQ(out.active[kTrailWristFlexExt], 0.0);
}

TEST(Generators, BackswingGeneratorsAre65PercentAnd7PercentOmega) {
  MuscleParams m;
  ActivationSchedule s;  // t = 0.3: pelvis backswing generator on, downswing off
  std::array<double, kNumCoords> q{}, u{};
  const double T0 = generatorOutputs(m, s, 0.5, q, u).active[kPelvisRotation];
  const double a = activation(0.5, 0.0, s.pelvis_bs_off_s, kTau, kTau, 3);
  EXPECT_NEAR(T0, -0.65 * 250.0 * a, 1e-9);  // backswing turns away from the target
  // Shortening (moving in its own direction) at 7 % of 30 rad/s stops it.
  u[kPelvisRotation] = -0.07 * 30.0;
  EXPECT_NEAR(generatorOutputs(m, s, 0.5, q, u).active[kPelvisRotation], 0.0, 1e-9);
}

// The downswing starts with whichever downswing switch comes first: each
// of the seven, moved 50 ms before all the others, becomes the start, and
// no backswing or off time moves it.
TEST(Schedule, DownswingStartIsTheFirstDownswingSwitch) {
  const ActivationSchedule t44;
  EXPECT_DOUBLE_EQ(downswingStart_s(t44), 0.742);  // Table 4.4: pelvis off / MFG on
  double ActivationSchedule::*const switches[] = {
      &ActivationSchedule::pelvis_bs_off_s, &ActivationSchedule::torso_bs_off_s,
      &ActivationSchedule::shoulder_ds_on_s, &ActivationSchedule::elbow_ds_on_s,
      &ActivationSchedule::forearm_ds_on_s, &ActivationSchedule::wrist_ds_on_s,
      &ActivationSchedule::pelvis_mfg_on_s};
  for (auto member : switches) {
    ActivationSchedule s = t44;
    s.*member = 0.692;
    EXPECT_DOUBLE_EQ(downswingStart_s(s), 0.692);
  }
  ActivationSchedule s = t44;
  s.elbow_bs_off_s = 0.1;
  s.wrist_ds_off_s = 0.5;
  s.shoulder_bs_off_s = 0.2;
  EXPECT_DOUBLE_EQ(downswingStart_s(s), 0.742);
}

}  // namespace
}  // namespace golfdrive::golfer
