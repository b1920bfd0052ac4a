#pragma once
/// @file
/// Feasibility of a swing (thesis Sec. 3.5.3): the ball window the face
/// must pass through, and the monitor that checks ranges of motion,
/// segment intersections and ground contact step by step.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/vec3.h"
#include "golfer/golfer_system.h"

namespace golfdrive::golfer {

/// The geometric ball window of thesis Sec. 3.5.3 item 4, in Ground: face-centre points
/// 0..forward_m ahead (+X) of the face centre's address position, within half_width_z_m
/// of it in Z, at the height of the teed ball's centre (the plane Y = ball_centre_height_m).
struct BallWindow {
  Vec3 p_GFaceAtAddress_m;
  double forward_m = 0.40;
  double half_width_z_m = 0.15;
  double ball_centre_height_m = 0.0;
  /// Distance of a face-centre point from the window (0 inside the window rectangle).
  double distance_m(const Vec3& p_GFace_m) const;
  bool contains_xz(const Vec3& p_GFace_m) const;
  /// Least distance of the straight path a -> b (one integrator step) from the window.
  double pathDistance_m(const Vec3& a_GFace_m, const Vec3& b_GFace_m) const;
};

/// What the optimiser's if/else cost needs to know about one swing.
struct FeasibilityReport {
  std::array<double, kNumCoords> rom_excess{};  ///< largest excursion beyond the ROM (rad; m for the pelvis slider), 0 if inside
  int joints_beyond_rom = 0;
  int segment_intersections = 0;       ///< distinct segment pairs that intersected
  double intersection_time_s = 0.0;    ///< summed duration over pairs
  std::vector<std::string> intersecting_pairs;  ///< "lead_forearm/torso", ...
  double max_ground_penetration_m = 0.0;  ///< deepest point of the clubhead below Y = 0 (0 if never)
  double ground_allowance_m = 0.0;        ///< 5 % of the golfer's height (hip-height adjustment)
  bool ground_contact = false;            ///< penetration beyond the allowance
  double min_window_distance_m = 1e9;     ///< after the downswing starts: closest face centre to the window
  bool feasible() const;  ///< no ROM excess, no intersection, no ground contact

  // Detail beyond what the cost's branches need (diagnostics, results files).
  std::array<double, kNumCoords> rom_excess_time_s{};  ///< when rom_excess[c] was reached
  std::vector<double> intersecting_pair_time_s;  ///< duration per entry of intersecting_pairs
  double max_intersection_depth_m = 0.0;  ///< deepest capsule overlap (sum of radii - distance)
  double min_window_distance_time_s = -1.0;  ///< end of the step of closest approach (< 0: none)
  /// When the range-of-motion, intersection and ground checks stopped: the first step
  /// with the face centre past the window's forward edge after its path went through the
  /// window (< 0: they ran to the end; FeasibilityOptions::check_follow_through).
  double checks_ended_s = -1.0;
  int steps_observed = 0;
};

/// Geometry choices of the monitor; defaults documented in docs/golfer.md "Feasibility".
struct FeasibilityOptions {
  /// Capsule radius / de Leva equivalent-cylinder radius: below 1 so that segments resting
  /// on each other (an arm on the chest) do not count as intersecting.
  double segment_radius_scale = 0.8;
  /// Ground allowance as a fraction of the golfer's height (thesis Sec. 3.5.3 item 3).
  double ground_allowance_fraction = 0.05;
  /// Clubhead outline in frame H (defaults: impact::Clubhead's 460 cm3 driver face;
  /// depth face-to-back, rules limit 127 mm).
  double face_half_width_m = 0.050, face_half_height_m = 0.028, head_depth_m = 0.110;
  double shaft_radius_m = 0.0060;  ///< mid-shaft outer radius (diameter 8.5 mm tip .. 15.5 mm butt)
  /// false: the checks cover the swing as the thesis defines it, "from takeaway to
  /// impact" (Ch. 2), and stop once the face centre, having gone through the window,
  /// has passed its forward edge, where every impact point lies behind it; the model
  /// has no generators that brake the follow-through. A swing that never goes through
  /// the window is checked to the end. true: they always run to the simulation's end.
  bool check_follow_through = false;
};

/// Accumulates the report over a swing: call observe() after every integrator step
/// (e.g. from simulateSwing's StepObserver). Cheap: no allocation per call.
class FeasibilityMonitor {
public:
  FeasibilityMonitor(const GolferSystem& golfer, const BallWindow& window, double downswing_start_s);
  FeasibilityMonitor(const GolferSystem& golfer, const BallWindow& window, double downswing_start_s,
                     const FeasibilityOptions& options);
  ~FeasibilityMonitor();
  FeasibilityMonitor(FeasibilityMonitor&&) noexcept;
  FeasibilityMonitor& operator=(FeasibilityMonitor&&) noexcept;
  void observe(const GolferSystem& golfer, const SimTK::State& state);  // state realized to Velocity
  const FeasibilityReport& report() const;
  /// Starts a new swing of the same golfer system (e.g. after GolferSystem::setSchedule).
  void reset(const BallWindow& window, double downswing_start_s);

  /// Current least distance minus the sum of radii of every monitored pair (m; < 0 =
  /// intersecting), in pairNames() order, for the state last observed.
  const std::vector<double>& pairClearances_m() const;
  const std::vector<std::string>& pairNames() const;

  struct Impl;

private:
  std::unique_ptr<Impl> m_impl;
};

}  // namespace golfdrive::golfer
