// The `optimize:` section (optimize_file.h).
#include "scenarios/config/optimize_file.h"

#include <cmath>
#include <string>
#include <vector>

#include "core/units.h"

namespace golfdrive::scenarios {
namespace {

// The tee is the one extra variable of its own: the ball's X/Z position is
// where the window's best impact happens (Sec. 3.5.3, 5.3). The file gives
// tee lengths, as a scenario's tee.length_in; the search runs on the ball's
// height above the ground (TeeSetup converts). Absent bounds keep the
// space's own (1-3.5 in above the ground).
void readTeeVariable(const YamlMap& m, ScheduleSpaceOptions& space) {
  for (const char* old_key : {"optimize_tee_height", "tee_height_min_in", "tee_height_max_in"})
    if (m.has(old_key))
      m.fail(old_key, "the tee is given by its length, as tee.length_in: use optimize_tee_length, "
                      "tee_length_min_in and tee_length_max_in");
  space.tee_height = m.boolean("optimize_tee_length", space.tee_height);
  const Range range = inchesRange(kMinTeeLength_m, kMaxTeeLength_m);
  const auto bound = [&](const char* key, double& height_m) {
    if (m.has(key)) height_m = TeeSetup{units::inToM(m.number(key, range))}.ballBottomHeight_m();
  };
  bound("tee_length_min_in", space.tee_height_min_m);
  bound("tee_length_max_in", space.tee_height_max_m);
  if (!(space.tee_height_min_m < space.tee_height_max_m))
    m.fail(m.has("tee_length_max_in") ? "tee_length_max_in" : "tee_length_min_in",
           "tee_length_max_in must be greater than tee_length_min_in");
}

// `optimize.robustness` (drive/robust_cost.h): present, it switches the
// robust cost on (enabled: false keeps the section and switches it off).
// The draws' seed is the scenario's (scenario.cpp).
RobustnessOptions readRobustness(const YamlMap& m) {
  RobustnessOptions r;
  r.enabled = m.boolean("enabled", true);
  r.draws = m.integer("draws", {1, 256}, r.draws);
  r.timing_noise_s = 1e-3 * m.number("timing_noise_ms", {0.1, 50.0}, 1e3 * r.timing_noise_s);
  r.miss_penalty_yd = m.number("miss_penalty_yd", {0.0, kFeasibleCap}, r.miss_penalty_yd);
  r.off_face_penalty_yd = m.number("off_face_penalty_yd", {0.0, kFeasibleCap}, r.off_face_penalty_yd);
  m.finish();
  return r;
}

/// The keys of SearchOptions in a run's section or a continuation step,
/// each defaulting to `defaults`.
SearchOptions readSearchOptions(const YamlMap& m, const SearchOptions& defaults) {
  SearchOptions o = defaults;
  o.global_share = m.number("global_share", {0.05, 1.0}, o.global_share);
  o.explore_share = m.number("explore_share", {0.0, 0.9}, o.explore_share);
  o.restarts = m.integer("restarts", {1, 100}, o.restarts);
  o.initial_step = m.number("initial_step", {1e-4, 1.0}, o.initial_step);
  o.search_accuracy = m.number("search_accuracy", {1e-10, 1e-2}, o.search_accuracy);
  return o;
}

}  // namespace

OptimizeOptions readOptimizeOptions(const YamlMap& m, ScheduleSpaceOptions& space) {
  OptimizeOptions o;
  o.algorithm = m.choice("algorithm", {"cmaes", "ga"}, o.algorithm);
  o.local_stage = m.boolean("local_stage", o.local_stage);
  o.max_evaluations = m.integer("max_evals", {20, 1e7}, o.max_evaluations);
  static_cast<SearchOptions&>(o) = readSearchOptions(m, o);
  o.explore_rounds = m.integer("explore_rounds", {1, 10}, o.explore_rounds);
  o.seed = static_cast<unsigned long long>(m.integer("seed", {0, 2147483647}, int(o.seed)));
  o.threads = m.integer("threads", {1, 256}, o.threads);
  o.population = m.integer("population", {0, 100000}, o.population);
  o.local_time_halfwidth_s =
      1e-3 * m.number("local_time_halfwidth_ms", {1, 1000}, 1e3 * o.local_time_halfwidth_s);
  o.local_ratio_halfwidth = m.number("local_ratio_halfwidth", {0.001, 1.0}, o.local_ratio_halfwidth);
  readTeeVariable(m, space);
  if (const auto r = m.optionalMap("robustness")) o.robustness = readRobustness(*r);
  if (m.has("continuation")) {
    double shares = 0.0;
    const std::vector<YamlMap> steps = m.maps("continuation", 2, 50);
    for (const YamlMap& step : steps) {
      ContinuationStep c;
      static_cast<SearchOptions&>(c) = readSearchOptions(step, o);  // default: the section's
      c.shoulder_total_torque_Nm = step.number("shoulder_total_Nm", {1.0, 1000.0}, 0.0);
      c.share = step.number("share", {0.001, 1.0});
      shares += c.share;
      o.continuation.push_back(c);
    }
    if (steps.back().has("shoulder_total_Nm"))
      steps.back().fail("shoulder_total_Nm",
                        "the last step optimises the scenario's own golfer: leave this key out");
    if (std::fabs(shares - 1.0) > 1e-6)
      m.fail("continuation", "the steps' shares sum to " + std::to_string(shares) + "; they must sum to 1");
  }
  m.finish();
  return o;
}

}  // namespace golfdrive::scenarios
