#pragma once
/// @file
/// The full drive (scenario `task: simulate`): the golfer swings from
/// address; a Simbody triggered event finds the first clubface-ball
/// contact (witness: the ball centre's gap from the face along the face
/// normal, in the clubface frame, localised to 1 µs); the impact module
/// turns the clubhead's state and the teed ball into launch conditions;
/// the ball-flight integrator flies the ball from the tee with the
/// scenario's wind and air. Data flow: scenario -> DriveSetup -> golfer
/// system -> swing -> impact -> flight -> DriveResult.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ballflight/ballflight.h"
#include "core/units.h"
#include "golfer/golfer.h"
#include "impact/impact.h"
#include "shaft/shaft.h"

namespace golfdrive::scenarios {

/// Tees are pushed 0.5 in into the ground (the thesis's tee lengths are
/// whole tees: a "4 in tee" holds the ball's bottom 3.5 in up).
inline constexpr double kTeeInGround_m = 0.0127;

/// The tee lengths a scenario may give: 0.6 in (0.1 in above the ground)
/// to 4.5 in (the longest tee that Rule 4.3 allows is 4 in; 4.5 leaves
/// room for a what-if).
inline constexpr double kMinTeeLength_m = units::inToM(0.6);
inline constexpr double kMaxTeeLength_m = units::inToM(4.5);

/// Where the ball sits: on a tee of `length_m`, moved by the offsets from
/// the point where the address pose's face centre touches it. The one
/// place where a tee's length and the ball's height above the ground
/// (what the golfer's address and the optimiser's tee variable use)
/// convert into each other.
struct TeeSetup {
  double length_m = units::inToM(4.0);  ///< the thesis's tee (Sec. 5.1)
  double ball_x_offset_m = 0.0;      ///< + downrange of its address position
  double ball_z_offset_m = 0.0;      ///< + away from the golfer
  double ballBottomHeight_m() const { return length_m - kTeeInGround_m; }
  static double lengthForBallBottomHeight_m(double height_m) { return height_m + kTeeInGround_m; }
};

/// What a run writes besides results.json.
struct DriveOutputs {
  bool swing_csv = true, flight_csv = true, replay = true, plots = true;
};

/// Everything a drive needs, SI, resolved from the scenario's files.
struct DriveSetup {
  golfer::GolferParams golfer;
  golfer::AddressOptions address;     ///< tee height and ball radius follow `tee` and `flight.ball`
  std::string club_model = "rigid";
  shaft::ClubDescription club;
  std::string club_name;
  golfer::ActivationSchedule schedule;
  std::string schedule_provenance;    ///< where the schedule came from (scenario text)
  TeeSetup tee;
  std::string impact_model = impact::kDefaultImpactModel;
  golfer::SwingSettings swing;
  /// false: the swing runs on through the follow-through after impact,
  /// the ball's impulse applied to the clubhead.
  bool stop_at_impact = false;
  ballflight::FlightParams flight;
  DriveOutputs outputs;
};

/// A swing's sample table with its golf-unit column: the golfer module
/// writes clubhead_speed_mps (SI); results give clubhead_speed_mph
/// (conventions.md). Every other column keeps its unit.
void swingTableInGolfUnits(golfer::SwingResult& swing);

/// The golfer at address with its club and the teed ball.
struct DriveAtAddress {
  std::unique_ptr<shaft::ClubModel> club;
  golfer::AddressPose pose;
  Vec3 p_GBallCentre_m;   ///< the teed ball's centre
};
/// Solves the address pose; InputError if it does not converge.
DriveAtAddress prepareDrive(const DriveSetup& setup);

/// The result of one drive.
struct DriveResult {
  golfer::SwingResult swing;          ///< rows: golfer columns + shaft deflection columns
  golfer::FeasibilityReport feasibility;
  bool impact_found = false;          ///< the face reached the ball
  bool strike_on_face = false;        ///< ... inside the face outline
  double impact_time_s = 0.0;
  double impact_gap_m = 0.0;          ///< witness at the handled event (|.| ≤ speed × 1 µs)
  impact::Delivery delivery;          ///< at first contact (strike location: `impact`)
  impact::ImpactResult impact;
  bool flown = false;
  ballflight::FlightResult flight;
  ballflight::RunoutResult runout;    ///< on flight.ground, once flown and landed
  shaft::ShaftDeflection shaft_at_impact;  ///< thesis Sec. 4.1.5 (zero for a rigid club)
  /// The largest tip deflection, slope and fraction of the valid range of
  /// the swing (every integrator step), and whether the modal element
  /// stayed within its valid range throughout.
  shaft::ShaftRange shaft_range;
  /// The extremes of the sampled deflection history.
  struct ShaftExtremes {
    double max_lag_m = 0.0, max_lag_time_s = 0.0;    ///< largest −lead (head behind the shaft line)
    double max_lead_m = 0.0, max_lead_time_s = 0.0;  ///< largest +lead
    double max_toe_down_m = 0.0, max_toe_down_time_s = 0.0;
    double max_toe_up_m = 0.0, max_toe_up_time_s = 0.0;
    double max_twist_rad = 0.0, max_twist_time_s = 0.0;  ///< largest |twist|
    double left_range_at_s = -1.0;  ///< first step or sample outside the valid range (< 0: never)
  } shaft_extremes;
  double simulated_time_s = 0.0;     ///< where the swing ended
  double wall_s = 0.0;
};

/// The swing's integration failed (golfer::IntegrationFailure): the drive
/// up to the failure, for a caller that writes it out.
class DriveFailure : public std::runtime_error {
public:
  DriveFailure(const std::string& what, double time_s, DriveResult partial)
      : std::runtime_error(what), time_s(time_s), partial(std::move(partial)) {}
  double time_s;
  DriveResult partial;
};

/// Observers of a drive beyond its result (e.g. the replay recorder).
struct DriveObservers {
  /// Each output sample of the swing with the ball's centre then (on its
  /// tee until impact, then in flight).
  /// `flight`: the ball's flight once it has been struck, else null.
  std::function<void(const golfer::GolferSystem&, const SimTK::State&, const Vec3& p_GBall,
                     const ballflight::FlightResult* flight)>
      on_swing_sample;
};

/// Runs swing -> impact -> flight. Throws InputError for a setup the
/// modules reject, DriveFailure when the swing's integration fails; a
/// swing that misses the ball is a result, not an error.
DriveResult simulateDrive(const DriveSetup& setup, const DriveAtAddress& rig,
                          const DriveObservers& observers = {});

/// How a drive met its ball, as the timing-noise study counts it:
/// "face" (struck inside the face outline and flown), "off_face" (the face
/// reached the ball outside its outline: not flown), "missed" (no contact).
const char* strikeOutcome(const DriveResult& r);

/// Where the swing passes through thesis Sec. 3.5.3's ball window as the
/// optimiser's cost sees it (after the downswing starts, a ball touching
/// the face centre, ball centre = face centre + radius × face normal, at
/// the teed ball's centre height, with the face centre 0-40 cm ahead of
/// its address position and within 15 cm of it across), with the tee
/// offsets that put the ball there for that centre-face strike.
struct WindowPoint {
  double time_s = 0.0;
  Vec3 p_GFaceCentre_m, v_GFaceCentre_mps, n_face_InG;
  double ball_x_offset_m = 0.0, ball_z_offset_m = 0.0;  ///< for TeeSetup
  double ball_height_error_m = 0.0;  ///< ball centre off its teed height (event localisation only)
};
/// Swings without a ball and lists every window point, in time order.
std::vector<WindowPoint> findWindowPoints(const DriveSetup& setup, const DriveAtAddress& rig);

}  // namespace golfdrive::scenarios
