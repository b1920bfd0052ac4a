// The full drive: the impact event finds the first clubface-ball contact
// to within 1 µs, the strike sits where the ball was placed on the face,
// the launch obeys the impact's physics, the ball's impulse on the club
// does exactly the work an impulse does, and a swing that misses the ball
// is reported as a miss with no numbers made up.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "scenarios/drive/drive.h"
#include "scenarios/drive/drive_internal.h"
#include "scenarios/config/scenario.h"

namespace golfdrive::scenarios {
namespace {

DriveSetup rigidSetup() {
  DriveSetup d;
  d.club_model = "rigid";
  d.swing.sample_interval_s = 0.002;
  d.flight.integrator.sample_interval_s = 0.01;
  return d;
}

const DriveAtAddress& rig() {
  static const DriveAtAddress r = prepareDrive(rigidSetup());
  return r;
}

// The face centre crossing its address X plane toward the target.
golfer::SwingEvent ballPlaneEvent() {
  golfer::SwingEvent plane;
  plane.direction = golfer::SwingEvent::Direction::Rising;
  plane.earliest_s = golfer::downswingStart_s(rigidSetup().schedule);
  const double x0 = rig().pose.p_GFaceCentre_m.x;
  plane.witness = [x0](const golfer::GolferSystem& g, const SimTK::State& s) {
    return g.faceCentreInGround(s).x - x0;
  };
  return plane;
}

// Where the face centre is, which way the face points and how fast the
// face moves when the Table 4.4 downswing crosses the address X plane.
struct FaceAtPlane {
  double time_s = 0;
  Vec3 p_face, n_face, v_face;
};

const FaceAtPlane& faceAtPlane() {
  static const FaceAtPlane f = [] {
    FaceAtPlane out;
    const DriveSetup d = rigidSetup();
    const impact::Clubhead head = d.club.head;
    golfer::SwingEvent plane = ballPlaneEvent();
    plane.on_event = [&](const golfer::GolferSystem& g, SimTK::State& s) {
      out.time_s = s.getTime();
      out.p_face = g.faceCentreInGround(s);
      out.v_face = g.faceVelocityInGround(s);
      out.n_face = impact::faceCentreNormal(head, g.headRotation(s));
      return true;
    };
    golfer::SwingSettings quiet = d.swing;
    quiet.sample_interval_s = -1;
    golfer::simulateSwing(d.golfer, *rig().club, rig().pose, d.schedule, quiet, {}, {plane});
    return out;
  }();
  return f;
}

// A ball hung 2 mm ahead of the face centre along the face normal at the
// plane crossing: the face must reach it a fraction of a millisecond later.
DriveResult strikeBallInThePath(bool stop_at_impact) {
  DriveSetup d = rigidSetup();
  d.stop_at_impact = stop_at_impact;
  DriveAtAddress r = prepareDrive(d);
  const FaceAtPlane& f = faceAtPlane();
  r.p_GBallCentre_m = f.p_face + f.n_face * (d.flight.ball.radius_m() + 0.002);
  return simulateDrive(d, r);
}

TEST(ImpactEvent, FindsTheFirstContactWithinOneMicrosecond) {
  const DriveResult r = strikeBallInThePath(true);
  ASSERT_TRUE(r.impact_found);
  ASSERT_TRUE(r.strike_on_face);
  const FaceAtPlane& f = faceAtPlane();
  const double speed = norm(f.v_face);
  // The face closes 2 mm at its approach speed along the normal.
  const double approach_mps = dot(f.v_face, f.n_face);
  ASSERT_GT(approach_mps, 5.0);
  EXPECT_NEAR(r.impact_time_s - f.time_s, 0.002 / approach_mps, 0.2 * 0.002 / approach_mps);
  // Localised to 1 µs: the gap is within one microsecond of face travel.
  EXPECT_LE(std::abs(r.impact_gap_m), speed * 1e-6 * 1.01);
  EXPECT_DOUBLE_EQ(r.swing.stopped_at_s, r.impact_time_s);
  // Hung on the face normal through the centre: struck near the centre
  // (the face also slides sideways over the 2 mm, by path minus face).
  EXPECT_LT(std::abs(r.impact.toe_m), 0.005);
  EXPECT_LT(std::abs(r.impact.up_m), 0.005);
}

TEST(ImpactEvent, LaunchFollowsTheImpactPhysics) {
  const DriveResult r = strikeBallInThePath(true);
  ASSERT_TRUE(r.flown);
  const double v_head = r.delivery.clubhead_speed_mps;
  const double v_ball = r.impact.launch.ball_speed_mps;
  // Along the face normal a free head gives the ball (1 + e) M / (M + m)
  // of the approach speed: 1.83 · 0.2045 / 0.2504 = 1.49 with the CG on
  // the normal; the CG's 3 mm offsets and the head's rotation lower the
  // effective mass a little, never raise it. (This oblique, 43° swing
  // path puts the overall smash factor near 1.1.)
  const Vec3 n = r.impact.n_contact_InG;
  const double v_n = dot(faceAtPlane().v_face, faceAtPlane().n_face);
  const double ratio = dot(r.impact.ball_velocity_InG, n) / v_n;
  EXPECT_GT(ratio, 1.40);
  EXPECT_LT(ratio, 1.50);
  EXPECT_LT(v_ball / v_head, 1.50);
  // The flight lands downrange.
  // The ball leaves between the face normal and the head's path.
  const Vec3 dir = r.impact.ball_velocity_InG * (1.0 / v_ball);
  const Vec3 path = faceAtPlane().v_face * (1.0 / norm(faceAtPlane().v_face));
  EXPECT_GT(dot(dir, n), dot(path, n) - 1e-9);
  EXPECT_TRUE(r.flight.landed);
  EXPECT_GT(r.flight.carry_m, 0.0);
  // Delivery angles: the face normal's elevation is the dynamic loft.
  EXPECT_NEAR(std::sin(r.delivery.dynamic_loft_rad), faceAtPlane().n_face.y, 0.02);
}

TEST(ImpactEvent, FollowThroughCarriesOnWithTheBallsImpulse) {
  const DriveResult stop = strikeBallInThePath(true);
  const DriveResult on = strikeBallInThePath(false);
  ASSERT_TRUE(on.impact_found);
  // Same event, same impact; the swing then runs to its end.
  EXPECT_NEAR(on.impact_time_s, stop.impact_time_s, 1e-9);
  EXPECT_NEAR(on.impact.launch.ball_speed_mps, stop.impact.launch.ball_speed_mps, 1e-6);
  EXPECT_LT(on.swing.stopped_at_s, 0.0);
  EXPECT_NEAR(on.simulated_time_s, rigidSetup().swing.duration_s, 1e-12);
  EXPECT_LT(on.swing.max_loop_error_m, 1e-6);  // the loop stays closed through the impulse
}

TEST(ImpactImpulse, DoesTheWorkOfAnImpulseAndKeepsTheLoopClosed) {
  // An impulsive force J at a point does work J·(v⁻ + v⁺)/2 on a system of
  // rigid bodies with workless constraints (the mean of the point's
  // velocities before and after): the kinetic energy must change by that.
  const DriveSetup d = rigidSetup();
  SimTK::State s;
  golfer::SwingEvent plane = ballPlaneEvent();
  plane.on_event = [&s](const golfer::GolferSystem&, SimTK::State& st) {
    s = st;  // the state at the ball plane, mid-downswing
    return true;
  };
  golfer::GolferSystem mid(d.golfer, *rig().club, rig().pose, d.schedule, d.swing, {plane});
  golfer::simulateSwing(mid);
  ASSERT_GT(s.getTime(), 0.5);
  const SimTK::MultibodySystem& sys = mid.system();
  sys.realize(s, SimTK::Stage::Velocity);
  impact::ImpactResult blow;
  blow.p_GContact = mid.faceCentreInGround(s);
  blow.impulse_on_ball_InG = Vec3{2.0, 0.3, -0.4};  // N·s, a drive's order of magnitude
  const SimTK::MobilizedBody& head = mid.club().head;
  const SimTK::Vec3 station = head.findStationAtGroundPoint(s, shaft::toSimTK(blow.p_GContact));
  const SimTK::Vec3 v_before = head.findStationVelocityInGround(s, station);
  const double ke_before = sys.calcKineticEnergy(s);
  applyImpulseToHead(mid, s, blow);
  const SimTK::Vec3 v_after = head.findStationVelocityInGround(s, station);
  const double ke_after = sys.calcKineticEnergy(s);
  const SimTK::Vec3 J_on_head = -shaft::toSimTK(blow.impulse_on_ball_InG);
  const double work = ~J_on_head * (0.5 * (v_before + v_after));
  EXPECT_NEAR(ke_after - ke_before, work, 1e-9 * std::abs(work) + 1e-12);
  EXPECT_LT(work, 0.0);  // the ball takes energy from the club
  // Velocity constraints still hold (the trail hand moves with the grip).
  EXPECT_LT(s.getUErr().normInf(), 1e-9);
}

TEST(Miss, TheTable44SwingMissesAndSaysSo) {
  // This model's Table 4.4 swing passes the ball half a metre inside it
  // (docs/golfer.md): nothing is struck, nothing is flown.
  DriveSetup d = rigidSetup();
  d.stop_at_impact = false;
  const DriveResult r = simulateDrive(d, rig());
  EXPECT_FALSE(r.impact_found);
  EXPECT_FALSE(r.flown);
  EXPECT_GT(r.feasibility.min_window_distance_m, 0.3);
  ASSERT_FALSE(r.swing.rows.empty());
  // Every swing row carries the shaft columns (zero deflection for a rigid club).
  EXPECT_EQ(r.swing.columns.back(), "shaft_within_valid_range");
  EXPECT_TRUE(r.shaft_range.within_valid_range);  // a rigid club always is
  EXPECT_EQ(r.swing.rows.front().size(), r.swing.columns.size());
  // (within round-off of the undeformed club's own geometry)
  EXPECT_NEAR(r.swing.rows.back()[r.swing.columns.size() - 3], 0.0, 1e-9);
}

// `golfdrive window` finds where the optimiser's cost imposed its impact:
// there a ball touching the face centre sits at its teed height. The
// nominal drive carries the offsets it reports, so its real impact event
// strikes the face centre: the same point of the same swing, met by two
// different routes (the witness event here, the contact event there).
TEST(WindowPoints, TeeTheBallWhereTheCostImposedItsCentreFaceImpact) {
  const Scenario s = embeddedDefaultScenario();
  const DriveAtAddress r = prepareDrive(s.drive);
  const std::vector<WindowPoint> points = findWindowPoints(s.drive, r);
  ASSERT_FALSE(points.empty());
  const WindowPoint& w = points.front();
  EXPECT_LT(std::abs(w.ball_height_error_m), 1e-4);  // located to the event's 1 µs
  // The file's offsets are the window's, printed to 0.1 mm.
  EXPECT_NEAR(s.drive.tee.ball_x_offset_m, w.ball_x_offset_m, 6e-5);
  EXPECT_NEAR(s.drive.tee.ball_z_offset_m, w.ball_z_offset_m, 6e-5);
  DriveSetup d = s.drive;
  d.stop_at_impact = true;
  const DriveResult hit = simulateDrive(d, r);
  ASSERT_TRUE(hit.impact_found);
  // Within 1 mm of the face centre and 1 ms of the window point: the
  // drive's integrator (2 ms samples) steps differently from the window's.
  EXPECT_LT(std::abs(hit.impact.toe_m), 1e-3);
  EXPECT_LT(std::abs(hit.impact.up_m), 1e-3);
  EXPECT_NEAR(hit.impact_time_s, w.time_s, 1e-3);
}

// The nominal schedule (found on a rigid club) swung with the flexible A1
// leaves the element's valid range in the takeaway (docs/shaft.md): the
// drive says when, by how much, and its extremes are those of the swing
// table's own deflection columns at the reported times.
TEST(ShaftHistory, ExtremesAndTheRangeExitComeFromTheSwingsDeflections) {
  Scenario s = embeddedDefaultScenario();
  s.drive.club_model = "flexible";
  const DriveAtAddress r = prepareDrive(s.drive);
  const DriveResult d = simulateDrive(s.drive, r);
  EXPECT_FALSE(d.shaft_range.within_valid_range);
  EXPECT_GT(d.shaft_range.fraction_of_range, 1.0);
  const DriveResult::ShaftExtremes& e = d.shaft_extremes;
  EXPECT_GT(e.left_range_at_s, 0.0);
  EXPECT_LT(e.left_range_at_s, d.impact_time_s);
  const auto column = [&](const char* name) {
    const auto it = std::find(d.swing.columns.begin(), d.swing.columns.end(), name);
    EXPECT_NE(it, d.swing.columns.end()) << name;
    return static_cast<std::size_t>(it - d.swing.columns.begin());
  };
  const std::size_t t = column("time_s"), lead = column("shaft_lead_mm"), toe = column("shaft_toe_down_mm");
  double max_lag_mm = 0.0, lag_time_s = 0.0, max_toe_down_mm = 0.0;
  for (const auto& row : d.swing.rows) {
    if (-row[lead] > max_lag_mm) {
      max_lag_mm = -row[lead];
      lag_time_s = row[t];
    }
    max_toe_down_mm = std::max(max_toe_down_mm, row[toe]);
  }
  EXPECT_NEAR(units::mToMm(e.max_lag_m), max_lag_mm, 1e-9);
  EXPECT_NEAR(e.max_lag_time_s, lag_time_s, 1e-12);
  EXPECT_NEAR(units::mToMm(e.max_toe_down_m), max_toe_down_mm, 1e-9);
}

}  // namespace
}  // namespace golfdrive::scenarios
