// golfdrive bench feasibility: the cost of the swing feasibility monitor
// (thesis Sec. 3.5.3) that the optimiser runs after every integrator step:
// microseconds per observe() timed inside a reference swing, the same call
// repeated on one state (cache-warm), and the swing's CPU time with and
// without the monitor (best of --repeats; process CPU time, so other jobs on
// a shared machine count less than in wall time).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include <Simbody.h>

#include "golfer/golfer.h"
#include "scenarios/cli/commands.h"
#include "shaft/shaft.h"

namespace golfdrive::cli {
namespace {

using Clock = std::chrono::steady_clock;

golfer::BallWindow windowOf(const golfer::AddressPose& p) {
  golfer::BallWindow w;
  w.p_GFaceAtAddress_m = p.p_GFaceCentre_m;
  w.ball_centre_height_m = p.p_GBallCentre_m.y;
  return w;
}

void benchFeasibility(int repeats) {
  const golfer::GolferParams g;
  const shaft::RigidClub club{shaft::ClubDescription{}};
  const golfer::AddressPose pose = golfer::solveAddress(g, club, golfer::AddressOptions{});
  const golfer::ActivationSchedule schedule;
  const double downswing_s =
      std::min({schedule.pelvis_bs_off_s, schedule.torso_bs_off_s, schedule.shoulder_ds_on_s});
  golfer::SwingSettings s;
  s.sample_interval_s = -1;  // the integration alone
  std::printf("bench feasibility: reference schedule (Table 4.4), rk_merson 1e-4, 1 thread, best "
              "of %d\n", repeats);

  double bare_cpu = 1e9, monitored_cpu = 1e9, in_swing_us = 1e9, worst_us = 0;
  int observed = 0, pairs = 0;
  for (int i = 0; i < repeats; ++i) {
    bare_cpu = std::min(bare_cpu, golfer::simulateSwing(g, club, pose, schedule, s).cpu_s);
    std::unique_ptr<golfer::FeasibilityMonitor> m;
    double total_s = 0, worst_s = 0;
    const golfer::SwingResult r = golfer::simulateSwing(
        g, club, pose, schedule, s, [&](const golfer::GolferSystem& sys, const SimTK::State& st) {
          if (!m) m = std::make_unique<golfer::FeasibilityMonitor>(sys, windowOf(pose), downswing_s);
          const auto t0 = Clock::now();
          m->observe(sys, st);
          const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
          total_s += dt;
          worst_s = std::max(worst_s, dt);
          return false;
        });
    monitored_cpu = std::min(monitored_cpu, r.cpu_s);
    observed = m->report().steps_observed;
    pairs = int(m->pairNames().size());
    in_swing_us = std::min(in_swing_us, 1e6 * total_s / std::max(1, observed));
    worst_us = std::max(worst_us, 1e6 * worst_s);
  }
  std::printf("  in the swing: %d observe() calls, %d segment pairs, %.2f us per call "
              "(slowest %.1f us)\n", observed, pairs, in_swing_us, worst_us);

  golfer::GolferSystem sys(g, club, pose, schedule, s);
  sys.system().realize(sys.state(), SimTK::Stage::Velocity);
  golfer::FeasibilityMonitor m(sys, windowOf(pose), 0.0);
  constexpr int kCalls = 200000;
  const auto t0 = Clock::now();
  for (int i = 0; i < kCalls; ++i) m.observe(sys, sys.state());
  const double warm_us = 1e6 * std::chrono::duration<double>(Clock::now() - t0).count() / kCalls;
  std::printf("  one state, %d calls: %.2f us per call\n", kCalls, warm_us);
  std::printf("  swing CPU: %.1f ms bare, %.1f ms monitored (%+.1f %%)\n", 1e3 * bare_cpu,
              1e3 * monitored_cpu, 100.0 * (monitored_cpu - bare_cpu) / bare_cpu);
}

void addFeasibilityBench(CLI::App& bench, int& exit_code) {
  auto* cmd = bench.add_subcommand("feasibility",
                                   "swing feasibility monitor: cost per integrator step");
  auto repeats = std::make_shared<int>(5);
  cmd->add_option("--repeats", *repeats, "swings per measurement (best is reported)")
      ->check(CLI::Range(1, 100))->capture_default_str();
  cmd->callback([repeats, &exit_code] {
    benchFeasibility(*repeats);
    exit_code = 0;
  });
}

}  // namespace

GOLFDRIVE_REGISTER_BENCH(32, addFeasibilityBench);

}  // namespace golfdrive::cli
