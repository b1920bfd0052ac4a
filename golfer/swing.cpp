// The swing: integrate the golfer from address under a schedule and record
// joint angles and rates, generator torques, grip and clubhead kinematics,
// loop error, energies and work. The pelvis slider is locked until its
// downswing MFG starts (Sec. 3.1.3) and unlocked at rest: no impulse.
//
// The integrator takes its own steps (returning after each) and interpolates
// to the output times, so the output rate does not change the step count.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cmath>
#include <functional>
#include <map>

#include "core/input_error.h"
#include "core/units.h"
#include "golfer/system_impl.h"

namespace golfdrive::golfer {
namespace {

using SimTK::Vec3;

using IntegratorFactory = std::function<std::unique_ptr<SimTK::Integrator>(const SimTK::System&)>;

const std::map<std::string, IntegratorFactory>& integrators() {
  static const std::map<std::string, IntegratorFactory> m{
      {"rk_merson", [](const SimTK::System& s) { return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(s); }},
      {"rk_feldberg", [](const SimTK::System& s) { return std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(s); }},
      {"rk3", [](const SimTK::System& s) { return std::make_unique<SimTK::RungeKutta3Integrator>(s); }},
      {"cpodes", [](const SimTK::System& s) { return std::make_unique<SimTK::CPodesIntegrator>(s); }},
  };
  return m;
}

std::vector<std::string> columnNames(const GolferSystem::Impl& g) {
  std::vector<std::string> c{"time_s"};
  for (const auto& j : jointTable()) c.push_back(std::string(j.name) + "_" + j.unit);
  for (const auto& j : jointTable())
    c.push_back(std::string(j.name) + (std::string(j.unit) == "m" ? "_mps" : "_radps"));
  for (const auto& j : jointTable())
    c.push_back(std::string(j.name) + (std::string(j.unit) == "m" ? "_mfg_N" : "_mtg_Nm"));
  for (const auto& j : jointTable())
    c.push_back(std::string(j.name) + (std::string(j.unit) == "m" ? "_spring_damper_N" : "_passive_Nm"));
  for (const char* p : {"grip", "face"}) {
    for (const char* a : {"x", "y", "z"}) c.push_back(std::string(p) + "_" + a + "_m");
    for (const char* a : {"x", "y", "z"}) c.push_back(std::string(p) + "_v" + a + "_mps");
  }
  for (const char* n : {"clubhead_speed_mps", "loop_error_m", "kinetic_energy_J",
                        "potential_energy_J", "active_work_J", "passive_work_J"})
    c.push_back(n);
  for (const char* n : {"pelvis_rotation_global_rad", "thorax_rotation_global_rad", "x_factor_rad"})
    c.push_back(n);
  for (const ExtensionCoord& e : g.ext_coords) c.push_back(e.column);
  return c;
}

// Rotation about Ground +Y of a horizontal direction, from +X: + toward
// the target for a golfer facing +Z (a turn about +Y takes +X to -Z).
double angleAboutGroundY(const Vec3& v) { return std::atan2(-v[2], v[0]); }

// The segment angles motion capture measures (thesis Fig. 4.8: about the
// global Y axis): the pelvis's lead-hip direction (its frame's +x) and the
// shoulder line (trail to lead shoulder centre: the acromion markers' line,
// the acromia lying on it 40 mm further out, skeleton.cpp; with the
// shoulder_girdle extension it moves with the girdles), each projected on
// the ground plane; the X-factor is their difference, in (-pi, pi]. Kept
// continuous through the swing: the pelvis angle is taken within pi of its
// joint coordinate (it turns on a pin about +Y, so the two agree), the
// thorax as the pelvis angle plus the X-factor.
struct SegmentAngles {
  double pelvis_rad, thorax_rad, x_factor_rad;
};
SegmentAngles segmentAngles(const GolferSystem::Impl& g, const SimTK::State& s) {
  const double kTurn = 2.0 * SimTK::Pi;
  const double pelvis_q = g.bodies[kPelvis].getOneQ(s, 0);
  const double pelvis = angleAboutGroundY(g.bodies[kPelvis].getBodyRotation(s).x().asVec3());
  const double thorax = angleAboutGroundY(g.bodies[kLeadUpperArm].getBodyOriginLocation(s) -
                                          g.bodies[kTrailUpperArm].getBodyOriginLocation(s));
  SegmentAngles a;
  a.pelvis_rad = pelvis_q + std::remainder(pelvis - pelvis_q, kTurn);
  a.x_factor_rad = std::remainder(thorax - a.pelvis_rad, kTurn);
  a.thorax_rad = a.pelvis_rad + a.x_factor_rad;
  return a;
}

std::vector<double> row(GolferSystem::Impl& g, const SimTK::State& s) {
  g.system.realize(s, SimTK::Stage::Velocity);
  const auto q = g.q(s), u = g.u(s);
  GeneratorOutput out;
  addOutputs(g.muscles, g.schedule, g.gens, s.getTime(), q, u, out);
  std::vector<double> r{s.getTime()};
  r.insert(r.end(), q.begin(), q.end());
  r.insert(r.end(), u.begin(), u.end());
  r.insert(r.end(), out.active.begin(), out.active.end());
  r.insert(r.end(), out.passive.begin(), out.passive.end());
  for (const Vec3& v : {g.gripPointInGround(s), g.gripVelocityInGround(s), g.faceCentreInGround(s), g.faceVelocityInGround(s)})
    r.insert(r.end(), {v[0], v[1], v[2]});
  r.push_back(g.faceVelocityInGround(s).norm());
  r.push_back(g.loopError(s));
  r.push_back(g.system.calcKineticEnergy(s));
  r.push_back(g.system.calcPotentialEnergy(s));
  r.push_back(g.activeWork(s));
  r.push_back(g.passiveWork(s));
  const SegmentAngles a = segmentAngles(g, s);
  r.insert(r.end(), {a.pelvis_rad, a.thorax_rad, a.x_factor_rad});
  const std::vector<double> ext = extensionValues(g, s);
  r.insert(r.end(), ext.begin(), ext.end());
  return r;
}

// Tracks the top of the backswing and the downswing crossing of the address
// face-centre X plane between internal steps; a cubic Hermite through the
// two step states places the crossing and gives its velocity.
struct CrossingTracker {
  Vec3 p_address;
  double downswing_start_s = 0;
  bool armed = false;
  double top_height = -1e9;
  double prev_t = 0;
  Vec3 prev_p, prev_v;
  bool have_prev = false;

  void onStep(double t, const Vec3& p, const Vec3& v, SwingResult& r, double pelvis_x) {
    if (r.crossing.found) return;
    if (p[1] > top_height && !armed) {
      top_height = p[1];
      r.top_of_backswing_s = t;
      r.pelvis_x_at_top_m = pelvis_x;
    }
    // Armed in the downswing (from the first downswing generator on) once
    // the head is back and low: below the address face centre + 0.6 m.
    if (t >= downswing_start_s && p[0] < p_address[0] - 0.05 && p[1] < p_address[1] + 0.6)
      armed = true;
    if (armed && have_prev && prev_p[0] < p_address[0] && p[0] >= p_address[0]) {
      const double h = t - prev_t;
      const auto hermite = [&](double tau, int k, bool deriv) {
        const double t2 = tau * tau, t3 = t2 * tau;
        if (!deriv)
          return (2 * t3 - 3 * t2 + 1) * prev_p[k] + (t3 - 2 * t2 + tau) * h * prev_v[k] +
                 (-2 * t3 + 3 * t2) * p[k] + (t3 - t2) * h * v[k];
        return ((6 * t2 - 6 * tau) * prev_p[k] + (3 * t2 - 4 * tau + 1) * h * prev_v[k] +
                (-6 * t2 + 6 * tau) * p[k] + (3 * t2 - 2 * tau) * h * v[k]) / h;
      };
      double lo = 0, hi = 1;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (hermite(mid, 0, false) < p_address[0] ? lo : hi) = mid;
      }
      const double tau = 0.5 * (lo + hi);
      const Vec3 vel(hermite(tau, 0, true), hermite(tau, 1, true), hermite(tau, 2, true));
      r.crossing = {true, prev_t + tau * h, vel.norm(), hermite(tau, 1, false) - p_address[1],
                    hermite(tau, 2, false) - p_address[2]};
      r.pelvis_x_at_crossing_m = pelvis_x;
    }
    prev_t = t;
    prev_p = p;
    prev_v = v;
    have_prev = true;
  }
};

// Every time a generator switches on or off, sorted.
std::vector<double> switchTimes(const std::vector<Generator>& gens, const ActivationSchedule& s) {
  std::vector<double> t{s.pelvis_mfg_on_s, s.pelvis_mfg_off_s};
  for (const Generator& g : gens) t.insert(t.end(), {g.bs_on, g.bs_off, g.ds_on, g.ds_off});
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

double nextSwitch(const std::vector<double>& switches, double t, double t_end) {
  for (double s : switches)
    if (s > t + 1e-12) return std::min(s, t_end);
  return t_end;
}

// The integrator has localised one or more events: let the system call
// their handlers (events.cpp) on the advanced state, then restart the
// integrator from whatever they changed. True: a handler ended the swing.
bool handleTriggeredEvents(GolferSystem::Impl& g, SimTK::Integrator& integ) {
  SimTK::HandleEventsOptions options(integ.getAccuracyInUse());
  SimTK::HandleEventsResults results;
  g.system.handleEvents(integ.updAdvancedState(), SimTK::Event::Cause::Triggered,
                        integ.getTriggeredEvents(), options, results);
  if (results.getExitStatus() == SimTK::HandleEventsResults::Failed)
    throw std::runtime_error("swing event handling failed: " + results.getMessage());
  const bool terminate = results.getExitStatus() == SimTK::HandleEventsResults::ShouldTerminate;
  integ.reinitialize(results.getLowestModifiedStage(), terminate);
  return terminate;
}

}  // namespace

std::vector<std::string> integratorNames() {
  std::vector<std::string> n;
  for (const auto& [k, v] : integrators()) n.push_back(k);
  return n;
}

double SwingResult::powerBalanceError() const {
  const double lhs = energy_end_J - energy_start_J;
  const double shaft_J = shaft_damping_work_J + shaft_tension_work_J;
  const double rhs = active_work_J + passive_work_J + shaft_J;
  const double scale = std::max({std::abs(lhs), std::abs(active_work_J), std::abs(passive_work_J),
                                 std::abs(shaft_J)});
  return scale > 0 ? std::abs(lhs - rhs) / scale : 0.0;
}

namespace {
void checkSettings(const SwingSettings& settings) {
  const auto it = integrators().find(settings.integrator);
  if (it == integrators().end())
    throw InputError("integrator '" + settings.integrator + "' is unknown");
  if (!(settings.accuracy >= 1e-12 && settings.accuracy <= 1e-1))
    throw InputError("integrator accuracy must be in [1e-12, 0.1], got " +
                     std::to_string(settings.accuracy));
  if (!(settings.constraint_tolerance >= 1e-14 && settings.constraint_tolerance <= 1e-2))
    throw InputError("loop-closure tolerance must be in [1e-14, 1e-2] m");
  if (!(settings.duration_s > 0 && settings.duration_s <= 10))
    throw InputError("swing duration must be in (0, 10] s");
}

}  // namespace

SwingResult simulateSwing(const GolferParams& gp, const shaft::ClubModel& club,
                          const AddressPose& pose, const ActivationSchedule& schedule,
                          const SwingSettings& settings, const StepObserver& observer,
                          const std::vector<SwingEvent>& events) {
  checkSettings(settings);
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  GolferSystem golfer(gp, club, pose, schedule, settings, events);
  SwingResult r = simulateSwing(golfer, observer);
  // Count the system's construction in the run's cost.
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.cpu_s = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  return r;
}

SwingResult simulateSwing(GolferSystem& golfer, const StepObserver& observer,
                          const SampleObserver& on_sample) {
  GolferSystem::Impl& g = SystemInternals::of(golfer);
  const SwingSettings& settings = g.settings;
  const ActivationSchedule& schedule = g.schedule;
  checkSettings(settings);
  const auto it = integrators().find(settings.integrator);
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  SwingResult r;
  const bool sampling = settings.sample_interval_s >= 0;
  if (sampling) r.columns = columnNames(g);

  SimTK::State s = g.state;
  g.system.realize(s, SimTK::Stage::Acceleration);
  r.energy_start_J = g.system.calcEnergy(s);
  CrossingTracker tracker;
  tracker.p_address = g.faceCentreInGround(s);
  tracker.downswing_start_s = downswingStart_s(schedule);
  const auto observe = [&](const SimTK::State& st) {
    g.system.realize(st, SimTK::Stage::Velocity);
    r.max_loop_error_m = std::max(r.max_loop_error_m, g.loopError(st));
    const double speed = g.faceVelocityInGround(st).norm();
    r.peak_clubhead_speed_mps = std::max(r.peak_clubhead_speed_mps, speed);
    tracker.onStep(st.getTime(), g.faceCentreInGround(st), g.faceVelocityInGround(st), r,
                   g.slider().getOneQ(st, 0));
  };
  observe(s);
  const auto sample = [&](const SimTK::State& st) {
    r.rows.push_back(row(g, st));
    if (on_sample) on_sample(golfer, st);
  };
  if (sampling) sample(s);

  // An integrator failure ends the swing with what it did so far.
  const auto fail = [&](const std::string& why, const SimTK::Integrator& integ) {
    r.steps += integ.getNumStepsTaken();
    r.rejected_steps += integ.getNumErrorTestFailures() + integ.getNumConvergenceTestFailures();
    r.stopped_at_s = integ.getTime();
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    r.cpu_s = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    char at[48];
    std::snprintf(at, sizeof at, " at t = %.6f s", integ.getTime());
    throw IntegrationFailure(why + at, integ.getTime(), std::move(r));
  };
  const std::vector<double> switches = switchTimes(g.gens, schedule);
  const double t_end = settings.duration_s;
  const double t_unlock = schedule.pelvis_mfg_on_s;
  double next_sample = settings.sample_interval_s > 0 ? settings.sample_interval_s : t_end;
  bool stopped_by_event = false;
  for (int phase = 0; phase < 2; ++phase) {
    const double phase_end = phase == 0 ? std::min(t_unlock, t_end) : t_end;
    if (s.getTime() >= phase_end) continue;
    if (phase == 1) {
      g.slider().unlock(s);
      g.system.realize(s, SimTK::Stage::Acceleration);
    }
    std::unique_ptr<SimTK::Integrator> integ = it->second(g.system);
    integ->setAccuracy(settings.accuracy);
    integ->setConstraintTolerance(settings.constraint_tolerance);
    integ->setReturnEveryInternalStep(true);
    integ->setAllowInterpolation(true);
    integ->initialize(s);
    while (integ->getTime() < phase_end) {
      // Never step across a generator switch: land on it, so no step
      // straddles the kink of Eq. 3.1's onset (fewer rejected steps).
      const double limit = nextSwitch(switches, integ->getTime(), phase_end);
      const double target = std::min(sampling && settings.sample_interval_s > 0 ? next_sample
                                                                                : phase_end,
                                     limit);
      SimTK::Integrator::SuccessfulStepStatus status = SimTK::Integrator::InvalidSuccessfulStepStatus;
      try {
        status = integ->stepTo(target, limit);
      } catch (const InputError&) {
        throw;  // an event handler's verdict on the input, not a failed step
      } catch (const std::exception& e) {
        fail(std::string("the swing's integration failed: ") + e.what(), *integ);
      }
      const SimTK::State& st = integ->getState();
      if (status == SimTK::Integrator::ReachedReportTime) {
        if (sampling) sample(st);
        next_sample += settings.sample_interval_s;
        continue;
      }
      if (status == SimTK::Integrator::ReachedEventTrigger) {
        if (handleTriggeredEvents(g, *integ)) {
          // The handlers saw the advanced state (the end of the window).
          const SimTK::State& at_event = integ->getAdvancedState();
          r.stopped_at_s = at_event.getTime();
          stopped_by_event = true;
          observe(at_event);
          if (sampling) sample(at_event);
          break;
        }
        continue;
      }
      if (status == SimTK::Integrator::StartOfContinuousInterval) continue;
      if (status == SimTK::Integrator::EndOfSimulation) break;
      observe(st);
      if (observer && observer(golfer, st)) {
        r.stopped_at_s = st.getTime();
        if (sampling) sample(st);
        break;
      }
      if (sampling && settings.sample_interval_s == 0) sample(st);
      if (!std::isfinite(st.getY().normRMS()))
        fail("the swing's integration produced a non-finite state", *integ);
    }
    r.steps += integ->getNumStepsTaken();
    r.realizations += integ->getNumRealizations();
    r.projections += integ->getNumProjections();
    r.rejected_steps += integ->getNumErrorTestFailures() + integ->getNumConvergenceTestFailures();
    s = stopped_by_event ? integ->getAdvancedState() : integ->getState();
    if (r.stopped_at_s >= 0) break;
  }
  g.system.realize(s, SimTK::Stage::Acceleration);
  r.energy_end_J = g.system.calcEnergy(s);
  r.active_work_J = g.activeWork(s);
  r.passive_work_J = g.passiveWork(s);
  const shaft::ShaftWork shaft_work = shaft::shaftWork(g.club, s);
  r.shaft_damping_work_J = shaft_work.damping_J;
  r.shaft_tension_work_J = shaft_work.tension_correction_J;
  if (sampling && (r.rows.empty() || r.rows.back()[0] < s.getTime() - 1e-12)) sample(s);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.cpu_s = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  return r;
}

}  // namespace golfdrive::golfer
