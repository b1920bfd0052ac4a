// The swing feasibility monitor of thesis Sec. 3.5.3 on the default golfer
// and driver: the address pose is feasible, the Table 4.4 swing's known
// range-of-motion excursions are flagged, a forced pose is caught
// intersecting, a lowered golfer digs the clubhead into the ground.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/input_error.h"
#include "golfer/golfer.h"
#include "shaft/shaft.h"
#include "../common/default_golfer.h"

namespace golfdrive::golfer {
namespace {

const shaft::RigidClub& club() { return test_support::defaultRigidClub(); }
const AddressPose& address() { return test_support::defaultAddress(); }
BallWindow windowOf(const AddressPose& p) {
  BallWindow w;
  w.p_GFaceAtAddress_m = p.p_GFaceCentre_m;
  w.ball_centre_height_m = p.p_GBallCentre_m.y;
  return w;
}
void setQ(GolferSystem& g, Coord c, double v) {
  // Universal joints carry two coordinates; their second has mobility 1.
  const SimTK::MobilizedBody& b = g.coordinateBody(c);
  int mobility = 0;
  if (c == kLeadShoulderAddAbd || c == kTrailShoulderAddAbd || c == kTrailForearmProSup ||
      c == kTrailWristFlexExt)
    mobility = 1;
  b.setOneQ(g.state(), mobility, v);
}

FeasibilityReport observeAddress(GolferSystem& g, std::vector<double>* clearances = nullptr) {
  g.system().realize(g.state(), SimTK::Stage::Velocity);
  FeasibilityMonitor m(g, windowOf(address()), downswingStart_s(ActivationSchedule{}));
  m.observe(g, g.state());
  if (clearances) *clearances = m.pairClearances_m();
  return m.report();
}

TEST(FeasibilityAddress, TheSolvedAddressPoseIsFeasible) {
  GolferSystem g(GolferParams{}, club(), address(), ActivationSchedule{}, SwingSettings{});
  std::vector<double> clear;
  const FeasibilityReport r = observeAddress(g, &clear);
  EXPECT_TRUE(r.feasible());
  EXPECT_EQ(r.joints_beyond_rom, 0);
  EXPECT_EQ(r.segment_intersections, 0);
  // At address the head hovers at the teed ball: the lowest outline point
  // (the sole, half a face height below the face centre) is above ground.
  EXPECT_EQ(r.max_ground_penetration_m, 0.0);
  EXPECT_FALSE(r.ground_contact);
  // Before the downswing no window distance is recorded.
  EXPECT_EQ(r.min_window_distance_m, 1e9);
  FeasibilityMonitor m(g, windowOf(address()), downswingStart_s(ActivationSchedule{}));
  ASSERT_EQ(clear.size(), m.pairNames().size());
  for (size_t i = 0; i < clear.size(); ++i) {
    std::printf("  %-32s %7.3f m\n", m.pairNames()[i].c_str(), clear[i]);
    EXPECT_GT(clear[i], 0.0) << m.pairNames()[i];
  }
}

TEST(FeasibilityAddress, GroundAllowanceIsFivePercentOfHeight) {
  GolferSystem g(GolferParams{}, club(), address(), ActivationSchedule{}, SwingSettings{});
  const FeasibilityReport r = observeAddress(g);
  EXPECT_DOUBLE_EQ(r.ground_allowance_m, 0.05 * Anthropometry{}.height_m);
}

// Lowering the pelvis lowers golfer and club rigidly by the same amount, so
// the head's deepest point sinks exactly by the lowering (round-off).
TEST(FeasibilityRange, TheGolfersOwnRangeOfMotionIsWhatIsTested) {
  // A lead wrist cocked to 0.70 rad (40 deg) of radial deviation at the
  // address pose: past the default 30 deg by 0.70 - 0.524 rad, inside a
  // golfer's own 45 deg (GolferParams::range_of_motion).
  GolferParams supple;
  supple.range_of_motion[kLeadWristUlnRad] = {-35 * M_PI / 180, 45 * M_PI / 180};
  for (const GolferParams& p : {GolferParams{}, supple}) {
    GolferSystem g(p, club(), address(), ActivationSchedule{}, SwingSettings{});
    setQ(g, kLeadWristUlnRad, 0.70);
    const FeasibilityReport r = observeAddress(g);
    const double limit = p.range_of_motion[kLeadWristUlnRad].second;
    EXPECT_NEAR(r.rom_excess[kLeadWristUlnRad], std::max(0.0, 0.70 - limit), 1e-12);
  }
  // A range that does not contain its own minimum is rejected.
  GolferParams bad;
  bad.range_of_motion[kTorsoRotation] = {0.5, -0.5};
  EXPECT_THROW(GolferSystem(bad, club(), address(), ActivationSchedule{}, SwingSettings{}),
               InputError);
}

TEST(FeasibilityGround, LoweringThePelvisDigsTheHeadInByTheLowering) {
  const double H = Anthropometry{}.height_m;
  const auto penetration = [&](double drop_fraction) {
    AddressPose p = address();
    p.pelvis_height_fraction -= drop_fraction;
    GolferSystem g(GolferParams{}, club(), p, ActivationSchedule{}, SwingSettings{});
    return observeAddress(g);
  };
  const FeasibilityReport a = penetration(0.06), b = penetration(0.10);
  EXPECT_GT(a.max_ground_penetration_m, 0.0);
  EXPECT_NEAR(b.max_ground_penetration_m - a.max_ground_penetration_m, 0.04 * H, 1e-9);
  // The address head's sole is about 45 mm above ground (ball centre 72 mm
  // up less half the 56 mm face): a 6 % H (104 mm) drop is within the
  // 5 % H allowance after that, a 10 % H (174 mm) drop is not.
  EXPECT_NEAR(a.max_ground_penetration_m, 0.06 * H - 0.045, 0.01);
  EXPECT_FALSE(a.ground_contact);
  EXPECT_TRUE(b.ground_contact);
  EXPECT_FALSE(b.feasible());
}

// The lead arm raised forward and swung across the chest (flexion 52 deg,
// horizontal adduction 80 deg, both inside their ranges): the forearm
// passes through the chest (30 mm of overlap).
TEST(FeasibilityIntersection, ALeadForearmThroughTheChestIsCaughtAndTimed) {
  GolferSystem g(GolferParams{}, club(), address(), ActivationSchedule{}, SwingSettings{});
  FeasibilityMonitor m(g, windowOf(address()), 10.0);
  const std::array<double, kNumCoords> q0 = g.q();
  const auto pose = [&](double t, bool forced) {
    g.state().setTime(t);
    setQ(g, kLeadShoulderFlexExt, forced ? -0.9 : q0[kLeadShoulderFlexExt]);
    setQ(g, kLeadShoulderAddAbd, forced ? -1.4 : q0[kLeadShoulderAddAbd]);
    g.system().realize(g.state(), SimTK::Stage::Velocity);
    m.observe(g, g.state());
  };
  pose(0.00, false);
  pose(0.01, true);
  pose(0.02, true);
  pose(0.03, false);
  const FeasibilityReport& r = m.report();
  const auto& names = r.intersecting_pairs;
  const auto it = std::find(names.begin(), names.end(), "lead_forearm/torso");
  ASSERT_NE(it, names.end());
  // Trapezoid over the steps: 0-0.01 half, 0.01-0.02 whole, 0.02-0.03 half.
  EXPECT_NEAR(r.intersecting_pair_time_s[size_t(it - names.begin())], 0.02, 1e-12);
  EXPECT_GE(r.segment_intersections, 1);
  EXPECT_GT(r.intersection_time_s, 0.0);
  EXPECT_GT(r.max_intersection_depth_m, 0.0);
  EXPECT_FALSE(r.feasible());
  // The forced shoulder angles are within the joint ranges: only the
  // intersection makes the pose infeasible.
  EXPECT_EQ(r.joints_beyond_rom, 0);
}

struct SwingRun {
  SwingResult result;
  // whole: follow-through checked too; to_impact: default options, a window the
  // face goes through; missed: default options and window, which it misses.
  FeasibilityReport backswing, whole, to_impact, missed;
};

const SwingRun& table44Swing() {
  static const SwingRun run = [] {
    SwingRun out;
    const ActivationSchedule s;
    SwingSettings settings;
    settings.sample_interval_s = -1;
    std::unique_ptr<FeasibilityMonitor> back, all, to_impact, missed;
    // The Table 4.4 face passes 0.5 m inside the ball: a window wide enough to
    // take its path (checked below).
    BallWindow wide = windowOf(address());
    wide.half_width_z_m = 0.8;
    wide.forward_m = 0.6;
    wide.ball_centre_height_m += 0.15;  // its lowest point is about 0.13 m above the ball
    FeasibilityOptions follow_through;
    follow_through.check_follow_through = true;
    // The top of the backswing of this run (docs/golfer.md: 0.74 s).
    const double top_s = 0.74;
    out.result = simulateSwing(GolferParams{}, club(), address(), s, settings,
                               [&](const GolferSystem& g, const SimTK::State& st) {
                                 if (!all) {
                                   all = std::make_unique<FeasibilityMonitor>(
                                       g, windowOf(address()), downswingStart_s(s), follow_through);
                                   back = std::make_unique<FeasibilityMonitor>(
                                       g, windowOf(address()), downswingStart_s(s), follow_through);
                                   to_impact = std::make_unique<FeasibilityMonitor>(
                                       g, wide, downswingStart_s(s));
                                   missed = std::make_unique<FeasibilityMonitor>(
                                       g, windowOf(address()), downswingStart_s(s));
                                 }
                                 all->observe(g, st);
                                 to_impact->observe(g, st);
                                 missed->observe(g, st);
                                 if (st.getTime() <= top_s) back->observe(g, st);
                                 return false;
                               });
    out.whole = all->report();
    out.backswing = back->report();
    out.to_impact = to_impact->report();
    out.missed = missed->report();
    return out;
  }();
  return run;
}

TEST(FeasibilitySwing, Table44ReportIsFiniteAndFlagsTheKnownExcursions) {
  const SwingRun& run = table44Swing();
  const FeasibilityReport& r = run.whole;
  for (int c = 0; c < kNumCoords; ++c) {
    std::printf("  %-26s excess %.3f at %.3f s\n", jointTable()[c].name, r.rom_excess[c],
                r.rom_excess_time_s[c]);
    EXPECT_TRUE(std::isfinite(r.rom_excess[c]));
    EXPECT_GE(r.rom_excess[c], 0.0);
  }
  for (size_t i = 0; i < r.intersecting_pairs.size(); ++i)
    std::printf("  intersect %-28s %.4f s\n", r.intersecting_pairs[i].c_str(),
                r.intersecting_pair_time_s[i]);
  std::printf("  ground %.4f m (allow %.4f), window %.4f m at %.3f s, steps %d\n",
              r.max_ground_penetration_m, r.ground_allowance_m, r.min_window_distance_m,
              r.min_window_distance_time_s, r.steps_observed);
  // Every integrator step that advanced time (the swing loop skips the
  // steps that land on a phase end).
  EXPECT_GT(r.steps_observed, 0.8 * run.result.steps);
  EXPECT_LE(r.steps_observed, run.result.steps);
  // docs/golfer.md: the lead wrist reaches +0.96 rad of radial deviation
  // (limit +30 deg = 0.52 rad) and the torso 1.86 rad (limit 60 deg) in the
  // follow-through.
  const auto rom = rangeOfMotion();
  EXPECT_NEAR(r.rom_excess[kLeadWristUlnRad], 0.96 - rom[kLeadWristUlnRad].second, 0.1);
  EXPECT_NEAR(r.rom_excess[kTorsoRotation], 1.86 - rom[kTorsoRotation].second, 0.1);
  EXPECT_GE(r.joints_beyond_rom, 2);
  EXPECT_FALSE(r.feasible());
  // Each pair's contact lasts a positive time within the swing.
  ASSERT_EQ(r.intersecting_pair_time_s.size(), r.intersecting_pairs.size());
  double sum = 0.0;
  for (double t : r.intersecting_pair_time_s) {
    EXPECT_GT(t, 0.0);
    EXPECT_LE(t, SwingSettings{}.duration_s);
    sum += t;
  }
  EXPECT_NEAR(r.intersection_time_s, sum, 1e-12);
  // The face crosses the ball plane 0.5 m inside its address position: the
  // hands then pass where the golfer's hips are.
  const auto& n = r.intersecting_pairs;
  EXPECT_TRUE(std::find(n.begin(), n.end(), "lead_hand/pelvis") != n.end() ||
              std::find(n.begin(), n.end(), "trail_hand/pelvis") != n.end());
  EXPECT_TRUE(std::isfinite(r.max_ground_penetration_m));
}

// By default the checks cover the swing "from takeaway to impact" (thesis
// Ch. 2) and stop once the face has gone through the window and past its
// forward edge: the Table 4.4 swing's follow-through over-rotation of the
// torso is then not counted, and nothing before that moment is lost. A
// swing that misses the window is checked to its end.
TEST(FeasibilitySwing, ChecksEndWhenTheFaceHasGoneThroughTheWindow) {
  const SwingRun& run = table44Swing();
  const FeasibilityReport& to_impact = run.to_impact;
  const FeasibilityReport& whole = run.whole;
  EXPECT_LT(whole.checks_ended_s, 0.0);  // the follow-through was checked
  EXPECT_GT(run.missed.min_window_distance_m, 0.0);
  EXPECT_LT(run.missed.checks_ended_s, 0.0);  // missed the window: checked to the end
  EXPECT_EQ(run.missed.rom_excess, whole.rom_excess);
  ASSERT_EQ(to_impact.min_window_distance_m, 0.0);  // went through the wide window
  ASSERT_GT(to_impact.checks_ended_s, downswingStart_s(ActivationSchedule{}));
  EXPECT_LT(to_impact.checks_ended_s, SwingSettings{}.duration_s);
  std::printf("  checks ended at %.4f s\n", to_impact.checks_ended_s);
  for (int c = 0; c < kNumCoords; ++c) {
    EXPECT_LE(to_impact.rom_excess[c], whole.rom_excess[c]) << jointTable()[c].name;
    if (to_impact.rom_excess[c] > 0.0) {
      EXPECT_LE(to_impact.rom_excess_time_s[c], to_impact.checks_ended_s) << jointTable()[c].name;
      // Before the end both monitors saw the same steps.
      if (whole.rom_excess_time_s[c] <= to_impact.checks_ended_s) {
        EXPECT_EQ(to_impact.rom_excess[c], whole.rom_excess[c]) << jointTable()[c].name;
      }
    }
  }
  EXPECT_GT(whole.rom_excess_time_s[kTorsoRotation], to_impact.checks_ended_s);
  EXPECT_LT(to_impact.rom_excess[kTorsoRotation], whole.rom_excess[kTorsoRotation]);
}

TEST(FeasibilitySwing, Table44BackswingHasNoIntersections) {
  const FeasibilityReport& r = table44Swing().backswing;
  for (const auto& p : r.intersecting_pairs) ADD_FAILURE() << p;
  EXPECT_EQ(r.segment_intersections, 0);
  EXPECT_EQ(r.intersection_time_s, 0.0);
}

// The face centre crosses the ball's X plane (the window's back edge)
// 102 mm above and 498 mm inside its address position (docs/golfer.md), so
// the closest approach can be no farther than that crossing's distance from
// the window: height 102 mm, and 498 - 150 mm beyond the window's side.
TEST(FeasibilitySwing, WindowDistanceIsAtMostTheBallPlaneCrossingsDistance) {
  const SwingRun& run = table44Swing();
  ASSERT_TRUE(run.result.crossing.found);
  const double dy = run.result.crossing.dy_m;
  const double dz = std::max(std::abs(run.result.crossing.dz_m) - 0.15, 0.0);
  const double at_crossing = std::hypot(dy, dz);
  const FeasibilityReport& r = run.whole;
  EXPECT_GT(r.min_window_distance_m, 0.0);
  // The step chord deviates from the arc by at most a few mm (steps of ~5 ms at ~30 m/s).
  EXPECT_LE(r.min_window_distance_m, at_crossing + 0.005);
  EXPECT_GE(r.min_window_distance_time_s, downswingStart_s(ActivationSchedule{}));
}

TEST(FeasibilityMonitor, ResetStartsAFreshSwing) {
  GolferSystem g(GolferParams{}, club(), address(), ActivationSchedule{}, SwingSettings{});
  FeasibilityMonitor m(g, windowOf(address()), 0.0);
  g.system().realize(g.state(), SimTK::Stage::Velocity);
  m.observe(g, g.state());
  // At address the face centre sits at the window's back edge, at the ball
  // centre's height (the address solve's target, met to its tolerance).
  EXPECT_LT(m.report().min_window_distance_m, 0.005);
  m.reset(windowOf(address()), 5.0);
  EXPECT_EQ(m.report().steps_observed, 0);
  EXPECT_EQ(m.report().min_window_distance_m, 1e9);
  EXPECT_DOUBLE_EQ(m.report().ground_allowance_m, 0.05 * Anthropometry{}.height_m);
  EXPECT_TRUE(m.report().feasible());
}

// One system, one monitor, two swings (the optimiser's worker loop): the
// second swing after reset() reports exactly what the first did, and what a
// fresh system's swing reports (same inputs, same result).
TEST(FeasibilityMonitor, ReusedOnOneSystemReportsTheSameSwingAlike) {
  SwingSettings settings;
  settings.sample_interval_s = -1;
  settings.duration_s = 0.9;  // past the downswing start: every check has data
  const ActivationSchedule s;
  GolferSystem sys(GolferParams{}, club(), address(), s, settings);
  FeasibilityMonitor m(sys, windowOf(address()), downswingStart_s(s));
  const auto observer = [&](const GolferSystem& g, const SimTK::State& st) {
    m.observe(g, st);
    return false;
  };
  simulateSwing(sys, observer);
  const FeasibilityReport first = m.report();
  m.reset(windowOf(address()), downswingStart_s(s));
  simulateSwing(sys, observer);
  const FeasibilityReport& second = m.report();
  EXPECT_GT(first.steps_observed, 50);
  EXPECT_EQ(second.steps_observed, first.steps_observed);
  EXPECT_EQ(second.rom_excess, first.rom_excess);
  EXPECT_EQ(second.intersecting_pairs, first.intersecting_pairs);
  EXPECT_EQ(second.intersecting_pair_time_s, first.intersecting_pair_time_s);
  EXPECT_EQ(second.min_window_distance_m, first.min_window_distance_m);
  EXPECT_EQ(second.max_ground_penetration_m, first.max_ground_penetration_m);
  // The downswing was observed (at 0.9 s the head is still high behind).
  EXPECT_LT(first.min_window_distance_m, 1e9);
  EXPECT_GE(first.min_window_distance_time_s, downswingStart_s(s));
}

TEST(FeasibilityMonitor, RejectsBadOptions) {
  GolferSystem g(GolferParams{}, club(), address(), ActivationSchedule{}, SwingSettings{});
  FeasibilityOptions o;
  o.segment_radius_scale = 0.0;
  EXPECT_THROW(FeasibilityMonitor(g, windowOf(address()), 0.8, o), InputError);
  BallWindow w = windowOf(address());
  w.forward_m = -0.1;
  EXPECT_THROW(FeasibilityMonitor(g, w, 0.8), InputError);
  w.forward_m = std::nan("");
  EXPECT_THROW(FeasibilityMonitor(g, w, 0.8), InputError);
}

}  // namespace
}  // namespace golfdrive::golfer
