// The full drive: address -> swing with the impact event -> impact ->
// flight (drive.h). The impact event's witness is the gap between the
// teed ball and the clubface along the face normal (impact::faceContact,
// in the clubface frame), watched only while the ball is in front of the
// face: near the face outline and not already behind it.
#include "scenarios/drive/drive.h"

#include <Simbody.h>

#include <chrono>
#include <cmath>

#include "core/input_error.h"
#include "scenarios/drive/drive_internal.h"

namespace golfdrive::scenarios {

DriveAtAddress prepareDrive(const DriveSetup& setup) {
  DriveAtAddress rig;
  rig.club = shaft::makeClubModel(setup.club_model, setup.club);
  golfer::AddressOptions options = setup.address;
  options.tee_height_m = setup.tee.ballBottomHeight_m();
  options.ball_radius_m = setup.flight.ball.radius_m();
  rig.pose = golfer::solveAddress(setup.golfer, *rig.club, options);
  if (!rig.pose.converged)
    throw InputError("the address pose did not converge (" + rig.pose.status +
                     "); check the club length, tee length and golfer size");
  rig.p_GBallCentre_m = rig.pose.p_GBallCentre_m +
                        Vec3{setup.tee.ball_x_offset_m, 0.0, setup.tee.ball_z_offset_m};
  return rig;
}

namespace {

// The witness is the gap between the ball and the face's torus surface
// (impact.h), continuous wherever the ball is not on the torus's axis of
// revolution (R_B behind the face). The torus closes on itself behind the
// face, so the gap also changes sign when the head sweeps past the ball
// with the ball entering that virtual surface; such a crossing is not a
// face contact and the handler lets the swing go on. A crossing counts
// when the contact point lies on the face, or within this margin of its
// outline (the impact module then decides whether it is on the face).
constexpr double kOutlineMargin = 1.5;   // × the face's half width / height

}  // namespace

double DriveInProgress::witness(const golfer::GolferSystem& g, const SimTK::State& s) const {
  if (impact_done) return 1.0;  // rising only: raises no further event
  return impact::faceContact(head, g.headRotation(s), g.faceCentreInGround(s), p_GBall, ball.radius_m()).gap_m;
}

bool DriveInProgress::onContact(const golfer::GolferSystem& g, SimTK::State& s) {
  const impact::FaceContact c = impact::faceContact(head, g.headRotation(s), g.faceCentreInGround(s),
                                                    p_GBall, ball.radius_m());
  const bool at_face = std::abs(c.toe_m) <= kOutlineMargin * head.face_half_width_m &&
                       std::abs(c.up_m) <= kOutlineMargin * head.face_half_height_m &&
                       dot(c.n_InG, p_GBall - g.faceCentreInGround(s)) > 0.0;
  if (!at_face) return false;  // the head swept past the ball elsewhere
  result.impact_gap_m = c.gap_m;
  impact::ImpactInput in;
  in.head = head;
  in.ball = ball;
  in.head_state = g.headState(s, head.p_HCg_InH);
  in.p_GBallCentre = p_GBall;
  result.impact = impact::impact(in, impact::impactModel(setup.impact_model));
  result.impact_found = true;
  result.strike_on_face = result.impact.on_face;
  result.impact_time_s = s.getTime();
  result.delivery = impact::deliveryOfFace(g.faceVelocityInGround(s),
                                           impact::faceCentreNormal(head, in.head_state.R_GH));
  result.shaft_at_impact = shaft::shaftDeflection(g.club(), g.clubModel().geometry(),
                                                  shaft::toSimTK(head.p_HShaftTip_InH), s);
  impact_done = true;
  if (result.strike_on_face) {
    ballflight::BallState start;
    start.position_m_InG = p_GBall;
    start.velocity_mps_InG = result.impact.ball_velocity_InG;
    start.spin_radps_InG = result.impact.ball_spin_InG;
    result.flight = ballflight::fly(setup.flight, start);
    if (result.flight.landed) result.runout = ballflight::runOut(setup.flight, result.flight);
    result.flown = true;
  }
  if (setup.stop_at_impact) return true;
  if (result.strike_on_face) applyImpulseToHead(g, s, result.impact);
  return false;
}

Vec3 DriveInProgress::ballCentreAt(double t_s) const {
  const auto& path = result.flight.trajectory;
  if (!result.flown || t_s <= result.impact_time_s || path.empty()) return p_GBall;
  const double tau = t_s - result.impact_time_s;  // flight clock starts at impact
  for (size_t i = 1; i < path.size(); ++i) {
    if (path[i].time_s >= tau) {
      const double f = (tau - path[i - 1].time_s) / (path[i].time_s - path[i - 1].time_s);
      return path[i - 1].position_m_InG * (1.0 - f) + path[i].position_m_InG * f;
    }
  }
  return path.back().position_m_InG;
}

const char* strikeOutcome(const DriveResult& r) {
  if (!r.impact_found) return "missed";
  return r.flown ? "face" : "off_face";
}

DriveResult simulateDrive(const DriveSetup& setup, const DriveAtAddress& rig,
                          const DriveObservers& observers) {
  const auto wall0 = std::chrono::steady_clock::now();
  DriveInProgress run(setup, rig);
  DriveResult& r = run.result;
  golfer::SwingEvent contact;
  contact.name = "clubface-ball contact";
  contact.direction = golfer::SwingEvent::Direction::Falling;
  contact.earliest_s = golfer::downswingStart_s(setup.schedule);
  contact.localisation_window_s = 1e-6;
  contact.witness = [&run](const golfer::GolferSystem& g, const SimTK::State& s) {
    return run.witness(g, s);
  };
  contact.on_event = [&run](const golfer::GolferSystem& g, SimTK::State& s) {
    return run.onContact(g, s);
  };
  golfer::GolferSystem system(setup.golfer, *rig.club, rig.pose, setup.schedule, setup.swing,
                              {contact});
  golfer::FeasibilityMonitor monitor(system, ballWindow(setup, rig), contact.earliest_s);
  ShaftSampler shaft(system, setup.club.head);
  const auto on_step = [&](const golfer::GolferSystem& g, const SimTK::State& s) {
    monitor.observe(g, s);
    shaft.observeStep(s);
    return false;
  };
  const auto on_sample = [&](const golfer::GolferSystem& g, const SimTK::State& s) {
    shaft.sample(s);
    if (observers.on_swing_sample)
      observers.on_swing_sample(g, s, run.ballCentreAt(s.getTime()),
                                run.result.flown ? &run.result.flight : nullptr);
  };
  const auto finish = [&] {
    swingTableInGolfUnits(r.swing);
    shaft.appendColumns(r.swing);
    r.feasibility = monitor.report();
    r.shaft_range = shaft.worstRange();
    r.shaft_extremes = shaft.extremes();
    r.simulated_time_s = r.swing.stopped_at_s >= 0 ? r.swing.stopped_at_s : setup.swing.duration_s;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  try {
    r.swing = golfer::simulateSwing(system, on_step, on_sample);
  } catch (golfer::IntegrationFailure& failure) {
    r.swing = std::move(failure.partial);
    finish();
    throw DriveFailure(failure.what(), failure.time_s, std::move(r));
  }
  finish();
  // A carry is only a carry once the ball is down (the flight task refuses
  // the same).
  if (r.flown && !r.flight.landed)
    throw InputError("flight: key 'flight.max_flight_time_s': the ball is still in the air after " +
                     std::to_string(setup.flight.integrator.max_flight_time_s) +
                     " s; give a longer max_flight_time_s");
  return r;
}

}  // namespace golfdrive::scenarios
