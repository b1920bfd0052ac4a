#pragma once
/// @file
/// What every task is given by the command that runs it: the scenario
/// (config/scenario.h) and a TaskRun, the command's folder and overrides.
/// The tasks are registered by name in task_registry.h.

#include <functional>
#include <ostream>
#include <string>

#include "scenarios/config/scenario.h"
#include "scenarios/tasks/optimize_task.h"

namespace golfdrive::scenarios {

/// A command's run of one task. Zero or empty: the scenario's own.
struct TaskRun {
  std::string out_dir;
  bool resume = false;            ///< optimize and sweep: continue from the folder's checkpoints
  int threads = 0;                ///< > 0: replaces the scenario's (optimize, sweep, noise)
  int max_evaluations = 0;        ///< > 0: every optimize variant's budget (sweep)
  OptimizeProgressSink progress;  ///< optimize and sweep
  std::ostream* log = nullptr;    ///< the task's printed lines (sweep, noise, optimize's summary)
};

/// Runs `scenario`'s task as `run` says.
using TaskFunction = std::function<void(const Scenario& scenario, const TaskRun& run)>;

}  // namespace golfdrive::scenarios
