// The optimisation's search space: Table 3.4's variables and bounds, the
// schedule mapping and the sequencing repair.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "scenarios/drive/schedule_space.h"

namespace golfdrive::scenarios {
namespace {

TEST(ScheduleSpace, HasTable34sVariablesAndBounds) {
  const ScheduleSpace space;
  ASSERT_EQ(space.size(), 25u);  // Sec. 3.5.2: 19 MTG + 2 MFG timings + 4 ratios
  const auto box = space.box();
  const double t_sim = 1.2;
  // Spot checks against Table 3.4 (multiples of t_sim; ratios 0.3-1.2).
  const auto expect = [&](const char* name, double lo, double hi) {
    const int i = space.index(name);
    ASSERT_GE(i, 0) << name;
    EXPECT_NEAR(box.lower[i], lo, 1e-12) << name;
    EXPECT_NEAR(box.upper[i], hi, 1e-12) << name;
  };
  expect("pelvis_bs_off_s", 0.2 * t_sim, 0.8 * t_sim);
  expect("pelvis_ds_off_s", 0.4 * t_sim, 1.1 * t_sim);
  expect("elbow_bs_on_s", 0.0, 0.8 * t_sim);
  expect("forearm_bs_on_s", 0.0, 0.2 * t_sim);
  expect("wrist_ds_on_s", 0.4 * t_sim, 1.1 * t_sim);
  expect("trail_ratio_ds", 0.3, 1.2);
  expect("pelvis_mfg_on_s", 0.2 * t_sim, 0.8 * t_sim);
  expect("pelvis_mfg_off_s", 0.4 * t_sim, 1.1 * t_sim);
  EXPECT_EQ(space.constraints().size(), 14u);
}

TEST(ScheduleSpace, Table44IsInsideAndFeasibleAndRoundTrips) {
  const ScheduleSpace space;
  const golfer::ActivationSchedule t44;  // defaults = Table 4.4
  const auto x = space.toVector(t44);
  const auto box = space.box();
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_GE(x[i], box.lower[i]) << space.variables()[i].name;
    EXPECT_LE(x[i], box.upper[i]) << space.variables()[i].name;
  }
  EXPECT_EQ(space.violation(x), 0.0);
  EXPECT_EQ(space.repair(x), x);  // identity on a feasible point
  const auto back = space.toSchedule(x);
  EXPECT_EQ(space.toVector(back), x);
  EXPECT_DOUBLE_EQ(back.wrist_ds_on_s, t44.wrist_ds_on_s);
  EXPECT_DOUBLE_EQ(back.trail_ratio_bs, t44.trail_ratio_bs);
  // The downswing starts with the pelvis (0.742 s): Table 4.4's earliest
  // downswing switch.
  EXPECT_DOUBLE_EQ(golfer::downswingStart_s(t44), 0.742);
}

TEST(ScheduleSpace, RepairOfOnePairIsItsProjection) {
  const ScheduleSpace space;
  auto x = space.toVector(golfer::ActivationSchedule{});
  const int on = space.index("pelvis_mfg_on_s"), off = space.index("pelvis_mfg_off_s");
  x[on] = 0.90;
  x[off] = 0.70;  // off 0.2 s before on
  const auto y = space.repair(x);
  // The Euclidean projection onto on <= off: both to the midpoint.
  EXPECT_DOUBLE_EQ(y[on], 0.80);
  EXPECT_DOUBLE_EQ(y[off], 0.80);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (int(i) != on && int(i) != off) {
      EXPECT_EQ(y[i], x[i]);
    }
}

TEST(ScheduleSpace, RepairedRandomPointsAreFeasibleAndInsideTheBox) {
  const ScheduleSpace space;
  const auto box = space.box();
  std::mt19937_64 rng(7);
  int violating = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> x(space.size());
    // Sample a box 20 % larger than the bounds so clamping is exercised too.
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double w = box.upper[i] - box.lower[i];
      x[i] = std::uniform_real_distribution<double>(box.lower[i] - 0.1 * w, box.upper[i] + 0.1 * w)(rng);
    }
    if (space.violation(x) > 0) ++violating;
    const auto y = space.repair(x);
    ASSERT_EQ(space.violation(y), 0.0) << "trial " << trial;
    for (std::size_t i = 0; i < y.size(); ++i) {
      ASSERT_GE(y[i], box.lower[i]);
      ASSERT_LE(y[i], box.upper[i]);
    }
    EXPECT_EQ(space.repair(y), y);  // idempotent
  }
  EXPECT_GT(violating, 1000);  // uniform sampling violates the ordering often: the test bites
}

TEST(ScheduleSpace, TeeHeightIsAnOptionalExtraVariable) {
  ScheduleSpaceOptions o;
  o.tee_height = true;
  const ScheduleSpace space(o);
  ASSERT_EQ(space.size(), 26u);
  ExtraVariableValues e;
  e.has_tee_height = true;
  e.tee_height_m = 0.07;
  const auto x = space.toVector(golfer::ActivationSchedule{}, e);
  EXPECT_DOUBLE_EQ(space.extras(x).tee_height_m, 0.07);
  EXPECT_THROW(space.toVector(golfer::ActivationSchedule{}), std::invalid_argument);
}

TEST(ScheduleSpace, LocalBoxIsThesisPatternSearchBox) {
  const ScheduleSpace space;
  const auto x = space.toVector(golfer::ActivationSchedule{});
  const auto b = space.localBox(x);
  const int wrist = space.index("wrist_ds_on_s"), ratio = space.index("lead_ratio_ds");
  EXPECT_NEAR(b.lower[wrist], x[wrist] - 0.075, 1e-12);  // Sec. 3.5.4: ± 75 ms
  EXPECT_NEAR(b.upper[wrist], x[wrist] + 0.075, 1e-12);
  EXPECT_NEAR(b.upper[ratio], x[ratio] + 0.1, 1e-12);     // ± 0.1
  const int fbs = space.index("forearm_bs_on_s");         // 0.024 s: cut at 0
  EXPECT_DOUBLE_EQ(b.lower[fbs], 0.0);
}

}  // namespace
}  // namespace golfdrive::scenarios
