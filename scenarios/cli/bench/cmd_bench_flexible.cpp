// golfdrive bench flexible: wall and CPU time of a 1.2 s golfer swing with
// the flexible club on one core, against the same swing with the rigid
// club: the step-size cost of the modal coordinates kept (five: two per
// bending plane and the twist; shaft/club_model.h). The best of
// --repeats runs is kept (wall time on a shared machine counts other jobs).
#include <algorithm>
#include <array>
#include <ctime>
#include <string>
#include <cstdio>
#include <fstream>
#include <memory>

#include "core/units.h"
#include "golfer/golfer.h"
#include "scenarios/cli/commands.h"
#include "shaft/shaft.h"

namespace golfdrive::cli {
namespace {

golfer::SwingResult bestOf(int repeats, const golfer::GolferParams& g, const shaft::ClubModel& club,
                           const golfer::AddressPose& pose, const golfer::SwingSettings& s) {
  golfer::SwingResult best;
  best.cpu_s = 1e9;
  for (int i = 0; i < repeats; ++i) {
    golfer::SwingResult r = golfer::simulateSwing(g, club, pose, golfer::ActivationSchedule{}, s);
    if (r.cpu_s < best.cpu_s) best = r;
  }
  return best;
}

// One flexible swing writing the modal coordinates and their quasi-static
// counterparts at every step (mm, mrad): where the shaft's deflection
// comes from (load or ringing).
void traceFlexible(const golfer::GolferParams& g, const shaft::FlexibleClub& club,
                   const golfer::AddressPose& pose, golfer::SwingSettings s, const std::string& path) {
  std::ofstream out(path);
  out << "time_s,dy_mm,thy_mrad,dz_mm,thz_mrad,phi_mrad,qs_dy_mm,qs_thy_mrad,qs_dz_mm,qs_thz_mrad,grip_accel_mps2,grip_angular_accel_radps2\n";
  const auto observer = [&](const golfer::GolferSystem& gs, const SimTK::State& st) {
    const shaft::ClubBodies& b = gs.club();
    gs.system().realize(st, SimTK::Stage::Acceleration);
    const SimTK::Vector& q = b.head.getQAsVector(st);
    const std::array<double, 4> qs = shaft::quasiStaticTipCoordinates(club, b, st);
    out << st.getTime();
    for (int i = 0; i < 5; ++i) out << ',' << 1e3 * q[i];
    for (double v : qs) out << ',' << 1e3 * v;
    out << ',' << b.grip.findStationAccelerationInGround(st, b.X_GripBody_LeadGrip.p()).norm() << ','
        << b.grip.getBodyAngularAcceleration(st).norm();
    out << '\n';
    return false;
  };
  const golfer::SwingResult r =
      golfer::simulateSwing(g, club, pose, golfer::ActivationSchedule{}, s, observer);
  std::printf("  trace: %d steps written to %s\n", r.steps, path.c_str());
}

struct BenchOptions {
  int repeats = 3;
  double accuracy = golfer::SwingSettings{}.accuracy;
  double bending_damping = -1.0, torsion_damping = -1.0;  // < 0: the club's default
  std::string trace;
};

void benchFlexible(const BenchOptions& o) {
  const golfer::GolferParams g;
  shaft::ClubDescription d;
  if (o.bending_damping >= 0) d.bending_damping_ratio = o.bending_damping;
  if (o.torsion_damping >= 0) d.torsion_damping_ratio = o.torsion_damping;
  const auto rigid = shaft::makeClubModel("rigid", d);
  const std::clock_t cpu0 = std::clock();
  const auto flexible = shaft::makeClubModel("flexible", d);
  const double build_ms = 1e3 * double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const golfer::AddressPose pose = golfer::solveAddress(g, *rigid, golfer::AddressOptions{});
  golfer::SwingSettings s;
  s.accuracy = o.accuracy;
  s.sample_interval_s = -1;  // no output: the integration alone
  std::printf("bench flexible: 1.2 s swing, reference schedule (Table 4.4), %s at %.0e, 1 thread, "
              "best of %d (address %s); damping ratio bending %.3f, torsion %.3f; flexible club "
              "built in %.1f ms CPU (once per club, outside the swing)\n",
              s.integrator.c_str(), o.accuracy, o.repeats, pose.status.c_str(),
              d.bending_damping_ratio, d.torsion_damping_ratio, build_ms);
  std::printf("  %-9s %6s %6s %7s %9s %8s %9s %10s %11s %9s\n", "club", "steps", "rejct", "evals",
              "wall_ms", "cpu_ms", "ms/step", "mean_dt_ms", "speed_mph", "loop_m");
  const golfer::SwingResult r = bestOf(o.repeats, g, *rigid, pose, s);
  const golfer::SwingResult f = bestOf(o.repeats, g, *flexible, pose, s);
  for (const auto* x : {&r, &f}) {
    const int steps = std::max(1, x->steps);
    std::printf("  %-9s %6d %6d %7d %9.1f %8.1f %9.3f %10.3f %11.2f %9.1e\n",
                x == &r ? "rigid" : "flexible", x->steps, x->rejected_steps, x->realizations,
                1e3 * x->wall_s, 1e3 * x->cpu_s, 1e3 * x->cpu_s / steps, 1e3 * s.duration_s / steps,
                units::mpsToMph(x->crossing.speed_mps), x->max_loop_error_m);
  }
  std::printf("  the modes kept cost %.2fx the steps and %.2fx the CPU time of the rigid club "
              "(target: flexible <= 300 ms)\n",
              double(f.steps) / std::max(1, r.steps), f.cpu_s / std::max(1e-9, r.cpu_s));
  if (!o.trace.empty())
    traceFlexible(g, dynamic_cast<const shaft::FlexibleClub&>(*flexible), pose, s, o.trace);
}

void addFlexibleBench(CLI::App& bench, int& exit_code) {
  auto* cmd = bench.add_subcommand("flexible", "1.2 s flexible-club swing against the rigid club");
  auto o = std::make_shared<BenchOptions>();
  cmd->add_option("--repeats", o->repeats, "runs per club (best is reported)")
      ->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_option("--accuracy", o->accuracy, "integrator accuracy")
      ->check(CLI::Range(1e-10, 1e-1))->capture_default_str();
  cmd->add_option("--bending-damping", o->bending_damping, "bending damping ratio (default: the club's)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--torsion-damping", o->torsion_damping, "torsion damping ratio (default: the club's)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--trace", o->trace, "CSV of the modal coordinates and their quasi-static values per step");
  cmd->callback([o, &exit_code] {
    benchFlexible(*o);
    exit_code = 0;
  });
}

}  // namespace

GOLFDRIVE_REGISTER_BENCH(35, addFlexibleBench);

}  // namespace golfdrive::cli
