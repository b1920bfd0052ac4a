// Shaft tuning from measured deflections: synthetic "measured" swings made
// with a hidden stiffness profile different from the start club's, through
// swing-like prescribed grip motions; the fit must recover the hidden club
// (test-swing deflection MAE at impact <= 2 mm; EI within 10 % along the
// flexible part of the shaft, clamp to tip).
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>

#include "core/units.h"
#include "scenarios/tasks/shaft_task.h"
#include "shaft/shaft.h"

using golfdrive::shaft::ClubDescription;
using golfdrive::shaft::Cubic;
using golfdrive::shaft::GripMotion;
using golfdrive::shaft::MeasuredSwing;
using golfdrive::shaft::PrescribedGripOptions;
using golfdrive::shaft::ShaftTuningOptions;
using SimTK::Vec3;

namespace {

// The hidden shaft: softer near the hands, stiffer at the tip than the
// start profile (85 -> 20 N·m² linear), a cubic; GJ 20 % low; more damping.
ClubDescription hiddenClub() {
  ClubDescription d;
  d.shaft_profile.bending_stiffness_Nm2 = Cubic{78.0, -70.0, 25.0, -5.0};
  const Cubic g = d.shaft_profile.torsional_stiffness_Nm2;
  d.shaft_profile.torsional_stiffness_Nm2 = {0.8 * g.c0, 0.8 * g.c1, 0.8 * g.c2, 0.8 * g.c3};
  d.bending_damping_ratio = 0.035;
  return d;
}

void runTuning(int swings, int iterations, int threads, double ei_tolerance) {
  const ClubDescription start;
  const ClubDescription hidden = hiddenClub();
  ShaftTuningOptions o;
  o.max_iterations = iterations;
  o.threads = threads;
  std::vector<MeasuredSwing> data;
  for (int k = 0; k < swings; ++k) {
    // Vary the tempo, the release and the plane; "measured": the hidden club
    // at a tighter accuracy (1e-7) than the fit's (1e-5).
    const golfdrive::scenarios::SwingShape shape{0.27 + 0.06 * k / std::max(1, swings - 1),
                                                 0.9 + 0.2 * ((k * 3) % swings) / swings,
                                                 0.7 + 0.2 * ((k * 2) % swings) / swings};
    data.push_back(golfdrive::scenarios::syntheticMeasuredSwing(hidden, shape, o.simulation));
  }
  const auto r = golfdrive::shaft::tuneShaft(start, data, o);
  std::printf("tuning: %zu train, %zu test swings, %d iterations, %d simulations\n", r.train.size(), r.test.size(),
              r.iterations, r.simulations);
  using golfdrive::units::mToMm, golfdrive::units::radToDeg;
  std::printf("  impact MAE test: toe-down %.3f mm, lead %.3f mm, twist %.3f deg (start club: %.2f, %.2f, %.2f)\n",
              mToMm(r.test_mae.toe_down_m), mToMm(r.test_mae.lead_m), radToDeg(r.test_mae.twist_rad),
              mToMm(r.start_test_mae.toe_down_m), mToMm(r.start_test_mae.lead_m),
              radToDeg(r.start_test_mae.twist_rad));
  std::printf("  impact MAE train: toe-down %.3f mm, lead %.3f mm, twist %.3f deg\n", mToMm(r.train_mae.toe_down_m),
              mToMm(r.train_mae.lead_m), radToDeg(r.train_mae.twist_rad));
  EXPECT_LE(r.test_mae.toe_down_m, 2e-3);
  EXPECT_LE(r.test_mae.lead_m, 2e-3);
  // The fit has something to recover: the start club is off by more.
  EXPECT_GT(std::max(r.start_test_mae.toe_down_m, r.start_test_mae.lead_m), 2e-3);
  const double L = golfdrive::shaft::installedShaftLength_m(start);
  const double clamp = start.lead_grip_from_butt_m + start.hand_spacing_m;
  double worst = 0.0;
  for (int i = 0; i <= 20; ++i) {
    const double x = clamp + (L - clamp) * i / 20.0;
    const double e_fit = r.fitted.shaft_profile.bending_stiffness_Nm2.at(x);
    const double e_true = hidden.shaft_profile.bending_stiffness_Nm2.at(x);
    worst = std::max(worst, std::fabs(e_fit / e_true - 1.0));
  }
  std::printf("  EI worst relative error clamp..tip: %.1f %%; damping %.4f (hidden %.4f)\n", 100.0 * worst,
              r.fitted.bending_damping_ratio, hidden.bending_damping_ratio);
  EXPECT_LE(worst, ei_tolerance);
}

}  // namespace

// CI: a coarse fit (4 training swings, 8 iterations, ~60-100 s on the
// shared 2-core machine). With the smoothness prior of tuning.cpp its worst
// EI error is 1.6 % (2.4 % with a quadrature weight perturbed by 3.5e-11;
// 4.4-8.2 % without the prior, path-dependent), so CI holds the 10 %
// acceptance itself; the Slow suite fits ten swings to convergence.
TEST(ShaftTuning, RecoversAHiddenStiffnessProfile) { runTuning(5, 8, 2, 0.10); }

TEST(SlowShaftTuning, RecoversAHiddenStiffnessProfileFromTenSwings) { runTuning(10, 25, 2, 0.10); }
