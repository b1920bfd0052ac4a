// golfdrive bench flexible: wall and CPU time of a 1.2 s golfer swing with
// the flexible club on one core, against the same swing with the rigid
// club: the step-size cost of the modal coordinates kept (five: two per
// bending plane and the twist; shaft/club_model.h). The best of
// --repeats runs is kept (wall time on a shared machine counts other jobs).
// Default: the golfer module's golfer, club, address and Table 4.4
// schedule; --scenario swings a simulate scenario's instead (its club
// description built both ways, whatever its model).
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
#include "scenarios/config/scenario.h"
#include "scenarios/drive/drive.h"
#include "shaft/shaft.h"

namespace golfdrive::cli {
namespace {

// What is swung: the golfer, the club's description, where the ball is
// teed and the schedule.
struct BenchSwing {
  golfer::GolferParams golfer;
  shaft::ClubDescription club;
  golfer::AddressOptions address;
  golfer::ActivationSchedule schedule;
  std::string name = "reference schedule (Table 4.4), default golfer and club";
};

BenchSwing benchSwingOf(const std::string& scenario_path) {
  BenchSwing b;
  if (scenario_path.empty()) return b;
  const scenarios::Scenario s = scenarios::requireTask(scenarios::loadScenarioFile(scenario_path), "simulate");
  b.golfer = s.drive.golfer;
  b.club = s.drive.club;
  b.address = s.drive.address;
  b.address.tee_height_m = s.drive.tee.ballBottomHeight_m();
  b.address.ball_radius_m = s.drive.flight.ball.radius_m();
  b.schedule = s.drive.schedule;
  b.name = "scenario " + scenario_path;
  return b;
}

golfer::SwingResult bestOf(int repeats, const BenchSwing& b, const shaft::ClubModel& club,
                           const golfer::AddressPose& pose, const golfer::SwingSettings& s) {
  golfer::SwingResult best;
  best.cpu_s = 1e9;
  for (int i = 0; i < repeats; ++i) {
    golfer::SwingResult r = golfer::simulateSwing(b.golfer, club, pose, b.schedule, s);
    if (r.cpu_s < best.cpu_s) best = r;
  }
  return best;
}

// One flexible swing writing the modal coordinates and their quasi-static
// counterparts at every step (mm, mrad): where the shaft's deflection
// comes from (load or ringing).
void traceFlexible(const BenchSwing& b_swing, const shaft::FlexibleClub& club,
                   const golfer::AddressPose& pose, golfer::SwingSettings s, const std::string& path) {
  std::ofstream out(path);
  out << "time_s,dy_mm,thy_mrad,dz_mm,thz_mrad,phi_mrad,qs_dy_mm,qs_thy_mrad,qs_dz_mm,qs_thz_mrad,grip_accel_mps2,grip_angular_accel_radps2\n";
  const auto observer = [&](const golfer::GolferSystem& gs, const SimTK::State& st) {
    const shaft::ClubBodies& b = gs.club();
    gs.system().realize(st, SimTK::Stage::Acceleration);
    const std::array<double, 5> q = shaft::modalCoordinates(b, st);
    const std::array<double, 4> qs = shaft::quasiStaticTipCoordinates(club, b, st);
    out << st.getTime();
    for (double v : q) out << ',' << 1e3 * v;
    for (double v : qs) out << ',' << 1e3 * v;
    out << ',' << b.grip.findStationAccelerationInGround(st, b.X_GripBody_LeadGrip.p()).norm() << ','
        << b.grip.getBodyAngularAcceleration(st).norm();
    out << '\n';
    return false;
  };
  const golfer::SwingResult r =
      golfer::simulateSwing(b_swing.golfer, club, pose, b_swing.schedule, s, observer);
  std::printf("  trace: %d steps written to %s\n", r.steps, path.c_str());
}

// The same swing with the rigid club: the grip's acceleration and angular
// acceleration at every step (what the shaft would be driven by without
// its feedback on the hands).
void traceRigid(const BenchSwing& b_swing, const shaft::ClubModel& club, const golfer::AddressPose& pose,
                golfer::SwingSettings s, const std::string& path) {
  std::ofstream out(path);
  out << "time_s,grip_accel_mps2,grip_angular_accel_radps2,hands_force_N,hands_moment_Nm,"
         "hands_moment_x_InK_Nm,hands_moment_y_InK_Nm,hands_moment_z_InK_Nm\n";
  const auto observer = [&](const golfer::GolferSystem& gs, const SimTK::State& st) {
    const shaft::ClubBodies& b = gs.club();
    gs.system().realize(st, SimTK::Stage::Acceleration);
    const SimTK::Vec3 alpha = b.grip.getBodyAngularAcceleration(st);
    const SimTK::Vec3 w = b.grip.getBodyAngularVelocity(st);
    // Newton-Euler of the rigid club: the hands' total force, and moment
    // about the lead grip point, = the club's rate of momentum less gravity.
    const SimTK::MassProperties mp = b.grip.getBodyMassProperties(st);
    const SimTK::Rotation R_GK = b.grip.getBodyRotation(st);
    const SimTK::Vec3 p_Cm = b.grip.findStationLocationInGround(st, mp.getMassCenter());
    const SimTK::Vec3 a_Cm = b.grip.findStationAccelerationInGround(st, mp.getMassCenter());
    const SimTK::Vec3 p_Grip = b.grip.findStationLocationInGround(st, b.X_GripBody_LeadGrip.p());
    const SimTK::Vec3 F = mp.getMass() * (a_Cm - SimTK::Vec3(0, -9.81, 0));  // the golfer's gravity (system.cpp)
    const SimTK::Mat33 I_G = R_GK * mp.calcCentralInertia().toMat33() * ~R_GK;
    const SimTK::Vec3 M = I_G * alpha + SimTK::cross(w, I_G * w) + SimTK::cross(p_Cm - p_Grip, F);
    const SimTK::Vec3 M_K = ~R_GK * M;
    out << st.getTime() << ',' << b.grip.findStationAccelerationInGround(st, b.X_GripBody_LeadGrip.p()).norm()
        << ',' << alpha.norm() << ',' << F.norm() << ',' << M.norm() << ',' << M_K[0] << ',' << M_K[1] << ','
        << M_K[2] << '\n';
    return false;
  };
  golfer::simulateSwing(b_swing.golfer, club, pose, b_swing.schedule, s, observer);
}

struct BenchOptions {
  int repeats = 3;
  double accuracy = golfer::SwingSettings{}.accuracy;
  double bending_damping = -1.0, torsion_damping = -1.0;  // < 0: the club's default
  std::string trace;
  std::string scenario;
};

void benchFlexible(const BenchOptions& o) {
  const BenchSwing b = benchSwingOf(o.scenario);
  shaft::ClubDescription d = b.club;
  if (o.bending_damping >= 0) d.bending_damping_ratio = o.bending_damping;
  if (o.torsion_damping >= 0) d.torsion_damping_ratio = o.torsion_damping;
  const auto rigid = shaft::makeClubModel("rigid", d);
  const std::clock_t cpu0 = std::clock();
  const auto flexible = shaft::makeClubModel("flexible", d);
  const double build_ms = 1e3 * double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const golfer::AddressPose pose = golfer::solveAddress(b.golfer, *rigid, b.address);
  golfer::SwingSettings s;
  s.accuracy = o.accuracy;
  s.sample_interval_s = -1;  // no output: the integration alone
  std::printf("bench flexible: 1.2 s swing, %s, %s at %.0e, 1 thread, "
              "best of %d (address %s); damping ratio bending %.3f, torsion %.3f; flexible club "
              "built in %.1f ms CPU (once per club, outside the swing)\n",
              b.name.c_str(), s.integrator.c_str(), o.accuracy, o.repeats, pose.status.c_str(),
              d.bending_damping_ratio, d.torsion_damping_ratio, build_ms);
  std::printf("  %-9s %6s %6s %7s %9s %8s %9s %10s %11s %9s %9s\n", "club", "steps", "rejct", "evals",
              "wall_ms", "cpu_ms", "ms/step", "mean_dt_ms", "speed_mph", "loop_m", "balance");
  const golfer::SwingResult r = bestOf(o.repeats, b, *rigid, pose, s);
  const golfer::SwingResult f = bestOf(o.repeats, b, *flexible, pose, s);
  for (const auto* x : {&r, &f}) {
    const int steps = std::max(1, x->steps);
    std::printf("  %-9s %6d %6d %7d %9.1f %8.1f %9.3f %10.3f %11.2f %9.1e %9.1e\n",
                x == &r ? "rigid" : "flexible", x->steps, x->rejected_steps, x->realizations,
                1e3 * x->wall_s, 1e3 * x->cpu_s, 1e3 * x->cpu_s / steps, 1e3 * s.duration_s / steps,
                units::mpsToMph(x->crossing.speed_mps), x->max_loop_error_m, x->powerBalanceError());
  }
  std::printf("  the modes kept cost %.2fx the steps and %.2fx the CPU time of the rigid club "
              "(target: flexible <= 1.5x the rigid club's CPU)\n",
              double(f.steps) / std::max(1, r.steps), f.cpu_s / std::max(1e-9, r.cpu_s));
  if (!o.trace.empty())
  {
    traceFlexible(b, dynamic_cast<const shaft::FlexibleClub&>(*flexible), pose, s, o.trace);
    traceRigid(b, *rigid, pose, s, o.trace + ".rigid.csv");
  }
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
  cmd->add_option("--scenario", o->scenario, "swing this simulate scenario's golfer, club, tee and schedule")
      ->check(CLI::ExistingFile);
  cmd->add_option("--trace", o->trace, "CSV of the modal coordinates and their quasi-static values per step");
  cmd->callback([o, &exit_code] {
    benchFlexible(*o);
    exit_code = 0;
  });
}

}  // namespace

GOLFDRIVE_REGISTER_BENCH(35, addFlexibleBench);

}  // namespace golfdrive::cli
