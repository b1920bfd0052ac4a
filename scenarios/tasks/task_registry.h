#pragma once
/// @file
/// The tasks by name: a scenario's `task:` key picks one, and `golfdrive
/// run` and a sweep's variants run it through runTask; no caller compares
/// task names. Adding a task is adding an entry to task_registry.cpp (and
/// its name to config/scenario.cpp's reader, which reads its sections).

#include <string>
#include <vector>

#include "scenarios/tasks/task.h"

namespace golfdrive::scenarios {

struct RegisteredTask {
  std::string name;  ///< the scenario's `task:` value
  TaskFunction run;
};

/// Every task.
const std::vector<RegisteredTask>& registeredTasks();
/// The task registered as `name`; InputError naming the known ones otherwise.
const RegisteredTask& findTask(const std::string& name);
/// findTask(scenario.task).run(scenario, run).
void runTask(const Scenario& scenario, const TaskRun& run);

}  // namespace golfdrive::scenarios
