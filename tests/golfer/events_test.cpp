// Swing events (Simbody triggered events) and reusing one golfer system for
// many swings: the event is localised to its window, agrees with the
// independent ball-plane crossing of the swing loop, can end the swing, and
// a reused system reproduces a fresh one exactly.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>

#include "golfer/golfer.h"
#include "shaft/shaft.h"
#include "../common/default_golfer.h"

namespace golfdrive::golfer {
namespace {

const shaft::RigidClub& club() { return test_support::defaultRigidClub(); }
const AddressPose& address() { return test_support::defaultAddress(); }

SwingSettings quietSettings() {
  SwingSettings s;
  s.sample_interval_s = -1.0;  // no CSV rows: only events and crossings
  return s;
}

// The face centre crossing its address X plane toward the target after the
// downswing starts: the same instant SwingResult::crossing finds by Hermite
// interpolation between steps.
struct PlaneEvent {
  double address_x_m = 0.0;
  std::vector<double> times_s, witness_m, speed_mps;
  SwingEvent event(double earliest_s, bool stop) {
    SwingEvent e;
    e.name = "ball plane";
    e.direction = SwingEvent::Direction::Rising;
    e.earliest_s = earliest_s;
    e.witness = [this](const GolferSystem& g, const SimTK::State& s) {
      return g.faceCentreInGround(s).x - address_x_m;
    };
    e.on_event = [this, stop](const GolferSystem& g, SimTK::State& s) {
      times_s.push_back(s.getTime());
      witness_m.push_back(g.faceCentreInGround(s).x - address_x_m);
      speed_mps.push_back(norm(g.faceVelocityInGround(s)));
      return stop;
    };
    return e;
  }
};

TEST(SwingEvents, LocalisedToTheWindowAndAgreeingWithTheCrossing) {
  const ActivationSchedule schedule;
  PlaneEvent plane;
  plane.address_x_m = address().p_GFaceCentre_m.x;
  const double downswing = schedule.shoulder_ds_on_s;
  const SwingResult r = simulateSwing(GolferParams{}, club(), address(), schedule, quietSettings(),
                                      {}, {plane.event(downswing, false)});
  ASSERT_TRUE(r.crossing.found);
  // The Table 4.4 swing passes the plane once after the downswing starts
  // (and once more on the way back only after 1.2 s, if at all).
  ASSERT_GE(plane.times_s.size(), 1u);
  EXPECT_LT(r.stopped_at_s, 0.0);  // a handler returning false does not stop the swing
  // Localised within 1 µs: the witness is at most speed × 1 µs past zero.
  EXPECT_GE(plane.witness_m[0], 0.0);
  EXPECT_LE(plane.witness_m[0], plane.speed_mps[0] * 1e-6 * 1.01);
  // The swing loop's crossing interpolates a cubic between steps of the
  // 1e-4-accuracy integrator: it agrees to a few µs, not better.
  EXPECT_NEAR(plane.times_s[0], r.crossing.time_s, 2e-5);
  EXPECT_NEAR(plane.speed_mps[0], r.crossing.speed_mps, 1e-3 * r.crossing.speed_mps);
}

TEST(SwingEvents, AHandlerCanEndTheSwing) {
  const ActivationSchedule schedule;
  PlaneEvent plane;
  plane.address_x_m = address().p_GFaceCentre_m.x;
  const SwingResult r = simulateSwing(GolferParams{}, club(), address(), schedule, quietSettings(),
                                      {}, {plane.event(schedule.shoulder_ds_on_s, true)});
  ASSERT_EQ(plane.times_s.size(), 1u);
  EXPECT_DOUBLE_EQ(r.stopped_at_s, plane.times_s[0]);
  EXPECT_LT(r.stopped_at_s, quietSettings().duration_s);
}

TEST(SwingEvents, EventsBeforeTheEarliestTimeAreIgnored) {
  PlaneEvent plane;
  plane.address_x_m = address().p_GFaceCentre_m.x;
  // Earliest after the swing: nothing is handed over.
  simulateSwing(GolferParams{}, club(), address(), ActivationSchedule{}, quietSettings(), {},
                {plane.event(5.0, true)});
  EXPECT_TRUE(plane.times_s.empty());
}

TEST(ReusedSystem, ASecondScheduleOnOneSystemMatchesAFreshSystem) {
  ActivationSchedule other;
  other.wrist_ds_on_s += 0.02;
  other.lead_ratio_ds = 0.8;
  GolferSystem reused(GolferParams{}, club(), address(), ActivationSchedule{}, quietSettings());
  const SwingResult first = simulateSwing(reused);
  reused.setSchedule(other);
  const SwingResult second = simulateSwing(reused);
  const SwingResult fresh =
      simulateSwing(GolferParams{}, club(), address(), other, quietSettings());
  ASSERT_TRUE(second.crossing.found && fresh.crossing.found);
  // Same system, same start state, same arithmetic: bit for bit.
  EXPECT_EQ(second.crossing.time_s, fresh.crossing.time_s);
  EXPECT_EQ(second.crossing.speed_mps, fresh.crossing.speed_mps);
  EXPECT_EQ(second.steps, fresh.steps);
  // And the schedule change did change the swing.
  EXPECT_NE(first.crossing.speed_mps, second.crossing.speed_mps);
}

TEST(HeadState, CgStationMovesWithTheFaceCentreAsARigidBody) {
  GolferSystem g(GolferParams{}, club(), address(), ActivationSchedule{}, quietSettings());
  SimTK::State s = g.state();
  g.system().realize(s, SimTK::Stage::Velocity);
  const impact::Clubhead head;
  const impact::HeadState h = g.headState(s, head.p_HCg_InH);
  // CG = face centre + R_GH · p_HCg (frame H's definition in impact.h).
  const Vec3 p = g.faceCentreInGround(s) + h.R_GH.apply(head.p_HCg_InH);
  EXPECT_NEAR(norm(p - h.p_GCg), 0.0, 1e-12);
  // At address (at rest) nothing moves.
  EXPECT_NEAR(norm(h.v_GCg_InG), 0.0, 1e-12);
  // R_GH is a rotation.
  EXPECT_NEAR(dot(h.R_GH.x, h.R_GH.y), 0.0, 1e-12);
  EXPECT_NEAR(norm(cross(h.R_GH.x, h.R_GH.y) - h.R_GH.z), 0.0, 1e-12);
}

}  // namespace
}  // namespace golfdrive::golfer
