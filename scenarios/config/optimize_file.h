#pragma once
/// @file
/// The `optimize:` section of a scenario (task optimize): how the swing
/// optimisation searches (tasks/optimize_task.h runs it). Read with the
/// strict reader; every key with its range, SI inside.
///
///   optimize:
///     algorithm: cmaes | ga        global stage
///     local_stage: true            pattern search after it
///     max_evals: 4000              20..1e7, the whole run
///     global_share, explore_share, restarts, initial_step, search_accuracy
///     explore_rounds, seed, threads, population
///     local_time_halfwidth_ms, local_ratio_halfwidth
///     optimize_tee_length, tee_length_min_in, tee_length_max_in
///     continuation: [{shoulder_total_Nm, share, <search keys>}, ...]
///     robustness:                  opt-in (absent: the thesis's cost)
///       enabled: true              false: the section kept, switched off
///       draws: 16                  1..256 timing-noise draws per candidate
///       timing_noise_ms: 6         0.1..50: ±h on every timing (uniform)
///       miss_penalty_yd: 100       0..900: a missed draw's cost
///       off_face_penalty_yd: 50    0..900: an off-face draw's cost
///     (the draws' seed is the scenario's `seed`; drive/robust_cost.h)

#include <string>
#include <vector>

#include "scenarios/config/yaml_reader.h"
#include "scenarios/drive/drive.h"
#include "scenarios/drive/robust_cost.h"
#include "scenarios/drive/schedule_space.h"

namespace golfdrive::scenarios {

/// How a run searches, per run (OptimizeOptions) or per continuation step
/// (ContinuationStep, defaulting to the run's).
struct SearchOptions {
  double global_share = 0.75;       ///< of max_evaluations for the global stage
  /// Share of the global stage for a first exploration round on the cost
  /// without its range-of-motion and segment-intersection branches (the
  /// other levels and Eq. 3.16 as they are). On the thesis's cost alone a
  /// search from Table 4.4 spends its budget on the range-of-motion level,
  /// which says nothing of the window or the speed; the exploration round
  /// finds the swings that strike the ball at speed, and the rounds on the
  /// full cost then pull them inside the joint ranges and clear of the
  /// body (docs/optimize.md). 0 switches it off. Only full-cost rounds can
  /// supply the answer.
  double explore_share = 0.3;
  /// Global rounds on the full cost, each restarted (fresh step size,
  /// seed + 1000 k) from the best point so far, sharing what is left of
  /// the global budget equally.
  int restarts = 3;
  double initial_step = 0.15;       ///< CMA-ES σ0 / GA mutation, fraction of each range
  /// Integrator accuracy of the search's swings; 0: the scenario's (its
  /// swing.accuracy). A looser one makes each evaluation cheaper (1e-3
  /// takes about 28 % fewer steps than 1e-4 on Table 4.4's swing, `golfdrive
  /// bench swing`); the answer is scored again at the scenario's accuracy,
  /// so results.json always gives that swing.
  double search_accuracy = 0;
  /// The accuracy the search's swings use, given the scenario's.
  double searchAccuracyOr(double scenario_accuracy) const {
    return search_accuracy > 0 ? search_accuracy : scenario_accuracy;
  }
};

/// One step of a continuation (OptimizeOptions::continuation): a run of
/// its own, started from the previous step's best schedule, with its own
/// search options.
struct ContinuationStep : SearchOptions {
  /// The golfer's total shoulder torque T_s for this step (N·m, Eq. 3.3);
  /// 0: the scenario golfer's own. The last step is always 0, so the answer
  /// is the scenario's own problem.
  double shoulder_total_torque_Nm = 0;
  double share = 0;  ///< of OptimizeOptions::max_evaluations
};

struct OptimizeOptions : SearchOptions {
  std::string algorithm = "cmaes";  ///< global stage: "cmaes" or "ga"
  bool local_stage = true;          ///< pattern search after the global stage
  int max_evaluations = 4000;       ///< whole run (both stages)
  /// Independent exploration rounds from the start point (seed + 100 k,
  /// population doubled each round), sharing explore_share equally.
  int explore_rounds = 3;
  unsigned long long seed = 1;
  int threads = 1;
  int population = 0;               ///< 0: the algorithm's default
  double local_time_halfwidth_s = 0.075;  ///< Sec. 3.5.4
  double local_ratio_halfwidth = 0.1;     ///< Sec. 3.5.4
  double local_initial_mesh = 0.1;  ///< pattern search's first poll, fraction of the local box
  double local_minimum_mesh = 1e-3; ///< ≈ 0.15 ms on the ± 75 ms box
  /// Empty: one run. Otherwise a continuation on the golfer's strength
  /// (docs/optimize.md "Continuation"): the steps run in order, each a run
  /// on its share of max_evaluations, in DIR/step_K, started from the
  /// previous step's best; a search started inside the ranges of motion
  /// at a weaker shoulder follows the optimum as the torque rises, where a
  /// search at full strength from Table 4.4 stays outside the ranges.
  std::vector<ContinuationStep> continuation;
  /// The robust cost (drive/robust_cost.h) instead of the thesis's on the
  /// full-cost rounds and the local stage; off unless the section is given.
  RobustnessOptions robustness;
  /// What the run's results depend on besides these options, as its
  /// caller names it: the scenario's SHA-256 (or the club file's) and any
  /// switch of the cost. A resumed run refuses a folder whose run had a
  /// different identity or different options (optimize_task.cpp,
  /// run_identity.json); the thread count is not part of it (the results
  /// do not depend on it).
  std::string problem_identity;
};

/// Reads a scenario's `optimize:` section: algorithm (cmaes | ga),
/// local_stage, max_evals, global_share, seed, threads, population,
/// initial_step, local_time_halfwidth_ms, local_ratio_halfwidth,
/// search_accuracy, optimize_tee_length (bool), tee_length_min_in,
/// tee_length_max_in (whole tees, as tee.length_in; default 1.5-4 in),
/// robustness (a section: enabled, draws, timing_noise_ms, miss_penalty_yd,
/// off_face_penalty_yd).
/// `space` receives the
/// extra variables. Unknown keys are an InputError (YamlMap::finish).
OptimizeOptions readOptimizeOptions(const YamlMap& optimize_section, ScheduleSpaceOptions& space);

}  // namespace golfdrive::scenarios
