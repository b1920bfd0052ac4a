#pragma once
/// @file
/// The swing optimisation task (thesis Sec. 3.5.4): a global derivative-free
/// stage over Table 3.4's box, then a local pattern search in the box best
/// ± 75 ms (timings) and ± 0.1 (ratios), each evaluation one swing
/// (swing_cost.h) on a pool of worker threads with one golfer system each.
/// Checkpoints after every generation plus an evaluation journal (optim.h)
/// let a killed run resume without losing evaluations; the same seed and
/// thread count give the same answer (and, as optim's minimisers draw all
/// candidates before evaluating them, any thread count does).
///
/// Writes DIR/results.json (the full drive's keys for the best swing's
/// imposed impact, plus schedule, evaluations, cost), DIR/history.csv (one
/// row per evaluation) and DIR/schedule.yaml (loadScheduleFile's format).

#include <functional>
#include <string>
#include <vector>

#include "scenarios/swing_cost.h"
#include "scenarios/yaml_reader.h"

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
};

/// Reads a scenario's `optimize:` section: algorithm (cmaes | ga),
/// local_stage, max_evals, global_share, seed, threads, population,
/// initial_step, local_time_halfwidth_ms, local_ratio_halfwidth,
/// search_accuracy, optimize_tee_height (bool), tee_height_min_in,
/// tee_height_max_in (ball bottom above the ground). `space` receives the
/// extra variables. Unknown keys are an InputError (YamlMap::finish).
OptimizeOptions readOptimizeOptions(const YamlMap& optimize_section, ScheduleSpaceOptions& space);

/// A progress report after each generation or poll.
struct OptimizeProgress {
  std::string stage;      ///< "global" or "local"
  int evaluations = 0;    ///< whole run so far
  int max_evaluations = 0;
  double best_cost = 0;
  SwingEvaluation best;   ///< details of the best point so far
  double elapsed_s = 0;
};
using OptimizeProgressSink = std::function<void(const OptimizeProgress&)>;

struct OptimizeOutcome {
  std::vector<double> x_best;        ///< repaired
  golfer::ActivationSchedule schedule;
  SwingEvaluation best;              ///< re-evaluated at x_best
  double cost = 0;
  int evaluations = 0;               ///< both stages
  int global_evaluations = 0;        ///< exploration and full-cost rounds
  int explore_evaluations = 0;
  /// Of `evaluations`, the pattern search's revisits, whose cost came from
  /// its cache instead of a swing (counted in `evaluations`: the path is
  /// the same with or without the cache).
  int cached_evaluations = 0;
  std::string global_stop, local_stop;
  double wall_s = 0;
  /// Evaluations until the best cost came within 1 yd of its final value.
  int evaluations_to_within_1yd = 0;
  /// A continuation's steps, in order (empty for one run).
  struct Step {
    double shoulder_total_torque_Nm = 0;  ///< as run (the golfer's own for the last)
    int evaluations = 0, cached_evaluations = 0;
    double wall_s = 0, cost = 0;
    SwingEvaluation best;
  };
  std::vector<Step> steps;
};

/// Runs both stages, writing checkpoints into out_dir (created). With
/// `resume`, a finished stage is skipped and an unfinished one continues
/// from its checkpoint. Writes the three result files at the end. With
/// options.continuation, runs its steps (runContinuation).
OptimizeOutcome runOptimization(const SwingOptimizationSetup& setup, const OptimizeOptions& options,
                                const std::string& out_dir, bool resume,
                                const OptimizeProgressSink& progress = {});

/// The steps of options.continuation, each like runOptimization in
/// out_dir/step_K (resumable the same way); out_dir then holds the last
/// step's results.json (evaluations summed over the steps, a
/// `continuation` list of the steps), schedule.yaml and the steps'
/// history.csv rows joined (stage "stepK:<round>").
OptimizeOutcome runContinuation(const SwingOptimizationSetup& setup, const OptimizeOptions& options,
                                const std::string& out_dir, bool resume,
                                const OptimizeProgressSink& progress = {});

/// The progress sink of the command line: a one-line bar redrawn in place
/// when stdout is a terminal, plain log lines (every few generations)
/// otherwise.
OptimizeProgressSink consoleProgress();

/// Results JSON of an optimised swing (the full drive's keys).
std::string optimizeResultsJson(const SwingOptimizationSetup& setup, const OptimizeOptions& options,
                                const OptimizeOutcome& outcome);
/// Schedule file text (loadScheduleFile reads it back) with a comment header.
std::string scheduleYaml(const golfer::ActivationSchedule& s, const std::string& header_comment);

}  // namespace golfdrive::scenarios
