// The robust swing cost (scenarios/drive/robust_cost.h) on real swings of
// the nominal setup (rigid A1 at 46 in, 4 in tee): common random numbers
// (the noise study's offsets, the same cost on any worker and thread
// count), the per-draw accounting, the real ball on the nominal's tee
// repeating the imposed impact, and the `optimize.robustness` section's
// checks. Each drive takes about 0.1 s; a robust evaluation of N draws is
// N + 1 of them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/input_error.h"
#include "optim/optim.h"
#include "scenarios/config/golfer_config.h"
#include "scenarios/config/scenario.h"
#include "scenarios/drive/robust_cost.h"
#include "scenarios/tasks/noise_task.h"
#include "scenarios/tasks/optimize_task.h"
#include "../common/input_error_of.h"

namespace golfdrive::scenarios {
namespace {

const std::string kSource = GOLFDRIVE_SOURCE_DIR;

SwingOptimizationSetup nominalScenarioSetup() {
  return optimizationSetup(loadScenarioFile(kSource + "/scenarios/optimize_from_nominal.yaml"));
}

// The brittle nominal optimum: 42 of 100 noisy swings strike the face at
// ±6 ms (docs/noise.md).
std::vector<double> brittleNominal(const ScheduleSpace& space) {
  return space.toVector(loadScheduleFile(kSource + "/scenarios/schedules/optimised_nominal.yaml"));
}

RobustnessOptions robustness(int draws, double halfwidth_ms) {
  RobustnessOptions r;
  r.enabled = true;
  r.draws = draws;
  r.timing_noise_s = 1e-3 * halfwidth_ms;
  r.seed = 1;
  return r;
}

std::string scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "golfdrive_robust_test" / name;
  std::filesystem::remove_all(dir);
  return dir.string();
}

// Common random numbers: the draws are the first N swings of a noise study
// with the same seed and half-width (so `golfdrive noise` sees the same
// perturbations), fixed once for all candidates; the same candidate costs
// the same on either worker, again after another candidate, and on a
// one-worker cost; evaluated in parallel on 2 threads it is the same too.
TEST(RobustCost, CommonRandomNumbersGiveOneFunctionOnAnyWorkerAndThreadCount) {
  const SwingOptimizationSetup setup = nominalScenarioSetup();
  RobustSwingCost two(setup, robustness(2, 6.0), 2);
  NoiseOptions study;
  study.swings = 2;
  study.timing_halfwidth_s = 0.006;
  study.seed = 1;
  EXPECT_EQ(two.offsets(), drawTimingOffsets(study));
  const std::vector<double> x = brittleNominal(two.nominalCost().space());
  const RobustEvaluation on0 = two.evaluate(x, 0);
  ASSERT_TRUE(on0.scored) << costLevelName(on0.nominal.level);
  // x and another candidate on both workers at once, then x again on
  // worker 1, which has just swung one of them.
  std::vector<double> other = x;
  other[0] += 0.002;
  std::vector<double> parallel(2);
  optim::parallelForWorkers(2, 2, [&](std::size_t i, int worker) {
    parallel[i] = two.evaluate(i == 0 ? x : other, worker).cost;
  });
  EXPECT_EQ(parallel[0], on0.cost);
  const RobustEvaluation on1 = two.evaluate(x, 1);
  EXPECT_EQ(on1.cost, on0.cost);
  ASSERT_EQ(on1.draws.size(), on0.draws.size());
  for (std::size_t k = 0; k < on0.draws.size(); ++k) {
    EXPECT_EQ(on1.draws[k].strike, on0.draws[k].strike) << k;
    EXPECT_EQ(on1.draws[k].cost_yd, on0.draws[k].cost_yd) << k;
  }
  RobustSwingCost one(setup, robustness(2, 6.0), 1);
  EXPECT_EQ(one.evaluate(x, 0).cost, on0.cost);
}

// The draws' drive is a real ball on the tee the nominal swing needs: at a
// tenth of a millisecond of noise every draw strikes the face and carries
// what the nominal's imposed centre-face impact carries (within 1.5 yd:
// the contact event finds the first touch, 1 µs localised, where the cost
// imposes the strike at its window point, and 0.1 ms moves the swing),
// so the robust cost is the nominal cost within the same margin.
TEST(RobustCost, TinyNoiseRepeatsTheImposedImpactWithARealBall) {
  RobustSwingCost cost(nominalScenarioSetup(), robustness(2, 0.1), 1);
  const RobustEvaluation e = cost.evaluate(brittleNominal(cost.nominalCost().space()), 0);
  ASSERT_TRUE(e.scored);
  EXPECT_EQ(e.struck, 2);
  for (const RobustDraw& d : e.draws) EXPECT_NEAR(d.carry_yd, e.nominal.carry_yd, 1.5);
  EXPECT_NEAR(e.cost, e.nominal.cost, 1.5);
}

// The cost is the mean of the draws' costs: a struck draw's is Eq. 3.16, a
// miss costs miss_penalty_yd and an off-face strike off_face_penalty_yd.
// The brittle nominal misses or mis-hits in some of 6 draws at ±6 ms, and
// costs more than the same swing at ±1 ms, where every draw strikes, and
// more than its nominal swing alone.
TEST(RobustCost, MissesAndOffFaceStrikesCostMoreThanStrikes) {
  const SwingOptimizationSetup setup = nominalScenarioSetup();
  RobustnessOptions noisy = robustness(6, 6.0);
  noisy.miss_penalty_yd = 100.0;
  noisy.off_face_penalty_yd = 50.0;
  RobustSwingCost cost(setup, noisy, 1);
  const std::vector<double> x = brittleNominal(cost.nominalCost().space());
  const RobustEvaluation e = cost.evaluate(x, 0);
  ASSERT_TRUE(e.scored);
  ASSERT_GT(e.missed + e.off_face, 0) << "the brittle swing strikes all six draws";
  EXPECT_EQ(e.struck + e.missed + e.off_face + e.errors, 6);
  double sum = 0.0;
  for (const RobustDraw& d : e.draws) {
    if (d.strike == "face") {
      EXPECT_DOUBLE_EQ(d.cost_yd, driveCost_yd(d.carry_yd, d.offline_yd));
    } else if (d.strike == "missed") {
      EXPECT_EQ(d.cost_yd, 100.0);
    } else if (d.strike == "off_face") {
      EXPECT_EQ(d.cost_yd, 50.0);
    }
    sum += d.cost_yd;
  }
  EXPECT_NEAR(e.cost, sum / 6.0, 1e-9);
  EXPECT_GT(e.cost, e.nominal.cost);

  const RobustEvaluation steady = RobustSwingCost(setup, robustness(3, 1.0), 1).evaluate(x, 0);
  ASSERT_EQ(steady.struck, 3);
  EXPECT_GT(e.cost, steady.cost + 50.0);
}

// A candidate whose nominal swing is not a strike keeps its nominal cost
// and level: no draws run, and the thesis's ranking of the levels stays.
TEST(RobustCost, AnInfeasibleNominalKeepsItsThesisCost) {
  RobustSwingCost cost(nominalScenarioSetup(), robustness(4, 6.0), 1);
  std::vector<double> x = brittleNominal(cost.nominalCost().space());
  const SwingCost& nominal = cost.nominalCost();
  // The downswing wrist pulse 0.1 s late: the face arrives open and late.
  for (std::size_t i = 0; i < x.size(); ++i)
    if (nominal.space().variables()[i].name.rfind("wrist_ds", 0) == 0) x[i] += 0.1;
  const RobustEvaluation e = cost.evaluate(x, 0);
  if (e.nominal.level == CostLevel::Feasible) GTEST_SKIP() << "the shifted swing still strikes";
  EXPECT_FALSE(e.scored);
  EXPECT_TRUE(e.draws.empty());
  EXPECT_EQ(e.cost, e.nominal.cost);
  EXPECT_GT(e.cost, kFeasibleCap);
}

// Robustness off (the default, or the section with enabled: false) is the
// thesis's cost exactly: a short run gives the same evaluations, bit for
// bit, as SwingCost, and results.json has no robustness block.
TEST(RobustCost, OffIsTheThesisCostExactly) {
  const Scenario sc = loadScenarioFile(kSource + "/scenarios/optimize_from_nominal.yaml");
  EXPECT_FALSE(sc.optimize.robustness.enabled);
  OptimizeOptions o = sc.optimize;
  o.max_evaluations = 8;  // the start point and one generation of 6
  o.population = 6;
  o.local_stage = false;
  o.threads = 2;
  const SwingOptimizationSetup setup = optimizationSetup(sc);
  const OptimizeOutcome off = runOptimization(setup, o, scratchDir("off"), false);
  SwingCost thesis(setup, 1);
  EXPECT_EQ(off.cost, thesis.evaluate(off.x_best, 0).cost);
  EXPECT_FALSE(off.robust.scored);
  OptimizeOptions kept_off = o;
  kept_off.robustness = robustness(8, 6.0);
  kept_off.robustness.enabled = false;
  const OptimizeOutcome again = runOptimization(setup, kept_off, scratchDir("kept_off"), false);
  EXPECT_EQ(again.x_best, off.x_best);
  EXPECT_EQ(again.cost, off.cost);
}

// The robust scenario: the section read with its values, the draws'
// seed the scenario's.
TEST(RobustCost, TheRobustScenarioSwitchesItOn) {
  const Scenario sc = loadScenarioFile(kSource + "/scenarios/optimize_robust.yaml");
  const RobustnessOptions& r = sc.optimize.robustness;
  EXPECT_TRUE(r.enabled);
  EXPECT_EQ(r.draws, 8);
  EXPECT_DOUBLE_EQ(r.timing_noise_s, 0.006);
  EXPECT_EQ(r.seed, std::uint64_t(sc.seed));
  EXPECT_EQ(timingsOf(sc.drive.schedule),
            timingsOf(loadScheduleFile(kSource + "/scenarios/schedules/optimised_nominal.yaml")));
}

// Bad keys of optimize.robustness: an InputError naming the file, the line,
// the key and the accepted range; an unknown key is refused.
TEST(RobustCost, BadKeysAreInputErrorsAtTheirLine) {
  const auto message = [](const std::string& robustness_lines) {
    return testing_util::inputErrorOf([&] {
      ScheduleSpaceOptions space;
      const YamlMap root = YamlMap::loadString("optimize:\n  robustness:\n" + robustness_lines, "r.yaml");
      readOptimizeOptions(root.map("optimize"), space);
      root.finish();
    });
  };
  const std::string draws = message("    draws: 0\n");
  EXPECT_NE(draws.find("r.yaml:3"), std::string::npos) << draws;
  EXPECT_NE(draws.find("optimize.robustness.draws"), std::string::npos) << draws;
  EXPECT_NE(draws.find("256"), std::string::npos) << draws;
  const std::string noise = message("    draws: 8\n    timing_noise_ms: 60\n");
  EXPECT_NE(noise.find("r.yaml:4"), std::string::npos) << noise;
  EXPECT_NE(noise.find("timing_noise_ms"), std::string::npos) << noise;
  EXPECT_NE(message("    miss_penalty_yd: -5\n").find("miss_penalty_yd"), std::string::npos);
  EXPECT_NE(message("    off_face_penalty_yd: 1000\n").find("off_face_penalty_yd"), std::string::npos);
  EXPECT_NE(message("    draws: many\n").find("draws"), std::string::npos);
  const std::string typo = message("    drawz: 8\n");
  EXPECT_NE(typo.find("unknown key 'optimize.robustness.drawz'"), std::string::npos) << typo;
  // Read, the section is on unless it says otherwise.
  ScheduleSpaceOptions space;
  const YamlMap root = YamlMap::loadString("optimize:\n  robustness: {draws: 4, enabled: false}\n", "r.yaml");
  const OptimizeOptions o = readOptimizeOptions(root.map("optimize"), space);
  EXPECT_FALSE(o.robustness.enabled);
  EXPECT_EQ(o.robustness.draws, 4);
  EXPECT_FALSE(OptimizeOptions{}.robustness.enabled);
}

// Options outside the ranges given to the cost directly (not from a file).
TEST(RobustCost, TheCostRefusesOptionsOutsideTheirRanges) {
  const SwingOptimizationSetup setup = nominalScenarioSetup();
  EXPECT_THROW(RobustSwingCost(setup, robustness(0, 6.0), 1), InputError);
  EXPECT_THROW(RobustSwingCost(setup, robustness(4, 0.0), 1), InputError);
  RobustnessOptions penalty = robustness(4, 6.0);
  penalty.miss_penalty_yd = std::nan("");
  EXPECT_THROW(RobustSwingCost(setup, penalty, 1), InputError);
}

}  // namespace
}  // namespace golfdrive::scenarios
