// Ground contact as thesis Sec. 3.5.3 item 3 reads (swing_cost.h): a
// clubhead that would enter the ground by d raises the golfer's hips by d,
// up to 5 % of the golfer's height, and the swing is judged again from that
// posture with the ball still on its tee; only the depth no allowed raise
// removes is penalised. The optimised nominal schedule on a 2 in tee goes
// about 30 mm into the ground (docs/optimize.md); on its own 4 in tee it
// stays out of it.
#include <gtest/gtest.h>

#include "core/units.h"
#include "scenarios/config/golfer_config.h"
#include "scenarios/config/scenario.h"
#include "scenarios/drive/drive.h"
#include "scenarios/drive/swing_cost.h"

namespace golfdrive::scenarios {
namespace {

SwingOptimizationSetup nominalOnTee(double tee_length_in, double allowance_fraction = 0.05) {
  SwingOptimizationSetup s =
      optimizationSetup(loadScenarioFile(std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/optimize_nominal.yaml"));
  TeeSetup tee;
  tee.length_m = units::inToM(tee_length_in);
  s.address.tee_height_m = tee.ballBottomHeight_m();
  s.ground_allowance_fraction = allowance_fraction;
  // On the lower tee's address the schedule takes one joint past its range
  // of motion, a worse level than ground contact: that check is off here,
  // so the ground rule is what decides the level.
  s.enforce_range_of_motion = false;
  return s;
}

SwingEvaluation optimisedNominalOn(const SwingOptimizationSetup& setup) {
  SwingCost cost(setup, 1);
  return cost.evaluate(cost.space().toVector(loadScheduleFile(std::string(GOLFDRIVE_SOURCE_DIR) +
                                                              "/scenarios/schedules/optimised_nominal.yaml")),
                       0);
}

TEST(HipRaise, ASwingThatStaysOutOfTheGroundIsNotRaised) {
  const SwingEvaluation r = optimisedNominalOn(nominalOnTee(4.0));
  EXPECT_EQ(r.max_ground_penetration_m, 0.0);
  EXPECT_EQ(r.hip_raise_m, 0.0);
  EXPECT_EQ(r.level, CostLevel::Feasible);
}

// The raise is the depth (to the passes' 0.1 mm), the swing is scored from
// the raised posture (not as ground contact), and the ball it strikes sits
// on its tee in Ground.
TEST(HipRaise, ARaiseOfTheDepthIsTakenAndTheBallStaysOnItsTee) {
  const SwingOptimizationSetup setup = nominalOnTee(2.0);
  const SwingEvaluation r = optimisedNominalOn(setup);
  EXPECT_GT(r.hip_raise_m, 0.010);
  EXPECT_LT(r.hip_raise_m, 0.05 * setup.golfer.body.height_m);
  EXPECT_NEAR(r.hip_raise_m, r.max_ground_penetration_m, kHipRaiseTolerance_m);
  EXPECT_NE(r.level, CostLevel::GroundContact) << costLevelName(r.level);
  if (r.struck) {
    EXPECT_NEAR(r.p_GBallCentre_m.y, setup.address.tee_height_m + setup.flight.ball.radius_m(), 1e-12);
  }
}

// With an allowance smaller than the depth, the raise is the allowance and
// the depth left over is the penalty (kGroundBase + 1e5 per metre); with
// none, the whole depth is.
TEST(HipRaise, DepthBeyondTheAllowanceIsPenalisedByWhatIsLeft) {
  const SwingEvaluation free_raise = optimisedNominalOn(nominalOnTee(2.0));
  const double depth_m = free_raise.hip_raise_m;
  const SwingOptimizationSetup half = nominalOnTee(2.0, 0.0);
  const double height_m = half.golfer.body.height_m;
  const double allowance_m = 0.5 * depth_m;
  const SwingEvaluation none = optimisedNominalOn(half);
  const SwingEvaluation partial = optimisedNominalOn(nominalOnTee(2.0, allowance_m / height_m));
  ASSERT_EQ(none.level, CostLevel::GroundContact) << costLevelName(none.level) << " " << none.joints_beyond_rom;
  ASSERT_EQ(partial.level, CostLevel::GroundContact) << costLevelName(partial.level) << " " << partial.joints_beyond_rom
      << " free raise: " << costLevelName(free_raise.level) << " " << free_raise.joints_beyond_rom << " depth " << depth_m;
  // The unraised swing's depth is the raised one's to where the checks end
  // (the face past the window): within the passes' tolerance.
  const double tolerance = 1e5 * kHipRaiseTolerance_m;
  EXPECT_NEAR(none.cost, kGroundBase + 1e5 * depth_m, tolerance);
  EXPECT_NEAR(partial.cost, kGroundBase + 1e5 * (depth_m - allowance_m), tolerance);
}

}  // namespace
}  // namespace golfdrive::scenarios
