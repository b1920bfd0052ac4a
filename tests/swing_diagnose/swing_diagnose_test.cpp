// diagnose-swing on swings whose answer is known: a planted offset in one
// joint and phase, a golfer with a hidden change, the plain model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/units.h"
#include "golfer/extensions.h"
#include "swing_generator.h"

namespace golfdrive::scenarios {
namespace {

using testing::generateSwing;
using testing::nominalSetup;

const ResidualSummary& phase(const ChannelResiduals& c, const std::string& name) {
  for (const auto& p : c.phases)
    if (p.phase == name) return p;
  throw std::logic_error(name);
}

const ChannelResiduals& channel(const ResidualStructure& s, const std::string& name) {
  for (const auto& c : s.channels)
    if (c.name == name) return c;
  throw std::logic_error(name);
}

// The model's own swing with its torso turned 8 deg further toward the
// target over the late downswing (from halfway between the top and the
// crossing on): the structure must name torso_rotation in the late
// downswing, with the sign and size planted, and nothing elsewhere.
TEST(SwingStructure, NamesThePlantedJointPhaseSignAndSize) {
  const auto plain = generateSwing(nominalSetup().golfer, 0.0, 0.0, 1);
  const double from_s = 0.5 * (plain.top_s + plain.crossing_s);
  const auto planted = generateSwing(nominalSetup().golfer, 0.0, 0.0, 1, [&](double t, const std::string& c, double v) {
    return c == "torso_rotation" && t >= from_s ? v + units::degToRad(8.0) : v;
  });
  SwingDiagnoseOptions o;
  o.fit_timings = false;
  o.fit_catalog = false;
  const SwingDiagnoseReport r = diagnoseSwing(planted.kinematics, nominalSetup(), o);
  const ResidualStructure& s = r.as_optimised.structure;
  EXPECT_EQ(s.worst_channel, "torso_rotation");
  EXPECT_EQ(s.worst_phase, "late_downswing");
  const ChannelResiduals& torso = channel(s, "torso_rotation");
  // The step sits at the phase's start (87.5 %): every late-downswing
  // point has the full +8 deg (the grid point on the step may take half).
  EXPECT_NEAR(phase(torso, "late_downswing").bias, 8.0, 0.4);
  EXPECT_LT(phase(torso, "backswing").rms, 1e-3);
  EXPECT_LT(phase(torso, "early_downswing").rms, 1e-3);
  // x_factor follows the torso; every other joint is untouched.
  for (const auto& c : s.channels) {
    if (c.name != "torso_rotation" && c.name != "x_factor" && c.name != "thorax_rotation_global") {
      EXPECT_LT(c.swing.rms, 1e-3) << c.name;
    }
  }
  EXPECT_EQ(r.cause, "none");
}

// A golfer whose torso's passive torque is 2.5 times Table 3.2's, with
// 0.3 deg / 1 mm white noise per sample: diagnose names torso_passive and
// recovers 2.5 within 25 % of its deviation from 1, and the drive's change
// is reported.
TEST(SwingHiddenEffect, TorsoPassiveIsNamedAndRecovered) {
  golfer::GolferParams stiff = nominalSetup().golfer;
  const double truth = 2.5;
  stiff.muscles.passive[golfer::kTorsoRotation].k1_Nm *= truth;
  stiff.muscles.passive[golfer::kTorsoRotation].k3_Nm *= truth;
  const auto data = generateSwing(stiff, 0.3, 1.0, 7);
  SwingDiagnoseOptions o;
  o.fit_timings = false;
  o.threads = 2;
  const SwingDiagnoseReport r = diagnoseSwing(data.kinematics, nominalSetup(), o);
  for (const auto& c : r.candidates)
    std::printf("%s z %.2f score %.3f %s\n", c.name.c_str(), c.z_vs_baseline, c.holdout_loss,
                c.parameters.begin()->first.c_str());
  std::printf("baseline score %.3f, critical z %.2f, total rms %.2f -> %.2f SD units, clubhead %.2f -> %.2f mph\n",
              r.baseline().holdout_loss, r.critical_z, r.as_optimised.structure.total_rms_sd,
              r.extended.structure.total_rms_sd, r.as_optimised.clubhead_speed_mph, r.extended.clubhead_speed_mph);
  ASSERT_EQ(r.cause, "torso_passive");
  std::printf("estimate %.4f +- %.4f; generator %.2f mph\n", r.extended.parameters.at("torso_passive_scale"),
              r.extended.uncertainty.at("torso_passive_scale"), data.clubhead_speed_mph);
  const double estimate = r.extended.parameters.at("torso_passive_scale");
  EXPECT_NEAR(estimate, truth, 0.25 * (truth - 1.0));
  EXPECT_LT(r.extended.structure.total_rms_sd, 0.5 * r.as_optimised.structure.total_rms_sd);
  // The extended golfer's drive is the generator's (the same physics):
  // its clubhead speed within what 0.5 % of stiffness moves it.
  EXPECT_GT(std::fabs(data.clubhead_speed_mph - r.as_optimised.clubhead_speed_mph), 0.5);
  EXPECT_NEAR(r.extended.clubhead_speed_mph, data.clubhead_speed_mph, 0.3);
  EXPECT_EQ(r.extended.drive_struck, data.struck);
  EXPECT_TRUE(r.fully_explained);
}

// diagnose-swing solves the address once, for the scenario's golfer, and
// swings every candidate from it: the golfer extensions must leave the
// address solve as it is, and a drive from the plain golfer's address must
// be the drive from the extended golfer's own.
TEST(SwingCatalog, ExtensionsKeepTheAddressSolve) {
  DriveSetup plain = nominalSetup(), extended = nominalSetup();
  for (const char* name : {"lumbar", "pelvis_range", "shoulder_girdle"})
    golfer::enableExtension(extended.golfer.extensions, name);
  golfer::setExtensionParameter(extended.golfer.extensions, "lumbar", "stiffness_Nm_per_rad", 80.0);
  const DriveAtAddress a = prepareDrive(plain), b = prepareDrive(extended);
  for (int c = 0; c < golfer::kNumCoords; ++c) EXPECT_NEAR(a.pose.q[std::size_t(c)], b.pose.q[std::size_t(c)], 1e-9) << c;
  EXPECT_NEAR(norm(a.pose.lead_shoulder_offset_InTorso_m - b.pose.lead_shoulder_offset_InTorso_m), 0.0, 1e-9);
  EXPECT_NEAR(norm(a.p_GBallCentre_m - b.p_GBallCentre_m), 0.0, 1e-9);
  const DriveResult own = simulateDrive(extended, b), shared = simulateDrive(extended, a);
  std::printf("crossing %.4f / %.4f mph\n", units::mpsToMph(own.swing.crossing.speed_mps), units::mpsToMph(shared.swing.crossing.speed_mps));
  EXPECT_NEAR(own.swing.crossing.speed_mps, shared.swing.crossing.speed_mps, 1e-6);
}

// A golfer with a lumbar joint (golfer extension lumbar) of 80 N·m/rad and
// a 140 N·m generator, which turns its trunk on the pelvis further and
// faster, with the same noise: diagnose names lumbar out of the whole
// catalog and recovers both parameters within 25 %. The data carry what
// motion capture sees, the trunk on the pelvis (lumbar + torso, as the
// reader sums a lumbar model's columns), not the split.
TEST(SwingHiddenEffect, LumbarJointIsNamedAndItsStiffnessAndStrengthRecovered) {
  golfer::GolferParams lumbar = nominalSetup().golfer;
  const double stiffness_Nm_per_rad = 80.0, max_torque_Nm = 140.0;
  golfer::enableExtension(lumbar.extensions, "lumbar");
  golfer::setExtensionParameter(lumbar.extensions, "lumbar", "stiffness_Nm_per_rad", stiffness_Nm_per_rad);
  golfer::setExtensionParameter(lumbar.extensions, "lumbar", "max_torque_Nm", max_torque_Nm);
  const auto data = generateSwing(lumbar, 0.3, 1.0, 13);
  SwingDiagnoseOptions o;
  o.fit_timings = false;
  o.threads = 2;
  const SwingDiagnoseReport r = diagnoseSwing(data.kinematics, nominalSetup(), o);
  for (const auto& c : r.candidates) std::printf("%s z %.2f score %.3f\n", c.name.c_str(), c.z_vs_baseline, c.holdout_loss);
  std::printf("baseline score %.3f, critical z %.2f, total rms %.2f -> %.2f SD units, clubhead %.2f -> %.2f mph "
              "(generator %.2f), %d drives, %.1f s\n",
              r.baseline().holdout_loss, r.critical_z, r.as_optimised.structure.total_rms_sd,
              r.extended.structure.total_rms_sd, r.as_optimised.clubhead_speed_mph, r.extended.clubhead_speed_mph,
              data.clubhead_speed_mph, r.simulations, r.seconds);
  ASSERT_EQ(r.cause, "lumbar");
  const double k = std::pow(10.0, r.extended.parameters.at("lumbar_log10_stiffness_Nm_per_rad"));
  const double t = r.extended.parameters.at("lumbar_max_torque_Nm");
  std::printf("stiffness %.1f N·m/rad (log10 +- %.3f), max torque %.1f +- %.1f N·m\n", k,
              r.extended.uncertainty.at("lumbar_log10_stiffness_Nm_per_rad"), t,
              r.extended.uncertainty.at("lumbar_max_torque_Nm"));
  EXPECT_NEAR(k, stiffness_Nm_per_rad, 0.25 * stiffness_Nm_per_rad);
  EXPECT_NEAR(t, max_torque_Nm, 0.25 * max_torque_Nm);
  EXPECT_LT(r.extended.structure.total_rms_sd, 0.5 * r.as_optimised.structure.total_rms_sd);
  // The X-factor the plain model misses is the channel the fix restores.
  EXPECT_LT(channel(r.extended.structure, "x_factor").swing.rms, 0.5 * channel(r.as_optimised.structure, "x_factor").swing.rms);
  // The drive's gain: the speed where the face crosses its address plane
  // jumps by up to 2.7 mph between neighbouring lumbar parameters (1 % of
  // stiffness or torque: the crossing falls before or after the impact
  // event), so the extended drive is asked to recover 70 % of the
  // generator's change from the plain model, not its exact value.
  EXPECT_LT(std::fabs(r.extended.clubhead_speed_mph - data.clubhead_speed_mph),
            0.3 * std::fabs(data.clubhead_speed_mph - r.as_optimised.clubhead_speed_mph));
  EXPECT_TRUE(r.fully_explained);
}

// The plain model with the same noise: no candidate is significant, and
// the comparison finds nothing systematic.
TEST(SwingHiddenEffect, PlainModelWithNoiseGivesNone) {
  const auto data = generateSwing(nominalSetup().golfer, 0.3, 1.0, 11);
  SwingDiagnoseOptions o;
  o.fit_timings = false;
  o.threads = 2;
  const SwingDiagnoseReport r = diagnoseSwing(data.kinematics, nominalSetup(), o);
  EXPECT_EQ(r.cause, "none");
  for (const auto& c : r.candidates) {
    EXPECT_FALSE(c.significant) << c.name << " z " << c.z_vs_baseline;
    // The scales stay at 1, within 0.1 or three of their sd: the pelvis
    // curve's breakpoint and amplitude scales are nearly one direction (the
    // pelvis turns far past the breakpoint, where moving it rescales the
    // exponential), so the fit may slide along them. The lumbar joint and
    // the girdles stay near locked: a lumbar turn under 1 deg at the top
    // (13 deg at 200 N·m/rad), girdle protraction under 5 mm (42 mm at
    // 100 mm/kN).
    for (const auto& [key, v] : c.parameters) {
      const double sd = c.uncertainty.at(key);
      std::printf("%s %s = %.4g +- %.3g\n", c.name.c_str(), key.c_str(), v, sd);
      if (key.find("_scale") != std::string::npos) {
        EXPECT_LE(std::fabs(v - 1.0), std::max(0.1, 3.0 * sd)) << key;
      }
    }
  }
  auto fitted = [&](const std::string& candidate, const std::string& key) {
    for (const auto& c : r.candidates)
      if (c.name == candidate) return c.parameters.at(key);
    throw std::logic_error(candidate);
  };
  EXPECT_GT(std::pow(10.0, fitted("lumbar", "lumbar_log10_stiffness_Nm_per_rad")), 3000.0);
  EXPECT_LT(fitted("shoulder_girdle", "shoulder_girdle_compliance_mm_per_kN"), 10.0);
  // The noise estimate finds the planted 0.3 deg (linear interpolation onto
  // the grid averages neighbouring samples a little: 0.2-0.35).
  EXPECT_NEAR(units::radToDeg(r.noise_sd.at("torso_rotation")), 0.3, 0.1);
  EXPECT_TRUE(r.fully_explained);
  EXPECT_LT(r.as_optimised.structure.total_rms_sd, 1.3);
}

}  // namespace
}  // namespace golfdrive::scenarios
