#pragma once
/// @file
/// One evaluation of the swing optimisation = one simulated swing scored by
/// the thesis's cost (Sec. 3.5.1, Eq. 3.16) inside its if/else feasibility
/// structure (Sec. 3.5.3).
///
/// The swing runs the whole t_sim. A window event (Simbody-localised)
/// fires wherever the teed ball's centre, placed on the face normal one ball
/// radius in front of the face centre, is at the teed height (the ball sits
/// on its tee), after the downswing starts; at each such instant with the
/// face centre inside the X/Z box of the ball window (0..40 cm ahead of the
/// face centre's address position, ± 15 cm across) a centre-face impact is
/// imposed (impact::impact with the head's state), the ball is flown from
/// there (ballflight::fly) and J = −C + (O/15)² (yards) is scored; the best
/// point counts. The swing itself is not disturbed by these trial impacts.
///
/// Feasibility (range of motion, segment intersections, ground contact
/// with the 5 % hip allowance, window distance) is golfer::FeasibilityMonitor's.
/// A clubhead that enters the ground by d within the allowance raises the
/// golfer's hips by d, and the swing is simulated and judged again from
/// that posture (the ball stays on its tee, so the face meets it lower on
/// its arc, or misses it); see evaluate().
/// Levels (any lower level beats any higher one; within a level the
/// penalty grows with the amount, so the search is led toward feasibility):
///   0 feasible            J = −C + (O/15)², capped at kFeasibleCap
///   1 window missed       kWindowBase + 1e3·(window distance, m)
///   2 ground contact      kGroundBase + 1e5·(penetration no allowed hip raise removes, m)
///   3 segment intersection kIntersectionBase + 1e4·pairs + 1e4·(duration, s)
///   4 range of motion     kRomBase + 1e4·joints + 1e4·Σ excess (rad or m)
///   5 simulation failed   kFailureCost
/// times (1 + kRepairWeight·(repair distance)²) for a point moved onto the
/// sequencing constraints (schedule_space.h): relative to the level, so a
/// search on a penalty level is not drawn to schedules whose repair
/// silences generators (an "off" before "on" is no activation at all).
/// No level depends on YAML.

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ballflight/ballflight.h"
#include "core/launch.h"
#include "golfer/golfer.h"
#include "impact/impact.h"
#include "scenarios/drive/schedule_space.h"
#include "shaft/shaft.h"

namespace golfdrive::scenarios {

/// Everything the optimisation problem needs, as plain data: the drive
/// scenario loader (scenarios/drive/drive.h) fills it from YAML.
struct SwingOptimizationSetup {
  golfer::GolferParams golfer;
  std::string club_model = "rigid";
  shaft::ClubDescription club;
  golfer::AddressOptions address;  ///< tee height, ball X (the address pose is solved once)
  golfer::SwingSettings swing;     ///< duration = t_sim
  ballflight::FlightParams flight;
  std::string impact_model = impact::kDefaultImpactModel;
  golfer::ActivationSchedule start;
  ScheduleSpaceOptions space;      ///< t_sim and the extra variables
  double window_forward_m = 0.40;  ///< Sec. 3.5.3 item 4 (a)
  double window_half_width_m = 0.15;  ///< item 4 (b)
  /// Diagnostic switch, not the thesis's cost: false skips the range-of-
  /// motion branch (the excess is still reported), to measure what the
  /// muscles could deliver if the joint limits were wider.
  bool enforce_range_of_motion = true;
  /// Diagnostic switch, likewise: false skips the segment-intersection
  /// branch (the pairs are still reported).
  bool enforce_segment_intersections = true;
  /// A flexible shaft must stay inside the modal element's valid range
  /// until the window is passed: a strike beyond it is ranked below every
  /// in-range strike, by its excess (CostLevel::ShaftOutOfRange); false
  /// reports the excess only.
  bool enforce_shaft_range = true;
  /// true: the range-of-motion, intersection and ground checks also cover the
  /// follow-through (golfer::FeasibilityOptions::check_follow_through; default: the
  /// swing ends at impact).
  bool check_follow_through = false;
  /// The hips may be raised by up to this fraction of the golfer's height
  /// to keep the clubhead out of the ground (thesis Sec. 3.5.3 item 3: 5 %).
  double ground_allowance_fraction = 0.05;
  /// The search tests each joint's range of motion this much inside the
  /// golfer's (rad; the pelvis slider 1/100 of it in m). The monitor sees the
  /// swing at the integrator's steps only (≈ 5 ms apart); an optimum pressed
  /// against a limit may pass it between two steps, where a drive sampled
  /// every 2 ms sees it (measured: the lead wrist 0.07° past its 30° at the
  /// lag's peak). 0.005 rad (0.29°) keeps the search's swings inside.
  double rom_search_margin_rad = 0.005;
};

/// The setup of the thesis's nominal optimisation (Sec. 5.1): the default
/// golfer, a 46 in driver A1-like club, a 4 in tee (3.5 in above the
/// ground), rigid club; `club` is driver A1's description (clubs/A1.yaml),
/// whose length is set to 46 in.
SwingOptimizationSetup nominalSetup(const shaft::ClubDescription& club);

struct DriveSetup;
/// The optimisation setup of a drive scenario (scenarios/drive/drive.h): its
/// golfer, club, tee (ball-bottom height), swing, ball, flight, impact
/// model and schedule (the start point).
SwingOptimizationSetup optimizationSetupFrom(const DriveSetup& drive);

enum class CostLevel : int {
  Feasible = 0,
  WindowMissed = 1,
  GroundContact = 2,
  SegmentIntersection = 3,
  RangeOfMotion = 4,
  SimulationFailed = 5,
  /// A strike with a flexible shaft outside the modal element's valid
  /// range before the window was passed: not a swing the model can be
  /// trusted with, so worse than an in-range strike, but ranked above a
  /// missed window so that a search which strikes keeps striking while it
  /// takes the excess out (shaftRangeCost_yd; a search that ranked it above
  /// a miss escaped into slow swings that miss, docs/shaft.md). The enum
  /// value keeps the older levels' numbers.
  ShaftOutOfRange = 6,
};
const char* costLevelName(CostLevel level);

inline constexpr double kFeasibleCap = 900.0;
inline constexpr double kWindowBase = 1e3;
inline constexpr double kGroundBase = 1e4;
inline constexpr double kIntersectionBase = 1e5;
inline constexpr double kRomBase = 1e6;
inline constexpr double kFailureCost = 1e7;
/// A raise of the hips within a tenth of a millimetre of the depth it must
/// remove is taken as removing it (the deepest point moves by less between
/// passes, evaluate()).
inline constexpr double kHipRaiseTolerance_m = 1e-4;
/// Passes after the first that may raise the hips further.
inline constexpr int kMaxHipRaisePasses = 2;
/// Relative penalty on the repair distance² (s² of timing, or ratio units):
/// 10 ms out of order adds 10 % of |J| (plus 0.1 yd).
inline constexpr double kRepairWeight = 1e3;

/// Eq. 3.16 in yards.
double driveCost_yd(double carry_yd, double offline_yd);
/// A strike beyond the shaft's valid range: a fixed step plus a slope per
/// range of excess over Eq. 3.16's cost (ShaftOutOfRange).
inline constexpr double kShaftRangeStep_yd = 10.0;
inline constexpr double kShaftRangeSlope_yd = 500.0;  ///< 5 yd per 1 % of the range
/// Beyond this many valid ranges the element's kinematics mean nothing
/// (shaft-notes: every modal variant failed past ~0.15 L, and a shaft far
/// beyond it forces steps of microseconds): the swing is stopped there and
/// ranked as the worst window miss (kShaftWildCost), below any swing whose
/// shaft stayed near its range.
inline constexpr double kShaftWildFraction = 2.0;
inline constexpr double kShaftWildCost = 9e3;
/// The cost of a strike whose shaft used `range_fraction` (> 1) of the
/// element's valid range, capped at kFeasibleCap like a strike's.
double shaftRangeCost_yd(double drive_cost_yd, double range_fraction);

struct SwingEvaluation {
  double cost = kFailureCost;
  CostLevel level = CostLevel::SimulationFailed;
  double repair_distance = 0.0;   ///< |x − repair(x)| (mixed units, as kRepairWeight)
  // The best imposed impact (level 0 only).
  bool struck = false;
  int window_points = 0;          ///< events inside the window
  double impact_time_s = 0;
  Vec3 p_GBallCentre_m;           ///< where the ball was (the tee position the swing needs)
  double tee_height_m = 0;        ///< of the window used
  impact::Delivery delivery;      ///< at the imposed impact (strike location: `impact`)
  impact::ImpactResult impact;
  ballflight::FlightResult flight;
  double carry_yd = 0, offline_yd = 0, apex_yd = 0;
  // Feasibility figures.
  double min_window_distance_m = 1e9;
  /// The shaft's largest shaftRange().fraction_of_range before the window
  /// is passed (0 for a rigid club; > 1: out of range).
  double max_shaft_range_fraction = 0;
  double max_ground_penetration_m = 0;   ///< below the unraised golfer's ground
  /// How far the golfer's hips were raised to keep the clubhead out of the
  /// ground (thesis Sec. 3.5.3 item 3; at most the 5 % allowance).
  double hip_raise_m = 0;
  int joints_beyond_rom = 0, segment_intersections = 0;
  std::array<double, golfer::kNumCoords> rom_excess{};  ///< per joint (rad; m for the slider)
  std::array<double, golfer::kNumCoords> rom_excess_time_s{};  ///< when each was reached
  std::vector<std::string> intersecting_pairs;
  double rom_excess_sum = 0, intersection_time_s = 0;
  double peak_clubhead_speed_mps = 0;
  double max_loop_error_m = 0;
  double simulated_time_s = 0;
  double wall_s = 0;
  std::string failure;            ///< why a swing failed (level 5)
  /// Stopped once it was certain to cost more than SwingCost::evaluate's
  /// `abandon_above`: the figures are those of the swing so far, the cost
  /// a lower bound of the whole swing's.
  bool abandoned = false;
  /// Stopped where a flexible shaft passed kShaftWildFraction of its range.
  bool shaft_wild = false;
};

/// The cost over one worker pool: the club model and the address pose are
/// built once; each worker keeps one GolferSystem (Simbody: one system per
/// thread) and only changes its schedule between swings.
class SwingCost {
public:
  SwingCost(const SwingOptimizationSetup& setup, int workers);
  ~SwingCost();
  SwingCost(const SwingCost&) = delete;
  SwingCost& operator=(const SwingCost&) = delete;

  const ScheduleSpace& space() const { return m_space; }
  const SwingOptimizationSetup& setup() const { return m_setup; }
  const golfer::AddressPose& pose() const { return m_pose; }
  int workers() const { return int(m_workers.size()); }

  /// One swing at point x (repaired first) on worker `worker`. Deterministic:
  /// the same x gives the same result on any worker.
  ///
  /// `abandon_above`: the swing is stopped at the first step at which a
  /// violation it has shown already puts its cost above this value. A
  /// violation never goes away and each level's base is above every cost of
  /// the levels below, so a range of motion exceeded (when enforced) costs
  /// at least kRomBase, a segment intersection kIntersectionBase, a ground
  /// contact kGroundBase; the cost of the swing so far is then between
  /// `abandon_above` and the whole swing's (optim::BoundedObjective).
  SwingEvaluation evaluate(const std::vector<double>& x, int worker,
                           double abandon_above = std::numeric_limits<double>::infinity());

  struct Worker;

private:
  /// One swing with the golfer's hips raised by `raise_m`; fills `r`'s
  /// strike and feasibility figures and returns the monitor's report.
  golfer::FeasibilityReport simulatePass(Worker& w, double raise_m, double abandon_above, SwingEvaluation& r);
  /// The cost level and cost of a simulated swing (Sec. 3.5.3's if/else).
  void score(const golfer::FeasibilityReport& f, SwingEvaluation& r) const;

  SwingOptimizationSetup m_setup;
  ScheduleSpace m_space;
  std::unique_ptr<shaft::ClubModel> m_club;
  golfer::AddressPose m_pose;
  impact::ImpactModel m_impact_model;
  std::vector<std::unique_ptr<Worker>> m_workers;
};

}  // namespace golfdrive::scenarios
