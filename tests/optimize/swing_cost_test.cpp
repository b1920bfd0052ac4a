// The optimisation's cost (thesis Sec. 3.5.1, 3.5.3) on real swings: the
// formula, the feasible-beats-infeasible ordering, the repair penalty and
// determinism across workers. One cost object (address solved once) serves
// every test; each swing takes about 0.1 s.
#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/config/club_config.h"
#include "scenarios/config/golfer_config.h"
#include "scenarios/config/scenario.h"
#include "scenarios/drive/swing_cost.h"

namespace golfdrive::scenarios {
namespace {

// The setup the optimised nominal schedule was found with: its optimum
// presses joint limits, so only that club and tee keep it feasible.
SwingOptimizationSetup nominalScenarioSetup() {
  return optimizationSetup(
      loadScenarioFile(std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/optimize_nominal.yaml"));
}

SwingCost& sharedCost() {
  static SwingCost cost(nominalScenarioSetup(), 2);
  return cost;
}

std::vector<double> optimisedNominal(const SwingCost& cost) {
  return cost.space().toVector(
      loadScheduleFile(std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/schedules/optimised_nominal.yaml"));
}

TEST(SwingCost, IsEquation316InYards) {
  EXPECT_DOUBLE_EQ(driveCost_yd(280.0, 0.0), -280.0);
  // 15 yd offline (half a tour fairway) costs exactly one yard of carry.
  EXPECT_DOUBLE_EQ(driveCost_yd(280.0, 15.0), -279.0);
  EXPECT_DOUBLE_EQ(driveCost_yd(280.0, -30.0), -276.0);  // progressive, either side
}

TEST(SwingCost, LevelsLeaveNoOverlap) {
  // Worst amounts each level admits (the caps in swing_cost.cpp) stay
  // below the next level's base, so any feasible swing beats any
  // infeasible one and a less severe failure beats a more severe one.
  EXPECT_LT(kFeasibleCap, kWindowBase);
  EXPECT_LT(kWindowBase + 1e3 * 8.0, kGroundBase);
  EXPECT_LT(kGroundBase + 1e5 * 0.8, kIntersectionBase);
  EXPECT_LT(kIntersectionBase + 1e4 * 50 + 1e4 * 10.0, kRomBase);
  EXPECT_LT(kRomBase + 1e4 * golfer::kNumCoords + 1e4 * 50.0, kFailureCost);
}

// A strike beyond the shaft's range ranks below every in-range strike of
// the same drive cost, by at least the step, grows with the excess, and
// stays above a missed window (capped like a strike).
TEST(SwingCost, ShaftOutOfRangeRanksBetweenStrikesAndMisses) {
  EXPECT_DOUBLE_EQ(shaftRangeCost_yd(-280.0, 1.0), -280.0 + kShaftRangeStep_yd);
  EXPECT_DOUBLE_EQ(shaftRangeCost_yd(-280.0, 1.1), -280.0 + kShaftRangeStep_yd + 0.1 * kShaftRangeSlope_yd);
  EXPECT_LT(shaftRangeCost_yd(-280.0, 1.1), shaftRangeCost_yd(-280.0, 1.2));
  EXPECT_DOUBLE_EQ(shaftRangeCost_yd(-280.0, 50.0), kFeasibleCap);
  EXPECT_LT(kFeasibleCap, kWindowBase);
}

// The optimised nominal schedule swung with the flexible A1: a strike the
// rigid club makes feasibly, but the shaft passes the element's valid
// range in the takeaway (173 mm against 148, docs/shaft.md), so the cost
// ranks it below the in-range strikes, graded by how far out it went; with
// the check off the same swing only reports it. (The flexible club also
// moves a joint past its range, a worse level: that check is off here.)
// A rigid club never uses any of the range.
// A shaft a twentieth as stiff bends past twice its range early in the
// swing: the swing stops there, ranked as the worst window miss.
TEST(SwingCost, AWildShaftStopsTheSwingAtTheWorstMiss) {
  SwingOptimizationSetup setup = nominalScenarioSetup();
  setup.club_model = "flexible";
  shaft::Cubic& ei = setup.club.shaft_profile.bending_stiffness_Nm2;
  ei = {0.05 * ei.c0, 0.05 * ei.c1, 0.05 * ei.c2, 0.05 * ei.c3};
  SwingCost soft(setup, 1);
  const SwingEvaluation out = soft.evaluate(optimisedNominal(soft), 0);
  ASSERT_TRUE(out.shaft_wild) << out.failure;
  EXPECT_EQ(out.level, CostLevel::ShaftOutOfRange);
  EXPECT_DOUBLE_EQ(out.cost, kShaftWildCost);
  EXPECT_FALSE(out.struck);
  EXPECT_GT(out.max_shaft_range_fraction, kShaftWildFraction);
  EXPECT_LT(out.simulated_time_s, 0.9 * setup.swing.duration_s);
  EXPECT_GE(kShaftWildCost, kWindowBase + 1e3 * 8.0);  // no miss ranks below it
  EXPECT_LT(kShaftWildCost, kGroundBase);
}

TEST(SwingCost, ShaftOutOfRangeIsItsOwnLevel) {
  SwingOptimizationSetup setup = nominalScenarioSetup();
  setup.club_model = "flexible";
  setup.enforce_range_of_motion = false;
  SwingCost flexible(setup, 1);
  const std::vector<double> x = optimisedNominal(flexible);
  const SwingEvaluation out = flexible.evaluate(x, 0);
  ASSERT_EQ(out.level, CostLevel::ShaftOutOfRange) << out.failure;
  EXPECT_GT(out.max_shaft_range_fraction, 1.0);
  ASSERT_TRUE(out.struck);
  EXPECT_NEAR(out.cost,
              shaftRangeCost_yd(driveCost_yd(out.carry_yd, out.offline_yd), out.max_shaft_range_fraction),
              1e-9);
  setup.enforce_shaft_range = false;
  SwingCost reporting(setup, 1);
  const SwingEvaluation reported = reporting.evaluate(x, 0);
  EXPECT_EQ(reported.level, CostLevel::Feasible) << reported.failure;
  EXPECT_NEAR(reported.cost, out.cost - kShaftRangeStep_yd -
                                 kShaftRangeSlope_yd * (out.max_shaft_range_fraction - 1.0), 1e-9);
  EXPECT_EQ(reported.max_shaft_range_fraction, out.max_shaft_range_fraction);
  EXPECT_EQ(sharedCost().evaluate(optimisedNominal(sharedCost()), 0).max_shaft_range_fraction, 0.0);
}

// The optimised nominal schedule strikes the ball inside the window with a
// swing inside every joint's range of motion and free of segment
// intersections and ground contact (the thesis's full cost); Table 4.4 (the
// thesis's schedule for its own joint definitions) is infeasible in this
// model (its torso and wrists pass their ranges in the follow-through,
// docs/golfer.md). The feasible swing must cost less.
TEST(SwingCost, FeasibleSwingBeatsInfeasibleOne) {
  SwingCost& cost = sharedCost();
  const SwingEvaluation good = cost.evaluate(optimisedNominal(cost), 0);
  const SwingEvaluation t44 = cost.evaluate(cost.space().toVector(golfer::ActivationSchedule{}), 0);
  ASSERT_EQ(good.level, CostLevel::Feasible) << good.failure;
  EXPECT_TRUE(good.struck);
  EXPECT_GT(good.window_points, 0);
  EXPECT_NE(t44.level, CostLevel::Feasible);
  EXPECT_LT(good.cost, t44.cost);
  // A feasible cost is Eq. 3.16 of its own carry and offline.
  EXPECT_NEAR(good.cost, driveCost_yd(good.carry_yd, good.offline_yd), 1e-9);
  // The imposed impact is a centre-face strike (within the impact model's
  // ball-centre offset of 0.5 mm, impact.h) with the ball on its tee: its
  // centre one radius above the 3.5 in tee height (localised to 1 µs, at
  // 45 m/s under 0.1 mm).
  EXPECT_LT(std::hypot(good.impact.toe_m, good.impact.up_m), 1e-3);
  EXPECT_NEAR(good.p_GBallCentre_m.y, units::inToM(3.5) + cost.setup().flight.ball.radius_m(), 1e-4);
  // Physical bounds of a driver strike: smash factor 1.3-1.55 (COR 0.83).
  const double smash = good.impact.launch.ball_speed_mps / good.delivery.clubhead_speed_mps;
  EXPECT_GT(smash, 1.3);
  EXPECT_LT(smash, 1.55);
}

TEST(SwingCost, SameAnswerOnAnyWorkerAndAfterOtherSwings) {
  SwingCost& cost = sharedCost();
  const auto x = cost.space().toVector(golfer::ActivationSchedule{});
  auto other = x;
  other[std::size_t(cost.space().index("wrist_ds_on_s"))] += 0.03;
  const SwingEvaluation a = cost.evaluate(x, 0);
  cost.evaluate(other, 1);  // something else on worker 1
  const SwingEvaluation b = cost.evaluate(x, 1);
  const SwingEvaluation c = cost.evaluate(x, 0);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.cost, c.cost);
  EXPECT_EQ(a.rom_excess, b.rom_excess);
  EXPECT_EQ(a.min_window_distance_m, c.min_window_distance_m);
}

TEST(SwingCost, OutOfOrderPointIsSimulatedRepairedAndPenalised) {
  SwingCost& cost = sharedCost();
  const ScheduleSpace& space = cost.space();
  auto x = space.toVector(golfer::ActivationSchedule{});
  const int on = space.index("pelvis_mfg_on_s"), off = space.index("pelvis_mfg_off_s");
  x[off] = x[on] - 0.05;  // MFG off 50 ms before it is on
  const auto repaired = space.repair(x);
  const SwingEvaluation bad = cost.evaluate(x, 0);
  const SwingEvaluation fixed = cost.evaluate(repaired, 0);
  double d2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) d2 += (x[i] - repaired[i]) * (x[i] - repaired[i]);
  EXPECT_NEAR(d2, 2 * 0.025 * 0.025, 1e-15);
  EXPECT_DOUBLE_EQ(bad.cost, fixed.cost + kRepairWeight * d2 * (1.0 + std::fabs(fixed.cost)));
}

// Once the face has gone through the window and past its forward edge the
// cost is settled: the swing stops there (it need not integrate the
// follow-through), and loses no impact point by it. The same swing run to
// t_sim, the follow-through checked, imposes the same impact.
TEST(SwingCost, StopsOnceTheCostIsSettledLosingNoImpactPoint) {
  SwingCost& cost = sharedCost();
  const SwingEvaluation stopped = cost.evaluate(optimisedNominal(cost), 0);
  SwingOptimizationSetup to_end = nominalScenarioSetup();
  to_end.check_follow_through = true;
  SwingCost whole_cost(to_end, 1);
  const SwingEvaluation whole = whole_cost.evaluate(optimisedNominal(whole_cost), 0);
  ASSERT_TRUE(stopped.struck);
  // The face reaches the window's forward edge (0.4 m past the ball) at
  // 45 m/s within about 10 ms of impact: 1.2 s less the impact at ≈ 1.13 s
  // leaves ≥ 40 ms not integrated.
  EXPECT_GT(stopped.simulated_time_s, stopped.impact_time_s);
  EXPECT_LT(stopped.simulated_time_s, stopped.impact_time_s + 0.03);
  EXPECT_DOUBLE_EQ(whole.simulated_time_s, to_end.swing.duration_s);
  EXPECT_EQ(stopped.window_points, whole.window_points);
  EXPECT_EQ(stopped.impact_time_s, whole.impact_time_s);
  EXPECT_EQ(stopped.carry_yd, whole.carry_yd);
  EXPECT_EQ(stopped.offline_yd, whole.offline_yd);
}

// A swing abandoned above a bound (the pattern search's poll centre) stops
// at its first range-of-motion excess: Table 4.4 passes the trail forearm's
// range at about 1.0 s (bench optimize). Its cost is that of the swing so
// far, so it lies between the bound and the whole swing's cost, at the same
// level; a bound at or above kRomBase leaves the swing whole, and a
// feasible swing is never abandoned.
TEST(SwingCost, AbandonedSwingCostsBetweenTheBoundAndItsWholeCost) {
  SwingCost& cost = sharedCost();
  const std::vector<double> t44 = cost.space().toVector(golfer::ActivationSchedule{});
  const SwingEvaluation whole = cost.evaluate(t44, 0);
  const SwingEvaluation cut = cost.evaluate(t44, 1, -250.0);
  ASSERT_EQ(whole.level, CostLevel::RangeOfMotion);
  EXPECT_FALSE(whole.abandoned);
  EXPECT_TRUE(cut.abandoned);
  EXPECT_EQ(cut.level, CostLevel::RangeOfMotion);
  EXPECT_GT(cut.cost, -250.0);
  EXPECT_LE(cut.cost, whole.cost);
  EXPECT_LE(cut.joints_beyond_rom, whole.joints_beyond_rom);
  EXPECT_LT(cut.simulated_time_s, whole.simulated_time_s - 0.05);
  const SwingEvaluation high_bound = cost.evaluate(t44, 1, kRomBase);
  EXPECT_FALSE(high_bound.abandoned);
  EXPECT_EQ(high_bound.cost, whole.cost);
  const SwingEvaluation good = cost.evaluate(optimisedNominal(cost), 0, -1e9);
  EXPECT_FALSE(good.abandoned);
  EXPECT_EQ(good.level, CostLevel::Feasible);
}

// The search tests the ranges of motion rom_search_margin_rad inside the
// golfer's, so that its optimum, pressed against a limit, stays inside it
// when a drive samples the swing more finely: the optimised nominal passes
// with the default margin, and a margin of 0.05 rad (2.9 deg) finds it
// pressing at least one limit. A margin outside [0, 0.05] is refused.
TEST(SwingCost, SearchMarginTightensTheRangesOfMotion) {
  SwingOptimizationSetup setup = nominalScenarioSetup();
  const std::vector<double> x = optimisedNominal(sharedCost());
  EXPECT_EQ(sharedCost().evaluate(x, 0).level, CostLevel::Feasible);
  setup.rom_search_margin_rad = 0.05;
  SwingCost tight(setup, 1);
  const SwingEvaluation e = tight.evaluate(x, 0);
  EXPECT_EQ(e.level, CostLevel::RangeOfMotion);
  EXPECT_GE(e.joints_beyond_rom, 1);
  EXPECT_LE(e.rom_excess_sum, 0.05 * e.joints_beyond_rom + 1e-12);  // less than the margin each
  setup.rom_search_margin_rad = -0.001;
  EXPECT_THROW(SwingCost(setup, 1), InputError);
}

}  // namespace
}  // namespace golfdrive::scenarios
