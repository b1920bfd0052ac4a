// golfdrive bench drive [SCENARIO.yaml]: the whole `golfdrive run` of a
// simulate scenario (default: the embedded nominal drive) on one core, and
// its parts -- the address solve, the drive alone (swing, impact event,
// impact, flight), and the run with every output file (replay, plots).
// CPU time is reported beside wall time: on a shared machine wall time
// counts other people's jobs. The best of --repeats runs is kept.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "scenarios/cli/commands.h"
#include "scenarios/tasks/simulate_task.h"
#include "scenarios/config/scenario.h"

namespace golfdrive::cli {
namespace {

struct Timing {
  double wall_s = 1e9, cpu_s = 1e9;
};

template <typename F>
void timeBest(Timing& t, F&& f) {
  const auto w0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  f();
  t.cpu_s = std::min(t.cpu_s, double(std::clock() - c0) / CLOCKS_PER_SEC);
  t.wall_s = std::min(t.wall_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
}

void benchDrive(const std::string& path, int repeats) {
  const scenarios::Scenario s = scenarios::requireTask(
      path.empty() ? scenarios::embeddedDefaultScenario() : scenarios::loadScenarioFile(path), "simulate");
  Timing address, drive, run;
  scenarios::DriveResult last;
  const std::string out = (std::filesystem::temp_directory_path() / "golfdrive_bench_drive").string();
  for (int i = 0; i < repeats; ++i) {
    scenarios::DriveAtAddress rig;
    timeBest(address, [&] { rig = scenarios::prepareDrive(s.drive); });
    timeBest(drive, [&] { last = scenarios::simulateDrive(s.drive, rig); });
    std::ostringstream quiet;
    std::streambuf* old = std::cout.rdbuf(quiet.rdbuf());
    timeBest(run, [&] { scenarios::runDriveScenario(s, out); });
    std::cout.rdbuf(old);
  }
  std::printf("bench drive: %s, best of %d, 1 thread\n", s.source_name.c_str(), repeats);
  std::printf("  %-44s %9s %9s\n", "part", "wall_ms", "cpu_ms");
  std::printf("  %-44s %9.1f %9.1f\n", "address pose (Ipopt)", 1e3 * address.wall_s, 1e3 * address.cpu_s);
  std::printf("  %-44s %9.1f %9.1f\n", "drive: swing + impact event + impact + flight", 1e3 * drive.wall_s,
              1e3 * drive.cpu_s);
  std::printf("  %-44s %9.1f %9.1f\n", "golfdrive run (all files, replay, plots)", 1e3 * run.wall_s,
              1e3 * run.cpu_s);
  std::printf("  swing: %d steps (%d rejected), strike %s at %.4f s, %.3f s simulated; target: run <= 1 s\n",
              last.swing.steps, last.swing.rejected_steps,
              last.impact_found ? (last.strike_on_face ? "on the face" : "off the face") : "none",
              last.impact_time_s, last.simulated_time_s);
  std::filesystem::remove_all(out);
}

void addDriveBench(CLI::App& bench, int& exit_code) {
  auto* cmd = bench.add_subcommand("drive", "a whole simulate run and its parts, one core");
  auto path = std::make_shared<std::string>();
  auto repeats = std::make_shared<int>(3);
  cmd->add_option("scenario", *path, "simulate scenario (default: the embedded nominal drive)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--repeats", *repeats, "runs (the best is reported)")->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->callback([path, repeats, &exit_code] {
    benchDrive(*path, *repeats);
    exit_code = 0;
  });
}

}  // namespace

GOLFDRIVE_REGISTER_BENCH(35, addDriveBench);

}  // namespace golfdrive::cli
