#pragma once
/// @file
/// The search space of the swing optimisation (thesis Sec. 3.5.2, Table 3.4):
/// the 25 activation variables of golfer::ActivationSchedule with their
/// bounds as multiples of t_sim, the linear sequencing constraints, and the
/// optional tee height of Sec. 5.3. A point is a plain vector (what
/// optim's minimisers take); this file maps it to and from a schedule.
///
/// Sequencing (Sec. 3.5.2, the same pairs scenarios/config/golfer_config.h's
/// schedule reader enforces): every generator switches on before it
/// switches off; no downswing generator switches on before its backswing
/// generator (for the shoulder, before the backswing generator switches
/// off). Violating points are never simulated: repair() projects them onto
/// the constraints (see there), and the cost adds a small penalty on the
/// repair distance so the search does not drift along the projection's
/// plateau.

#include <string>
#include <utility>
#include <vector>

#include "golfer/golfer.h"
#include "optim/optim.h"

namespace golfdrive::scenarios {

/// Which extra variables join the 25 timings (thesis Sec. 5.3).
struct ScheduleSpaceOptions {
  double t_sim_s = 1.2;  ///< thesis Sec. 3.5.2 (after McNally & McPhee)
  /// Tee height (ball bottom above the ground) as a variable. The address
  /// pose stays the one solved at the scenario's tee; the tee sets the
  /// height of the ball window where impact is imposed.
  bool tee_height = false;
  double tee_height_min_m = 0.0254;  ///< 1 in above the ground
  double tee_height_max_m = 0.0889;  ///< 3.5 in: a 4 in tee with 0.5 in in the ground (Sec. 5.1)
};

/// What a point sets besides the schedule.
struct ExtraVariableValues {
  bool has_tee_height = false;
  double tee_height_m = 0.0;
};

/// One of Table 3.4's 25 schedule keys: the schedule file's key, its
/// ActivationSchedule member, and whether it is a time (s) or a ratio.
struct ScheduleKey {
  const char* name;
  double golfer::ActivationSchedule::*member;
  bool is_time;
};
/// The 25 keys in Table 3.4's order: what a schedule file holds, what the
/// optimisation varies (config/golfer_config.cpp reads them from here).
std::vector<ScheduleKey> scheduleKeys();
/// Table 3.4's sequencing: (earlier, later) key pairs, each generator on
/// before off and no downswing phase before its backswing one, in the
/// order the repair projection takes them.
std::vector<std::pair<const char*, const char*>> sequencingPairs();

struct SpaceVariable {
  std::string name;   ///< the schedule file's key (or "tee_height_m")
  double lower = 0, upper = 0;
  bool is_time = true;  ///< seconds (false: a ratio or a length)
};

class ScheduleSpace {
public:
  explicit ScheduleSpace(const ScheduleSpaceOptions& options = {});

  std::size_t size() const { return m_vars.size(); }
  const std::vector<SpaceVariable>& variables() const { return m_vars; }
  const ScheduleSpaceOptions& options() const { return m_options; }
  /// Table 3.4's bounds (and the tee's).
  optim::Box box() const;
  /// A box around `centre`: timings ± dt_s, ratios ± dr, the tee ± dtee_m,
  /// cut at the global bounds (the thesis's pattern-search stage: ± 75 ms
  /// and ± 0.1, Sec. 3.5.4).
  optim::Box localBox(const std::vector<double>& centre, double dt_s = 0.075, double dr = 0.1,
                      double dtee_m = 0.0127) const;

  std::vector<double> toVector(const golfer::ActivationSchedule& s,
                               const ExtraVariableValues& extras = {}) const;
  /// The schedule of a point (which must satisfy the constraints: repair first).
  golfer::ActivationSchedule toSchedule(const std::vector<double>& x) const;
  ExtraVariableValues extras(const std::vector<double>& x) const;

  /// Largest sequencing violation, s (0 when every pair is in order).
  double violation(const std::vector<double>& x) const;
  /// The point moved onto the constraints: first clamped to the box, then
  /// each out-of-order pair (a must not be later than b) is set to its
  /// midpoint, the Euclidean projection onto that one constraint, in the
  /// order of the constraint list; a last forward pass lifts any later
  /// time still below its predecessor. Table 3.4's bounds are ordered like
  /// the pairs (a's lower <= b's lower, a's upper <= b's upper), so the
  /// result stays inside the box. Identity on feasible points.
  std::vector<double> repair(const std::vector<double>& x) const;

  struct Pair {
    int earlier, later;  ///< indices into the vector
  };
  const std::vector<Pair>& constraints() const { return m_pairs; }
  /// Index of a variable by name; -1 if absent.
  int index(const std::string& name) const;

private:
  ScheduleSpaceOptions m_options;
  std::vector<SpaceVariable> m_vars;
  std::vector<Pair> m_pairs;
};

}  // namespace golfdrive::scenarios
