#pragma once
/// @file
/// The golfer as a Simbody system and its swing (thesis Sec. 3.1, 3.5):
/// GolferSystem builds the skeleton, the closed loop through both hands
/// and the club, the generators and the events; simulateSwing integrates
/// it. Simbody types appear only as forward declarations.

#include <array>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/vec3.h"
#include "golfer/address.h"
#include "impact/impact.h"

namespace SimTK {
class MultibodySystem;
class State;
class MobilizedBody;
}  // namespace SimTK
namespace golfdrive::shaft {
struct ClubBodies;
}  // namespace golfdrive::shaft

namespace golfdrive::golfer {

/// Scenario settings of a swing run.
struct SwingSettings {
  double duration_s = 1.2;
  std::string integrator = "rk_merson";  ///< see integratorNames()
  double accuracy = 1e-4;
  /// Loop-closure tolerance of the integrator's projection, m (Simbody's
  /// default, accuracy/10, lets the loop open by ~1e-5 m).
  double constraint_tolerance = 1e-7;
  double sample_interval_s = 0.002;      ///< CSV rate; 0 = every step, < 0 = none
  bool close_loop = true;                ///< false: trail hand free (tests)
  bool gravity = true;
};
std::vector<std::string> integratorNames();

/// Where and how fast the face centre crosses the address face-centre X
/// plane (the ball's back) moving toward the target in the downswing.
struct PlaneCrossing {
  bool found = false;
  double time_s = 0, speed_mps = 0;
  double dy_m = 0, dz_m = 0;  ///< face centre minus its address position
};

struct SwingResult {
  std::vector<std::string> columns;        ///< units in names
  std::vector<std::vector<double>> rows;
  PlaneCrossing crossing;
  double top_of_backswing_s = 0;           ///< clubhead highest before the crossing
  double peak_clubhead_speed_mps = 0;
  double pelvis_x_at_top_m = 0, pelvis_x_at_crossing_m = 0;
  double max_loop_error_m = 0;
  double energy_start_J = 0, energy_end_J = 0;  ///< KE + PE (incl. the shaft's ½ qᵀKq)
  double active_work_J = 0, passive_work_J = 0;
  /// A flexible shaft's damping and tension-correction work (shaftWork()).
  double shaft_damping_work_J = 0, shaft_tension_work_J = 0;
  int steps = 0, rejected_steps = 0;
  int realizations = 0, projections = 0;  ///< integrator's evaluation counts
  double wall_s = 0;
  double stopped_at_s = -1;  ///< when the observer ended the swing (< 0: it did not)
  double cpu_s = 0;  ///< process CPU time of the run (wall on a shared machine overstates)
  /// KE+PE change minus all work (generators, passive torques, the
  /// shaft's), relative to the largest of the terms.
  double powerBalanceError() const;
};

/// The integrator could not go on (a step it could not take, a
/// non-finite state): what the swing did up to there is kept.
class IntegrationFailure : public std::runtime_error {
public:
  IntegrationFailure(const std::string& what, double time_s, SwingResult partial)
      : std::runtime_error(what), time_s(time_s), partial(std::move(partial)) {}
  double time_s;        ///< the last time the integrator reached
  SwingResult partial;  ///< rows and counts up to time_s
};

class GolferSystem;

/// Called after every integrator step with the golfer and the step's state
/// (realized to Velocity); returning true ends the swing there.
using StepObserver = std::function<bool(const GolferSystem&, const SimTK::State&)>;
/// Called at every output sample (SwingSettings::sample_interval_s) with
/// the interpolated state (realized to Velocity), after its CSV row.
using SampleObserver = std::function<void(const GolferSystem&, const SimTK::State&)>;

/// An event Simbody localises in time (a TriggeredEventHandler): each sign
/// change of `witness` (evaluated at Position stage; it may read positions
/// only) in `direction` is localised to within `localisation_window_s`,
/// and, when it happens at or after `earliest_s`, `on_event` sees the state
/// at the end of the localisation window (realized to Velocity). The
/// handler may change velocities (an impact impulse): the integrator then
/// restarts from the changed state. Returning true ends the swing there.
struct SwingEvent {
  enum class Direction { Falling, Rising, Both };
  std::string name;
  std::function<double(const GolferSystem&, const SimTK::State&)> witness;
  Direction direction = Direction::Falling;
  double earliest_s = 0.0;
  double localisation_window_s = 1e-6;
  std::function<bool(const GolferSystem&, SimTK::State&)> on_event;
};

/// Builds the system from address, integrates `settings.duration_s` (or
/// until `observer` or an event says stop; SwingResult::stopped_at_s then
/// records when).
SwingResult simulateSwing(const GolferParams& g, const shaft::ClubModel& club,
                          const AddressPose& pose, const ActivationSchedule& schedule,
                          const SwingSettings& settings, const StepObserver& observer = {},
                          const std::vector<SwingEvent>& events = {});

/// Swings an already built system from its address state under its current
/// schedule (see GolferSystem::setSchedule). The system is left ready for
/// the next swing, so one thread can run many swings on one system.
SwingResult simulateSwing(GolferSystem& golfer, const StepObserver& observer = {},
                          const SampleObserver& on_sample = {});

/// The Simbody system of one golfer with a club, for callers that need the
/// bodies (the impact event) or single evaluations (tests). One per thread.
class GolferSystem {
public:
  /// `club` must outlive the system. `events` are added to the system
  /// before its topology is realized (they cannot change afterwards).
  GolferSystem(const GolferParams& g, const shaft::ClubModel& club, const AddressPose& pose,
               const ActivationSchedule& schedule, const SwingSettings& settings,
               const std::vector<SwingEvent>& events = {});
  ~GolferSystem();
  GolferSystem(const GolferSystem&) = delete;
  GolferSystem& operator=(const GolferSystem&) = delete;

  const SimTK::MultibodySystem& system() const;
  /// The address state (time 0, pelvis slider locked).
  SimTK::State& state();
  const shaft::ClubBodies& club() const;
  const SimTK::MobilizedBody& coordinateBody(Coord c) const;

  /// Coordinate accelerations at time t with the joints at q, moving at u.
  std::array<double, kNumCoords> accelerations(double t, const std::array<double, kNumCoords>& q,
                                               const std::array<double, kNumCoords>& u);
  std::array<double, kNumCoords> q() const;
  /// Trail-hand weld separation, m (0 with the loop open).
  double loopError() const;

  /// Replaces the activation schedule for the next swing (address unchanged).
  void setSchedule(const ActivationSchedule& schedule);
  const ActivationSchedule& schedule() const;
  const GolferParams& params() const;
  const AddressPose& pose() const;
  const SwingSettings& settings() const;
  const shaft::ClubModel& clubModel() const;

  // Club kinematics in Ground of a state realized to Position (Velocity
  // for velocities): the clubhead frame H's origin (the face centre) and
  // the head's rigid-body state as the impact module takes it, for a
  // clubhead whose CG sits at p_HCg_InH (impact::Clubhead::p_HCg_InH).
  Vec3 faceCentreInGround(const SimTK::State& s) const;
  Vec3 faceVelocityInGround(const SimTK::State& s) const;
  impact::HeadState headState(const SimTK::State& s, const Vec3& p_HCg_InH) const;
  /// R_GH alone, from a state realized to Position (event witnesses).
  impact::Rotation headRotation(const SimTK::State& s) const;
  /// Kinetic plus potential energy, J (state realized to Velocity).
  double mechanicalEnergy(const SimTK::State& s) const;

  struct Impl;

private:
  // The module's own files reach the Simbody system through
  // golfer/system_impl.h's SystemInternals; nothing outside golfer/ can.
  friend struct SystemInternals;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace golfdrive::golfer
