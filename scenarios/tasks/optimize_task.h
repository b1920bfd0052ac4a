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

#include "scenarios/config/optimize_file.h"
#include "scenarios/drive/robust_cost.h"
#include "scenarios/drive/swing_cost.h"

namespace golfdrive::scenarios {

/// A progress report after each generation or poll.
struct OptimizeProgress {
  std::string stage;      ///< "global" or "local"
  int evaluations = 0;    ///< whole run so far
  int max_evaluations = 0;
  double best_cost = 0;
  SwingEvaluation best;   ///< details of the best point so far
  double elapsed_s = 0;
  bool finished = false;  ///< the run's last report: its line can end
};
using OptimizeProgressSink = std::function<void(const OptimizeProgress&)>;

struct OptimizeOutcome {
  std::vector<double> x_best;        ///< repaired
  golfer::ActivationSchedule schedule;
  SwingEvaluation best;              ///< re-evaluated at x_best
  /// With options.robustness: x_best's draws (robust_cost.h), re-evaluated.
  RobustEvaluation robust;
  double cost = 0;                   ///< the robust cost with robustness, else best.cost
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
/// An optimiser's stop reason (optim's code, as results.json keeps it) in words.
std::string stopReasonText(const std::string& code);
/// What a budget of `budget` evaluations leaves a full-cost round when it is
/// below one generation of `population` (the search then cannot leave its
/// start point): a warning, or "" when the budget is enough.
std::string budgetWarning(int budget, int round_budget, int population, const std::string& algorithm);

std::string scheduleYaml(const golfer::ActivationSchedule& s, const std::string& header_comment);

}  // namespace golfdrive::scenarios
