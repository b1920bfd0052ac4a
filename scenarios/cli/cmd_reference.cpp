// golfdrive reference [--dir tests/reference] [--update]: runs every
// reference scenario, compares it with its stored record and prints what
// changed; --update rewrites the records (deliberately).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/input_error.h"
#include "scenarios/cli/commands.h"
#include "scenarios/tasks/reference_task.h"
#include "scenarios/io/results_io.h"
#include "scenarios/config/scenario.h"

namespace golfdrive::cli {
namespace {

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(path + ": not a reference record (" + e.what() + ")");
  }
}

// Prints the differences beyond tolerance (all of them with --update);
// returns how many were beyond it.
int report(const std::string& name, const std::vector<scenarios::ReferenceDifference>& diffs,
           bool all_changes) {
  int beyond = 0;
  for (const auto& d : diffs) {
    const bool changed = !(d.expected == d.actual) && !(std::isnan(d.expected) && std::isnan(d.actual));
    if (!d.within) ++beyond;
    if (!d.within || (all_changes && changed))
      std::printf("  %-8s %-52s %14.6g -> %-14.6g (tolerance %g)\n", d.within ? "changed" : "BEYOND",
                  d.what.c_str(), d.expected, d.actual, d.tolerance);
  }
  std::printf("%s: %zu values, %d beyond tolerance\n", name.c_str(), diffs.size(), beyond);
  return beyond;
}

int runReferences(const std::string& dir, bool update) {
  int failures = 0;
  for (const std::string& path : scenarios::referenceScenarios(dir)) {
    const scenarios::Scenario s =
        scenarios::requireTask(scenarios::loadReferenceScenario(path), "simulate");
    scenarios::DriveSetup setup = s.drive;
    setup.outputs = {false, false, false, false};
    const scenarios::DriveResult r = scenarios::simulateDrive(setup, scenarios::prepareDrive(setup));
    const nlohmann::json actual = scenarios::referenceRecord(r);
    const std::string expected_path = scenarios::expectedPathFor(path);
    const nlohmann::json expected = readJson(expected_path);
    if (expected.is_null()) {
      std::printf("%s: no stored record (%s)\n", path.c_str(), expected_path.c_str());
      ++failures;
    } else {
      failures += report(path, scenarios::compareReference(expected, actual), update) > 0;
    }
    if (update) {
      scenarios::writeFileAtomically(expected_path, scenarios::jsonText(actual, 1) + "\n");
      std::printf("  wrote %s\n", expected_path.c_str());
    }
  }
  return update || failures == 0 ? 0 : 1;
}

void addReferenceCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("reference", "check (or --update) the reference swings");
  auto dir = std::make_shared<std::string>("tests/reference");
  auto update = std::make_shared<bool>(false);
  cmd->add_option("--dir", *dir, "folder of reference scenarios")->check(CLI::ExistingDirectory)
      ->capture_default_str();
  cmd->add_flag("--update", *update, "rewrite the stored records and print what changed");
  cmd->callback([dir, update, &exit_code] { exit_code = runReferences(*dir, *update); });
}

}  // namespace

GOLFDRIVE_REGISTER_COMMAND(50, addReferenceCommand);

}  // namespace golfdrive::cli
