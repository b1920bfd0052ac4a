// One optimisation evaluation (swing_cost.h): a swing with the ball-window
// event, imposed centre-face impacts, ball flights and the if/else cost of
// thesis Sec. 3.5.3.
#include "scenarios/drive/swing_cost.h"

#include <Simbody.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/drive/drive.h"
#include "scenarios/drive/drive_internal.h"

namespace golfdrive::scenarios {

namespace {

bool insideWindowXZ(const Vec3& p, const Vec3& p_address, double forward, double half_width) {
  return p.x >= p_address.x && p.x <= p_address.x + forward &&
         std::fabs(p.z - p_address.z) <= half_width;
}

// The least cost the violations seen so far guarantee the whole swing
// (SwingCost::evaluate's `abandon_above`): the base of the worst level
// they have reached, -inf while there is none.
double costFloor(const golfer::FeasibilityReport& f, const SwingOptimizationSetup& setup) {
  if (setup.enforce_range_of_motion &&
      std::any_of(f.rom_excess.begin(), f.rom_excess.end(), [](double e) { return e > 0.0; }))
    return kRomBase;
  if (setup.enforce_segment_intersections && f.segment_intersections > 0) return kIntersectionBase;
  if (f.ground_contact) return kGroundBase;
  return -std::numeric_limits<double>::infinity();
}

}  // namespace

const char* costLevelName(CostLevel level) {
  switch (level) {
    case CostLevel::Feasible: return "feasible";
    case CostLevel::WindowMissed: return "window_missed";
    case CostLevel::GroundContact: return "ground_contact";
    case CostLevel::SegmentIntersection: return "segment_intersection";
    case CostLevel::RangeOfMotion: return "range_of_motion";
    case CostLevel::SimulationFailed: return "simulation_failed";
    case CostLevel::ShaftOutOfRange: return "shaft_out_of_range";
  }
  return "unknown";
}

double driveCost_yd(double carry_yd, double offline_yd) {
  const double o = offline_yd / 15.0;  // half a PGA Tour fairway (Sec. 3.5.1)
  return -carry_yd + o * o;
}

double shaftRangeCost_yd(double drive_cost_yd, double range_fraction) {
  const double excess = std::max(range_fraction - 1.0, 0.0);
  return std::min(drive_cost_yd + kShaftRangeStep_yd + kShaftRangeSlope_yd * excess, kFeasibleCap);
}

SwingOptimizationSetup nominalSetup(const shaft::ClubDescription& club) {
  SwingOptimizationSetup s;
  s.club = club;
  s.club.length_m = units::inToM(46.0);  // Sec. 5.1: length-scaled A1
  s.club_model = "rigid";
  s.address.tee_height_m = TeeSetup{}.ballBottomHeight_m();  // 4 in tee (Sec. 5.1)
  s.space.t_sim_s = s.swing.duration_s;
  return s;
}

SwingOptimizationSetup optimizationSetupFrom(const DriveSetup& d) {
  SwingOptimizationSetup s;
  s.golfer = d.golfer;
  s.club_model = d.club_model;
  s.club = d.club;
  s.address = d.address;
  s.address.tee_height_m = d.tee.ballBottomHeight_m();
  s.swing = d.swing;
  s.address.ball_radius_m = d.flight.ball.radius_m();
  s.flight = d.flight;
  s.impact_model = d.impact_model;
  s.start = d.schedule;
  s.space.t_sim_s = d.swing.duration_s;
  return s;
}

// Per-worker state: one golfer system and the current swing's context,
// which the window event and the step observer read and fill.
struct SwingCost::Worker {
  std::unique_ptr<golfer::GolferSystem> system;
  const SwingCost* owner = nullptr;
  // Context of the swing in progress. The golfer's hips raised by
  // `raise_m` (thesis Sec. 3.5.3 item 3) are modelled in the golfer's own
  // frame: the ball and the ground lowered by it (the golfer has no feet
  // on the ground and gravity is the same everywhere, so the swing is the
  // same motion shifted).
  double raise_m = 0.0;
  ballflight::FlightParams flight;   ///< setup's, its ground lowered by raise_m
  double ball_centre_height_m = 0.0;
  double downswing_start_s = 0.0;
  SwingEvaluation* result = nullptr;
  double best_cost = std::numeric_limits<double>::infinity();

  void imposeImpact(const golfer::GolferSystem& golfer, const SimTK::State& s);
  void buildSystem(const SwingCost& cost, const golfer::ActivationSchedule& schedule);
};

void SwingCost::Worker::imposeImpact(const golfer::GolferSystem& golfer, const SimTK::State& s) {
  if (s.getTime() < downswing_start_s) return;
  const SwingOptimizationSetup& setup = owner->m_setup;
  const Vec3 p_face = golfer.faceCentreInGround(s);
  if (!insideWindowXZ(p_face, owner->m_pose.p_GFaceCentre_m, setup.window_forward_m,
                      setup.window_half_width_m))
    return;
  ++result->window_points;
  const Vec3 n_G = impact::faceCentreNormal(setup.club.head, golfer.headRotation(s));
  impact::ImpactInput in;
  in.head = setup.club.head;
  in.ball = setup.flight.ball;
  in.head_state = golfer.headState(s, setup.club.head.p_HCg_InH);
  in.p_GBallCentre = p_face + n_G * setup.flight.ball.radius_m();
  try {
    const impact::ImpactResult hit = impact::impact(in, owner->m_impact_model);
    if (!hit.on_face) return;
    ballflight::BallState start{in.p_GBallCentre, hit.ball_velocity_InG, hit.ball_spin_InG};
    const ballflight::FlightResult flight = ballflight::fly(this->flight, start);
    if (!flight.landed) return;
    const double carry = units::mToYd(flight.carry_m), offline = units::mToYd(flight.offline_m);
    const double j = driveCost_yd(carry, offline);
    if (!(j < best_cost)) return;
    best_cost = j;
    SwingEvaluation& r = *result;
    r.struck = true;
    r.impact_time_s = s.getTime();
    // Where the ball is on its tee: the raised golfer's frame is Ground.
    r.p_GBallCentre_m = in.p_GBallCentre + Vec3{0.0, raise_m, 0.0};
    r.impact = hit;
    r.flight = flight;
    r.carry_yd = carry;
    r.offline_yd = offline;
    r.apex_yd = units::mToYd(flight.apex_m);
    r.delivery = impact::deliveryOfFace(golfer.faceVelocityInGround(s), n_G);
  } catch (const InputError&) {
    // The face is not approaching the ball here (e.g. at the top of the
    // arc): no impact is possible at this point.
  }
}

SwingCost::SwingCost(const SwingOptimizationSetup& setup, int workers)
    : m_setup(setup), m_space(setup.space) {
  if (workers < 1) throw std::invalid_argument("SwingCost: at least one worker");
  const double margin = setup.rom_search_margin_rad;
  if (!(margin >= 0.0 && margin <= 0.05))
    throw InputError("rom_search_margin_rad must be in [0, 0.05], got " + std::to_string(margin));
  for (int c = 0; c < golfer::kNumCoords; ++c) {
    auto& range = m_setup.golfer.range_of_motion[std::size_t(c)];
    const double m = c == golfer::kPelvisX ? 0.01 * margin : margin;
    range = {range.first + m, range.second - m};
  }
  m_club = shaft::makeClubModel(setup.club_model, setup.club);
  m_pose = golfer::solveAddress(setup.golfer, *m_club, setup.address);
  if (!m_pose.converged)
    throw InputError("the address pose did not converge (" + m_pose.status +
                     "); check the club length, tee height and golfer size");
  m_impact_model = impact::impactModel(setup.impact_model);
  impact::validateBall(setup.flight.ball);
  impact::validateClubhead(setup.club.head);
  ballflight::validate(setup.flight);
  for (int w = 0; w < workers; ++w) {
    m_workers.push_back(std::make_unique<Worker>());
    m_workers.back()->owner = this;
  }
}

SwingCost::~SwingCost() = default;

void SwingCost::Worker::buildSystem(const SwingCost& cost, const golfer::ActivationSchedule& schedule) {
  golfer::SwingSettings settings = cost.m_setup.swing;
  settings.sample_interval_s = -1.0;  // no time series
  golfer::SwingEvent window;
  window.name = "ball_window";
  window.direction = golfer::SwingEvent::Direction::Both;
  window.earliest_s = 0.0;  // the downswing start varies per swing: checked in the handler
  const impact::Clubhead head = cost.m_setup.club.head;
  const double radius = cost.m_setup.flight.ball.radius_m();
  Worker* wp = this;
  // Zero when a ball touching the face centre is at its teed height.
  window.witness = [wp, head, radius](const golfer::GolferSystem& g, const SimTK::State& s) {
    return ballCentreAtFaceCentre(g, s, head, radius).y - wp->ball_centre_height_m;
  };
  window.on_event = [wp](const golfer::GolferSystem& g, SimTK::State& s) {
    wp->imposeImpact(g, s);
    return false;
  };
  system = std::make_unique<golfer::GolferSystem>(cost.m_setup.golfer, *cost.m_club, cost.m_pose, schedule,
                                                  settings, std::vector{window});
}

golfer::FeasibilityReport SwingCost::simulatePass(Worker& w, double raise_m, double abandon_above,
                                                  SwingEvaluation& r) {
  w.raise_m = raise_m;
  w.flight = m_setup.flight;
  w.flight.ground_height_m -= raise_m;
  w.ball_centre_height_m = r.tee_height_m + m_setup.flight.ball.radius_m() - raise_m;
  w.result = &r;
  w.best_cost = std::numeric_limits<double>::infinity();
  golfer::BallWindow window;
  window.p_GFaceAtAddress_m = m_pose.p_GFaceCentre_m;
  window.forward_m = m_setup.window_forward_m;
  window.half_width_z_m = m_setup.window_half_width_m;
  window.ball_centre_height_m = w.ball_centre_height_m;
  golfer::FeasibilityOptions checks;
  checks.check_follow_through = m_setup.check_follow_through;
  checks.ground_allowance_fraction = m_setup.ground_allowance_fraction;
  golfer::FeasibilityMonitor monitor(*w.system, window, w.downswing_start_s, checks);
  const bool may_abandon = abandon_above < kRomBase;
  const golfer::SwingResult swing = golfer::simulateSwing(
      *w.system, [&](const golfer::GolferSystem& g, const SimTK::State& s) {
        monitor.observe(g, s);
        const golfer::FeasibilityReport& so_far = monitor.report();
        if (so_far.checks_ended_s < 0.0)
          r.max_shaft_range_fraction =
              std::max(r.max_shaft_range_fraction, shaft::shaftRange(g.club(), s).fraction_of_range);
        if (m_setup.enforce_shaft_range && r.max_shaft_range_fraction > kShaftWildFraction) {
          r.shaft_wild = true;
          return true;
        }
        if (may_abandon && costFloor(so_far, m_setup) > abandon_above) {
          r.abandoned = true;
          return true;
        }
        // Once the checks have ended the face is past the window, where
        // no impact point lies: the cost is settled, the rest of the
        // follow-through need not be integrated.
        return so_far.checks_ended_s >= 0.0;
      });
  const golfer::FeasibilityReport& f = monitor.report();
  r.hip_raise_m = raise_m;
  r.min_window_distance_m = f.min_window_distance_m;
  r.max_ground_penetration_m = f.max_ground_penetration_m;
  r.joints_beyond_rom = f.joints_beyond_rom;
  r.rom_excess = f.rom_excess;
  r.rom_excess_time_s = f.rom_excess_time_s;
  for (double e : f.rom_excess) r.rom_excess_sum += e;
  r.intersecting_pairs = f.intersecting_pairs;
  r.segment_intersections = f.segment_intersections;
  r.intersection_time_s = f.intersection_time_s;
  r.peak_clubhead_speed_mps = swing.peak_clubhead_speed_mps;
  r.max_loop_error_m = swing.max_loop_error_m;
  r.simulated_time_s = swing.stopped_at_s >= 0.0 ? swing.stopped_at_s : m_setup.swing.duration_s;
  w.result = nullptr;
  return f;
}

void SwingCost::score(const golfer::FeasibilityReport& f, SwingEvaluation& r) const {
  // Sec. 3.5.3's if/else, worst first; each level's amount is capped
  // below the gap to the next level. Ground: the depth no allowed raise
  // of the hips removes (evaluate's passes raise them by what they can).
  const double uncovered_ground_m =
      f.ground_contact ? f.max_ground_penetration_m - f.ground_allowance_m
                       : f.max_ground_penetration_m - r.hip_raise_m - kHipRaiseTolerance_m;
  if (r.shaft_wild) {
    // Stopped where the shaft passed kShaftWildFraction of its range: what
    // follows in the swing is not known, so no other level is claimed.
    r.level = CostLevel::ShaftOutOfRange;
    r.struck = false;
    r.cost = kShaftWildCost;
  } else if (m_setup.enforce_range_of_motion && f.joints_beyond_rom > 0) {
    r.level = CostLevel::RangeOfMotion;
    r.cost = kRomBase + 1e4 * f.joints_beyond_rom + 1e4 * std::min(r.rom_excess_sum, 50.0);
  } else if (m_setup.enforce_segment_intersections && f.segment_intersections > 0) {
    r.level = CostLevel::SegmentIntersection;
    r.cost = kIntersectionBase + 1e4 * std::min(f.segment_intersections, 50) +
             1e4 * std::min(f.intersection_time_s, 10.0);
  } else if (uncovered_ground_m > 0.0) {
    r.level = CostLevel::GroundContact;
    r.cost = kGroundBase + 1e5 * std::min(uncovered_ground_m, 0.8);
  } else if (r.struck && m_setup.enforce_shaft_range && r.max_shaft_range_fraction > 1.0) {
    r.level = CostLevel::ShaftOutOfRange;
    r.cost = shaftRangeCost_yd(driveCost_yd(r.carry_yd, r.offline_yd), r.max_shaft_range_fraction);
  } else if (r.struck) {
    r.level = CostLevel::Feasible;
    r.cost = std::min(driveCost_yd(r.carry_yd, r.offline_yd), kFeasibleCap);
  } else {
    r.level = CostLevel::WindowMissed;
    r.cost = kWindowBase + 1e3 * std::min(r.min_window_distance_m, 8.0);
  }
}

SwingEvaluation SwingCost::evaluate(const std::vector<double>& x_in, int worker, double abandon_above) {
  const auto wall0 = std::chrono::steady_clock::now();
  Worker& w = *m_workers.at(std::size_t(worker));
  SwingEvaluation start;
  const std::vector<double> x = m_space.repair(x_in);
  double d2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) d2 += (x[i] - x_in[i]) * (x[i] - x_in[i]);
  start.repair_distance = std::sqrt(d2);

  const golfer::ActivationSchedule schedule = m_space.toSchedule(x);
  const ExtraVariableValues extras = m_space.extras(x);
  start.tee_height_m = extras.has_tee_height ? extras.tee_height_m : m_setup.address.tee_height_m;
  w.downswing_start_s = golfer::downswingStart_s(schedule);
  SwingEvaluation r = start;
  try {
    if (!w.system) w.buildSystem(*this, schedule);
    w.system->setSchedule(schedule);
    golfer::FeasibilityReport f = simulatePass(w, 0.0, abandon_above, r);
    // Thesis Sec. 3.5.3 item 3: a clubhead that would enter the ground
    // raises the golfer's hips by up to 5 % of the height, and the swing is
    // judged from that posture, the ball still on its tee (docs/optimize.md).
    // The raised swing is the same motion higher up, so its clubhead goes
    // exactly as deep below its own ground less the raise; only where the
    // checks end (the face past the window) moves, so the deepest point may
    // change a little: a further pass takes it up.
    for (int pass = 0; pass < kMaxHipRaisePasses && !r.abandoned && !r.shaft_wild && !f.ground_contact &&
                       f.max_ground_penetration_m > r.hip_raise_m + kHipRaiseTolerance_m;
         ++pass) {
      const double raise_m = f.max_ground_penetration_m;
      r = start;
      f = simulatePass(w, raise_m, abandon_above, r);
    }
    score(f, r);
  } catch (const std::exception& e) {
    r = SwingEvaluation{};
    r.repair_distance = std::sqrt(d2);
    r.level = CostLevel::SimulationFailed;
    r.cost = kFailureCost;
    r.failure = e.what();
    w.result = nullptr;
    w.system.reset();  // rebuild: the failed integration may have left it inconsistent
  }
  r.cost += kRepairWeight * d2 * (1.0 + std::fabs(r.cost));
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace golfdrive::scenarios
