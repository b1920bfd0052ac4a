// golfdrive bench shaft: the flexible club's cost. (1) Shaft and head alone
// on a prescribed swing-like grip motion (prescribed-grip mode: 0.2 s pause
// then a 1.0 s record holding a 0.3 s downswing), rigid against flexible,
// per integrator accuracy: wall time and steps, i.e. the step-size cost of
// the modes kept. (2) The golfer's 1.2 s reference swing with the flexible
// club in place of the rigid one (by model name only). One thread, best of
// --repeats.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>

#include "core/units.h"
#include "golfer/golfer.h"
#include "scenarios/cli/commands.h"
#include "scenarios/tasks/shaft_task.h"
#include "shaft/shaft.h"

namespace golfdrive::cli {
namespace {

void benchShaft(int repeats, bool golfer_swing) {
  const shaft::ClubDescription d;
  // 0.3 s downswing, held to 1.0 s (the spline holds the last sample).
  shaft::GripMotion m = scenarios::syntheticDownswing(0.3, 1.0, 0.8, 1.1);
  m.time_s.push_back(1.0);
  m.p_GK.push_back(m.p_GK.back());
  m.yxz_rad.push_back(m.yxz_rad.back());
  std::printf("bench shaft: prescribed grip, default club, 0.2 s pause + 1.0 s, 1 thread, best of %d\n", repeats);
  std::printf("  %-9s %9s %7s %9s %9s %12s %12s\n", "model", "accuracy", "steps", "wall_ms", "cpu_ms",
              "lead_imp_mm", "droop_imp_mm");
  for (const char* model : {"rigid", "flexible"})
    for (double acc : {1e-4, 1e-5, 1e-6}) {
      shaft::PrescribedGripOptions o;
      o.pause_s = 0.2;
      o.accuracy = acc;
      o.sample_interval_s = 1e-3;
      // Wall and process CPU time (one thread: CPU time excludes other
      // people's jobs on a shared machine); the best of the repeats.
      double best = 1e9, best_cpu = 1e9;
      shaft::PrescribedGripResult r;
      for (int i = 0; i < repeats; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        r = shaft::simulatePrescribedGrip(d, model, m, o);
        best_cpu = std::min(best_cpu, double(std::clock() - c0) / CLOCKS_PER_SEC);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      // Impact at t = 0.3 s: sample index (0.3 + pause) / 1 ms.
      const size_t k = static_cast<size_t>(std::lround((0.3 + o.pause_s) / o.sample_interval_s));
      std::printf("  %-9s %9.0e %7d %9.1f %9.1f %12.2f %12.2f\n", model, acc, r.steps, 1e3 * best, 1e3 * best_cpu,
                  units::mToMm(r.deflection[k].lead_m), units::mToMm(r.deflection[k].toe_down_m));
    }
  if (!golfer_swing) return;
  const golfer::GolferParams g;
  const golfer::ActivationSchedule schedule;
  for (const char* model : {"rigid", "flexible"}) {
    const auto club = shaft::makeClubModel(model, d);
    const golfer::AddressPose pose = golfer::solveAddress(g, *club, golfer::AddressOptions{});
    golfer::SwingSettings s;
    s.sample_interval_s = -1;
    golfer::SwingResult best;
    best.wall_s = 1e9;
    for (int i = 0; i < repeats; ++i) {
      golfer::SwingResult r = golfer::simulateSwing(g, *club, pose, schedule, s);
      if (r.wall_s < best.wall_s) best = r;
    }
    std::printf("  golfer swing 1.2 s, %-8s club: %d steps, %.1f ms wall, %.1f ms cpu, clubhead %.2f mph\n", model,
                best.steps, 1e3 * best.wall_s, 1e3 * best.cpu_s, units::mpsToMph(best.crossing.speed_mps));
  }
}

void addShaftBench(CLI::App& bench, int& exit_code) {
  auto* cmd = bench.add_subcommand("shaft", "flexible shaft: prescribed-grip swing and golfer swing cost");
  auto repeats = std::make_shared<int>(3);
  auto golfer_swing = std::make_shared<bool>(true);
  cmd->add_option("--repeats", *repeats, "runs per case (best is reported)")
      ->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_flag("!--no-golfer", *golfer_swing, "skip the golfer swing");
  cmd->callback([repeats, golfer_swing, &exit_code] {
    benchShaft(*repeats, *golfer_swing);
    exit_code = 0;
  });
}

}  // namespace

GOLFDRIVE_REGISTER_BENCH(35, addShaftBench);

}  // namespace golfdrive::cli
