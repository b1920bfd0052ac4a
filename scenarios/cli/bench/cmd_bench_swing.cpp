// golfdrive bench swing: wall time of a 1.2 s swing with the rigid club on
// one core (wall and CPU time: on a shared machine the wall figure counts
// other people's jobs; the best of --repeats runs is kept), and the convergence of the clubhead speed at the ball plane
// with the integrator accuracy (reference: accuracy 1e-8).
#include <algorithm>
#include <cstdio>

#include "core/units.h"
#include "golfer/golfer.h"
#include "scenarios/cli/commands.h"
#include "shaft/shaft.h"

namespace golfdrive::cli {
namespace {

void benchSwing(int repeats, const std::string& integrator) {
  const golfer::GolferParams g;
  const shaft::RigidClub club{shaft::ClubDescription{}};
  const golfer::AddressPose pose = golfer::solveAddress(g, club, golfer::AddressOptions{});
  std::printf("bench swing: address %s in %d iterations, %.3f s; reference schedule (Table 4.4), "
              "%s, 1 thread, best of %d\n",
              pose.status.c_str(), pose.iterations, pose.solve_time_s, integrator.c_str(), repeats);
  const golfer::ActivationSchedule schedule;
  const auto run = [&](double accuracy) {
    golfer::SwingSettings s;
    s.integrator = integrator;
    s.accuracy = accuracy;
    s.sample_interval_s = -1;  // no output: the integration alone
    golfer::SwingResult best;
    best.cpu_s = 1e9;
    for (int i = 0; i < repeats; ++i) {
      golfer::SwingResult r = golfer::simulateSwing(g, club, pose, schedule, s);
      if (r.cpu_s < best.cpu_s) best = r;
    }
    return best;
  };
  const golfer::SwingResult ref = run(1e-8);
  const double ref_mph = units::mpsToMph(ref.crossing.speed_mps);
  std::printf("  reference 1e-8: %d steps, clubhead at ball plane %.4f mph, t = %.5f s\n",
              ref.steps, ref_mph, ref.crossing.time_s);
  std::printf("  %9s %6s %6s %6s %9s %8s %8s %12s %10s %10s %9s\n", "accuracy", "steps", "rejct",
              "evals", "wall_ms", "cpu_ms", "us/eval", "speed_mph", "err_mph", "loop_m",
              "energy");
  for (double acc : {1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 1e-6}) {
    const golfer::SwingResult r = run(acc);
    const double mph = units::mpsToMph(r.crossing.speed_mps);
    std::printf("  %9.0e %6d %6d %6d %9.1f %8.1f %8.1f %12.4f %10.4f %10.1e %9.1e\n", acc,
                r.steps, r.rejected_steps, r.realizations, 1e3 * r.wall_s, 1e3 * r.cpu_s,
                1e6 * r.cpu_s / std::max(1, r.realizations), mph, mph - ref_mph,
                r.max_loop_error_m, r.powerBalanceError());
  }
}

void addSwingBench(CLI::App& bench, int& exit_code) {
  auto* cmd = bench.add_subcommand("swing", "1.2 s rigid-club swing: wall time and convergence");
  auto repeats = std::make_shared<int>(3);
  auto integrator = std::make_shared<std::string>("rk_merson");
  cmd->add_option("--repeats", *repeats, "runs per accuracy (best is reported)")
      ->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_option("--integrator", *integrator, "integrator")
      ->check(CLI::IsMember(golfer::integratorNames()))->capture_default_str();
  cmd->callback([repeats, integrator, &exit_code] {
    benchSwing(*repeats, *integrator);
    exit_code = 0;
  });
}

}  // namespace

GOLFDRIVE_REGISTER_BENCH(30, addSwingBench);

}  // namespace golfdrive::cli
