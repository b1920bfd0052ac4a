// The optimisation task: result files, history, schedule file round trip,
// determinism for 1 and 2 threads and resumption of a killed run. Small
// budgets: these check the machinery, not the optimum (the nominal run's
// figures are in docs/optimize.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/input_error.h"
#include "scenarios/config/club_config.h"
#include "scenarios/config/golfer_config.h"
#include "scenarios/tasks/optimize_task.h"
#include "scenarios/config/scenario.h"

namespace golfdrive::scenarios {
namespace {

SwingOptimizationSetup setup() {
  return nominalSetup(loadClubFile(std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/clubs/A1.yaml").description);
}

std::string scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "golfdrive_optimize_test" / name;
  std::filesystem::remove_all(dir);
  return dir.string();
}

OptimizeOptions tiny() {
  OptimizeOptions o;
  o.max_evaluations = 24;
  o.population = 8;
  o.local_stage = false;
  o.threads = 2;
  o.seed = 3;
  return o;
}

int lines(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

TEST(OptimizeTask, WritesResultsHistoryAndAReadableSchedule) {
  const std::string dir = scratchDir("files");
  const OptimizeOutcome out = runOptimization(setup(), tiny(), dir, false);
  EXPECT_EQ(out.evaluations, 1 + 16);  // the start point, then two whole generations of 8 in 23
  EXPECT_EQ(lines(dir + "/history.csv"), 1 + out.evaluations);
  std::ifstream in(dir + "/results.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* key : {"clubhead_speed_mph", "attack_angle_deg", "club_path_deg", "face_angle_deg",
                          "dynamic_loft_deg", "toe_mm", "up_mm", "ball_speed_mph", "launch_angle_deg",
                          "launch_direction_deg", "backspin_rpm", "sidespin_rpm", "carry_yd",
                          "offline_yd", "apex_yd", "max_constraint_error_m", "simulated_time_s",
                          "wall_time_s", "schedule", "evaluations", "cost"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["evaluations"].get<int>(), out.evaluations);
  EXPECT_DOUBLE_EQ(j["cost"].get<double>(), out.cost);
  // The schedule file reads back (sequencing checked by the reader) to the best point.
  const golfer::ActivationSchedule back = loadScheduleFile(dir + "/schedule.yaml");
  EXPECT_NEAR(back.wrist_ds_on_s, out.schedule.wrist_ds_on_s, 1e-6);
  EXPECT_NEAR(back.lead_ratio_ds, out.schedule.lead_ratio_ds, 1e-6);
  // The best point's re-run (repaired: no repair penalty) costs no more than
  // the best the optimiser saw.
  double best_seen = 1e300;
  std::ifstream h(dir + "/history.csv");
  std::string line;
  std::getline(h, line);
  while (std::getline(h, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (int c = 0; c < 4; ++c) std::getline(ss, cell, ',');
    best_seen = std::min(best_seen, std::stod(cell));
  }
  EXPECT_LE(out.cost, best_seen + 1e-6);  // history.csv rounds to 1e-6
}

// A run started from a good schedule never answers worse than it: the
// start point is scored on the full cost first (a tiny budget, whose
// CMA-ES candidates are all worse than the optimised nominal).
TEST(OptimizeTask, NeverAnswersWorseThanItsStartPoint) {
  // The setup the optimised nominal was found with (its optimum presses
  // joint limits, so another club can push it past one).
  SwingOptimizationSetup s = optimizationSetup(
      loadScenarioFile(std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/optimize_nominal.yaml"));
  s.start = loadScheduleFile(std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/schedules/optimised_nominal.yaml");
  SwingCost cost(s, 1);
  const double start_cost = cost.evaluate(cost.space().toVector(s.start), 0).cost;
  ASSERT_LT(start_cost, 0.0);  // feasible: a drive
  const OptimizeOutcome out = runOptimization(s, tiny(), scratchDir("start"), false);
  EXPECT_LE(out.cost, start_cost + 1e-9);
  EXPECT_EQ(out.best.level, CostLevel::Feasible);
}

// A looser search accuracy: the search's swings take fewer integrator
// steps, the answer is scored again at the scenario's accuracy (the same
// swing as a run at that accuracy would report), and results.json names
// both accuracies.
TEST(OptimizeTask, SearchAccuracyScoresTheAnswerAtTheScenariosAccuracy) {
  const SwingOptimizationSetup s = setup();
  OptimizeOptions o = tiny();
  o.search_accuracy = 1e-3;
  const std::string dir = scratchDir("search_accuracy");
  const OptimizeOutcome out = runOptimization(s, o, dir, false);
  SwingCost fine(s, 1);
  const SwingEvaluation again = fine.evaluate(out.x_best, 0);
  EXPECT_EQ(out.cost, again.cost);
  EXPECT_EQ(out.best.peak_clubhead_speed_mps, again.peak_clubhead_speed_mps);
  SwingOptimizationSetup loose = s;
  loose.swing.accuracy = 1e-3;
  const SwingEvaluation searched = SwingCost(loose, 1).evaluate(out.x_best, 0);
  EXPECT_NE(searched.peak_clubhead_speed_mps, again.peak_clubhead_speed_mps);  // another integration
  // Both integrations of the same swing agree to the accuracy's order.
  EXPECT_NEAR(searched.peak_clubhead_speed_mps, again.peak_clubhead_speed_mps,
              1e-2 * again.peak_clubhead_speed_mps);
  std::ifstream in(dir + "/results.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["swing_integrator"]["accuracy"].get<double>(), s.swing.accuracy);
  EXPECT_EQ(j["swing_integrator"]["search_accuracy"].get<double>(), 1e-3);
}

TEST(SlowOptimizeTask, OneAndTwoThreadsGiveTheSameAnswer) {
  OptimizeOptions o = tiny();
  o.local_stage = true;
  o.max_evaluations = 100;
  o.global_share = 0.5;
  o.threads = 1;
  const OptimizeOutcome a = runOptimization(setup(), o, scratchDir("t1"), false);
  o.threads = 2;
  const OptimizeOutcome b = runOptimization(setup(), o, scratchDir("t2"), false);
  EXPECT_EQ(a.x_best, b.x_best);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(SlowOptimizeTask, KilledRunResumesToTheSameAnswer) {
  const OptimizeOptions o = tiny();
  const OptimizeOutcome full = runOptimization(setup(), o, scratchDir("full"), false);
  const std::string dir = scratchDir("killed");
  int reports = 0;
  EXPECT_THROW(runOptimization(setup(), o, dir, false,
                               [&](const OptimizeProgress&) {
                                 if (++reports == 2) throw std::runtime_error("killed");
                               }),
               std::runtime_error);
  const OptimizeOutcome resumed = runOptimization(setup(), o, dir, true);
  EXPECT_EQ(resumed.x_best, full.x_best);
  EXPECT_EQ(resumed.cost, full.cost);
  EXPECT_EQ(resumed.evaluations, full.evaluations);
  EXPECT_EQ(lines(dir + "/history.csv"), 1 + full.evaluations);
}

// The default strategy (optimize_task.h): an exploration round on the cost
// without the range-of-motion and intersection branches, then restarts on
// the full cost from the best so far. The answer comes from a full-cost
// round: re-evaluated on the full cost it is the best such evaluation, and
// a killed run resumes to it.
TEST(SlowOptimizeTask, ExplorationThenRestartsAnswerOnTheFullCost) {
  OptimizeOptions o = tiny();
  // 100 for exploring, of which CMA-ES uses whole generations of 8 (96);
  // then the start point on the full cost (1), and the other 303 shared by
  // two full-cost rounds in whole generations (144 of 151, 152 of 159).
  o.max_evaluations = 400;
  o.explore_share = 0.25;
  o.explore_rounds = 1;
  o.restarts = 2;
  const std::string dir = scratchDir("rounds");
  const OptimizeOutcome out = runOptimization(setup(), o, dir, false);
  EXPECT_EQ(out.explore_evaluations, 96);
  EXPECT_EQ(out.evaluations, 96 + 1 + 144 + 152);
  std::ifstream h(dir + "/history.csv");
  std::string line;
  std::getline(h, line);
  std::map<std::string, int> per_stage;
  double best_full = 1e300;
  while (std::getline(h, line)) {
    std::stringstream ss(line);
    std::string evaluation, stage, generation, cell;
    std::getline(ss, evaluation, ',');
    std::getline(ss, stage, ',');
    std::getline(ss, generation, ',');
    std::getline(ss, cell, ',');
    ++per_stage[stage];
    if (stage != "explore") best_full = std::min(best_full, std::stod(cell));
  }
  EXPECT_EQ(per_stage["explore"], 96);
  EXPECT_EQ(per_stage["start"], 1);
  EXPECT_EQ(per_stage["global"], 144);
  EXPECT_EQ(per_stage["global2"], 152);
  SwingCost full_cost(setup(), 1);
  EXPECT_NEAR(full_cost.evaluate(out.x_best, 0).cost, out.cost, 1e-9);
  EXPECT_LE(out.cost, best_full + 1e-6);  // history.csv rounds to 1e-6

  const std::string killed = scratchDir("rounds_killed");
  int reports = 0;
  EXPECT_THROW(runOptimization(setup(), o, killed, false,
                               [&](const OptimizeProgress& p) {
                                 if (p.stage == "global2" && ++reports == 3) throw std::runtime_error("killed");
                               }),
               std::runtime_error);
  const OptimizeOutcome resumed = runOptimization(setup(), o, killed, true);
  EXPECT_EQ(resumed.x_best, out.x_best);
  EXPECT_EQ(resumed.cost, out.cost);
  EXPECT_EQ(lines(killed + "/history.csv"), 1 + out.evaluations);
}

// A continuation (OptimizeOptions::continuation): each step a run of its
// own, the first on a weaker shoulder, the next started from its best; the
// answer is the last step's, scored on the scenario's own golfer; the
// evaluations and history join the steps; a finished run resumed
// evaluates nothing again.
TEST(OptimizeTask, ContinuationStepsStartWhereThePreviousEnded) {
  OptimizeOptions o = tiny();
  o.max_evaluations = 48;
  ContinuationStep weak, own;
  weak.shoulder_total_torque_Nm = 115;
  weak.share = own.share = 0.5;
  o.continuation = {weak, own};
  const std::string dir = scratchDir("continuation");
  const OptimizeOutcome out = runOptimization(setup(), o, dir, false);
  ASSERT_EQ(out.steps.size(), 2u);
  EXPECT_EQ(out.steps[0].shoulder_total_torque_Nm, 115.0);
  EXPECT_EQ(out.steps[1].shoulder_total_torque_Nm, setup().golfer.muscles.shoulder_total_torque_Nm);
  EXPECT_EQ(out.evaluations, out.steps[0].evaluations + out.steps[1].evaluations);
  EXPECT_EQ(out.steps[0].evaluations, 1 + 16);  // 24 each: the start, then two generations of 8
  // Step 2 starts from step 1's best (schedule.yaml keeps 6 decimals).
  const SwingCost own_cost(setup(), 1);
  const std::vector<double> step1_best = own_cost.space().toVector(loadScheduleFile(dir + "/step_1/schedule.yaml"));
  std::ifstream start_file(dir + "/step_2/start_stage.json");
  const std::vector<double> step2_start = nlohmann::json::parse(start_file)["x_best"].get<std::vector<double>>();
  ASSERT_EQ(step2_start.size(), step1_best.size());
  for (std::size_t i = 0; i < step1_best.size(); ++i) EXPECT_NEAR(step2_start[i], step1_best[i], 1e-6) << i;
  // The answer belongs to the scenario's own golfer.
  SwingCost check(setup(), 1);
  EXPECT_NEAR(check.evaluate(out.x_best, 0).cost, out.cost, 1e-9);
  EXPECT_LE(out.cost, out.steps[1].cost + 1e-9);
  // Joined history and results.
  EXPECT_EQ(lines(dir + "/history.csv"), 1 + out.evaluations);
  std::ifstream res(dir + "/results.json");
  const auto j = nlohmann::json::parse(res);
  EXPECT_EQ(j["evaluations"].get<int>(), out.evaluations);
  ASSERT_EQ(j["continuation"].size(), 2u);
  EXPECT_EQ(j["continuation"][0]["shoulder_total_Nm"].get<double>(), 115.0);
  const OptimizeOutcome again = runOptimization(setup(), o, dir, true);
  EXPECT_EQ(again.x_best, out.x_best);
  EXPECT_EQ(again.cost, out.cost);
  EXPECT_EQ(again.evaluations, out.evaluations);
}

// The scenario's optimize.continuation: steps read with the section's
// search options as defaults; shares that do not sum to 1, or a last step
// that is not the scenario's own golfer, are refused at their line.
TEST(OptimizeTask, ContinuationIsReadAndCheckedAtItsLine) {
  const auto read = [](const std::string& text) {
    ScheduleSpaceOptions space;
    const YamlMap root = YamlMap::loadString(text, "s.yaml");
    OptimizeOptions o = readOptimizeOptions(root.map("optimize"), space);
    root.finish();
    return o;
  };
  const OptimizeOptions o = read(
      "optimize:\n  initial_step: 0.05\n  continuation:\n"
      "    - {shoulder_total_Nm: 115, share: 0.4, restarts: 1}\n"
      "    - {share: 0.6, search_accuracy: 1.0e-3}\n");
  ASSERT_EQ(o.continuation.size(), 2u);
  EXPECT_EQ(o.continuation[0].search_accuracy, 0.0);  // the scenario's
  EXPECT_EQ(o.continuation[1].search_accuracy, 1e-3);
  EXPECT_EQ(o.continuation[0].shoulder_total_torque_Nm, 115.0);
  EXPECT_EQ(o.continuation[0].restarts, 1);
  EXPECT_EQ(o.continuation[1].shoulder_total_torque_Nm, 0.0);
  EXPECT_EQ(o.continuation[1].initial_step, 0.05);
  const auto message = [&](const std::string& text) {
    try {
      read(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("optimize:\n  continuation:\n    - {share: 0.4}\n    - {share: 0.5}\n").find("sum to 0.9"),
            std::string::npos);
  const std::string last = message(
      "optimize:\n  continuation:\n    - {share: 0.4}\n    - {shoulder_total_Nm: 140, share: 0.6}\n");
  EXPECT_NE(last.find("s.yaml:4: key 'optimize.continuation[2].shoulder_total_Nm'"), std::string::npos) << last;
  const std::string typo = message(
      "optimize:\n  continuation:\n    - {share: 0.4, inital_step: 0.1}\n    - {share: 0.6}\n");
  EXPECT_NE(typo.find("s.yaml:3: unknown key 'optimize.continuation[1].inital_step'"), std::string::npos) << typo;
  EXPECT_NE(message("optimize:\n  continuation: [{share: 1.0}]\n").find("2 to 50"), std::string::npos);
  const std::string loose = message(
      "optimize:\n  continuation:\n    - {share: 0.4, search_accuracy: 0.1}\n    - {share: 0.6}\n");
  EXPECT_NE(loose.find("s.yaml:3: key 'optimize.continuation[1].search_accuracy'"), std::string::npos) << loose;
}

}  // namespace
}  // namespace golfdrive::scenarios
