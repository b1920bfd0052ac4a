// golfdrive run [SCENARIO.yaml] --out DIR
#include <iostream>

#include "scenarios/cli/commands.h"
#include "scenarios/tasks/simulate_task.h"
#include "scenarios/tasks/flight_task.h"
#include "scenarios/tasks/noise_task.h"
#include "scenarios/config/scenario.h"
#include "scenarios/tasks/sweep_task.h"
#include "core/version.h"

namespace golfdrive::cli {

namespace {
void addRunCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "run", "run a scenario file (default: the embedded nominal scenario) and write its results");
  auto scenario_path = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>("results/nominal");
  auto resume = std::make_shared<bool>(false);
  cmd->add_option("scenario", *scenario_path, "scenario YAML file")->check(CLI::ExistingFile);
  cmd->add_option("--out", *out_dir, "output directory")->capture_default_str();
  cmd->add_flag("--resume", *resume, "task sweep: keep finished variants, continue unfinished optimisations");
  cmd->callback([scenario_path, out_dir, resume, &exit_code] {
    const scenarios::Scenario s = scenario_path->empty()
                                      ? scenarios::embeddedDefaultScenario()
                                      : scenarios::loadScenarioFile(*scenario_path);
    std::cout << "golfdrive " << versionString() << "  scenario " << s.source_name << "\n";
    if (!s.description.empty()) std::cout << "         " << s.description << "\n";
    if (s.task == "simulate") {
      scenarios::runDriveScenario(s, *out_dir);
    } else if (s.task == "optimize") {
      // The scenario's own options; `golfdrive optimize` adds --threads,
      // --resume and the other overrides.
      const auto out = scenarios::runOptimization(scenarios::optimizationSetup(s), s.optimize, *out_dir, false,
                                                  scenarios::consoleProgress());
      std::cout << "golfdrive run: " << out.evaluations << " evaluations, best cost " << out.cost
                << "; wrote " << *out_dir << "/results.json, history.csv, schedule.yaml\n";
    } else if (s.task == "sweep") {
      scenarios::SweepRunOptions options;  // golfdrive sweep adds --threads and --max-evals
      options.resume = *resume;
      options.progress = scenarios::consoleProgress();
      options.log = &std::cout;
      scenarios::runSweep(*s.sweep, *out_dir, options);
    } else if (s.task == "noise") {
      scenarios::NoiseRunOptions options;  // golfdrive noise adds --threads and --swings
      options.log = &std::cout;
      scenarios::runNoiseStudy(s, *out_dir, options);
    } else {
      scenarios::runFlightScenario(s, *out_dir);
    }
    exit_code = 0;
  });
}

}  // namespace

GOLFDRIVE_REGISTER_COMMAND(10, addRunCommand);

}  // namespace golfdrive::cli
