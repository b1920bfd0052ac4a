// The Simbody golfer: joint conventions in space, generator directions,
// loop closure, the power balance and the reference swing.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cstdio>

#include "core/input_error.h"
#include "core/units.h"
#include "golfer/golfer.h"
#include "golfer/skeleton.h"
#include "shaft/shaft.h"
#include "../common/default_golfer.h"

namespace golfdrive::golfer {
namespace {

const shaft::RigidClub& club() { return test_support::defaultRigidClub(); }
const AddressPose& address() { return test_support::defaultAddress(); }

// Ground position of a hand's grip point and its orientation for q.
SimTK::Transform handPose(const std::array<double, kNumCoords>& q, BodyIndex hand) {
  const Skeleton s = buildSkeleton(Anthropometry{}, Adjustments{});
  return forwardKinematics(s, q)[hand];
}

TEST(JointConventions, SignsMeanWhatTheTableSays) {
  Anthropometry upright;
  upright.torso_forward_tilt_rad = upright.torso_side_tilt_rad = 0;
  const Skeleton s = buildSkeleton(upright, Adjustments{});
  const auto at = [&](Coord c, double v, BodyIndex b) {
    std::array<double, kNumCoords> q{};
    q[c] = v;
    return forwardKinematics(s, q)[b];
  };
  const auto hand = [&](Coord c, double v, BodyIndex b) { return at(c, v, b) * s.p_LeadHand_Grip; };
  // Zero pose: arms hang at the sides, lead on the target (+X) side.
  EXPECT_GT(hand(kPelvisX, 0, kLeadHand)[0], 0.1);
  EXPECT_LT(hand(kPelvisX, 0, kTrailHand)[0], -0.1);
  // Flexion (-) raises each arm forward, toward the ball (+Z).
  EXPECT_GT(hand(kLeadShoulderFlexExt, -0.5, kLeadHand)[2], 0.2);
  EXPECT_GT(hand(kTrailShoulderFlexExt, -0.5, kTrailHand)[2], 0.2);
  // Abduction (+) takes each arm away from the midline, mirrored.
  const double lead0 = hand(kPelvisX, 0, kLeadHand)[0], trail0 = hand(kPelvisX, 0, kTrailHand)[0];
  EXPECT_GT(hand(kLeadShoulderAddAbd, 0.3, kLeadHand)[0], lead0 + 0.1);
  EXPECT_LT(hand(kTrailShoulderAddAbd, 0.3, kTrailHand)[0], trail0 - 0.1);
  // Elbow flexion (-) brings the trail hand forward and up.
  const SimTK::Vec3 bent = hand(kTrailElbowFlexExt, -1.5, kTrailHand);
  EXPECT_GT(bent[2], 0.2);
  EXPECT_GT(bent[1], hand(kPelvisX, 0, kTrailHand)[1] + 0.2);
  // Trunk rotations (+) turn the chest (+z) toward the target (+X).
  EXPECT_GT(at(kPelvisRotation, 0.5, kPelvis).R().z()[0], 0.4);
  EXPECT_GT(at(kTorsoRotation, 0.5, kTorso).R().z()[0], 0.4);
  // Radial deviation (+) moves each hand toward its thumb (+z at zero).
  EXPECT_GT(hand(kLeadWristUlnRad, 0.5, kLeadHand)[2], 0.02);
  EXPECT_GT(hand(kTrailWristUlnRad, 0.5, kTrailHand)[2], 0.02);
  // Pronation (+) turns each palm (lead -x, trail +x at zero) backward (-Z).
  EXPECT_LT((-at(kLeadForearmProSup, 0.5, kLeadHand).R().x())[2], -0.4);
  EXPECT_LT(at(kTrailForearmProSup, 0.5, kTrailHand).R().x()[2], -0.4);
  // Trail wrist flexion (-) bends the hand toward its palm (+X).
  EXPECT_GT(hand(kTrailWristFlexExt, -0.5, kTrailHand)[0], trail0 + 0.02);
  // The fixed torso tilts lean the default torso toward the ball and away
  // from the target.
  const SimTK::Vec3 up = handPose({}, kTorso).R().y();
  EXPECT_NEAR(std::asin(up[2]), 0.61, 0.1);
  EXPECT_LT(up[0], -0.1);
}

TEST(Generators, EachAcceleratesItsJointInTheDocumentedDirectionFromRest) {
  // Open loop, no gravity, at rest at address: switching on one generator
  // changes its coordinate's acceleration by M^-1 e_i tau, whose i-th
  // component has tau's sign (M is positive definite).
  SwingSettings open;
  open.close_loop = false;
  open.gravity = false;
  ActivationSchedule none;
  for (double* t : {&none.pelvis_bs_off_s, &none.torso_bs_off_s, &none.shoulder_bs_off_s})
    *t = 0.0;  // backswing generators that start at 0 switch off at once
  for (double* t : {&none.pelvis_ds_off_s, &none.torso_ds_off_s, &none.shoulder_ds_on_s,
                    &none.shoulder_ds_off_s, &none.elbow_bs_on_s, &none.elbow_bs_off_s,
                    &none.elbow_ds_on_s, &none.elbow_ds_off_s, &none.forearm_bs_on_s,
                    &none.forearm_bs_off_s, &none.forearm_ds_on_s, &none.forearm_ds_off_s,
                    &none.wrist_bs_on_s, &none.wrist_bs_off_s, &none.wrist_ds_on_s,
                    &none.wrist_ds_off_s, &none.pelvis_mfg_on_s, &none.pelvis_mfg_off_s})
    *t = 9.0;
  none.pelvis_ds_off_s = 0.0;  // downswing generators that start at backswing-off
  none.torso_ds_off_s = 0.0;
  none.pelvis_mfg_on_s = 0.0;  // slider free from the start; its MFG switched on below
  none.pelvis_mfg_off_s = 0.0;
  const std::array<double, kNumCoords> u{};
  const double t = 0.5;
  GolferSystem base(GolferParams{}, club(), address(), none, open);
  const auto a0 = base.accelerations(t, address().q, u);

  struct Case {
    const char* what;
    Coord coord;
    std::function<void(ActivationSchedule&)> on;
    double expected_sign;
  };
  const int ds_lead_flex = jointTable()[kLeadShoulderFlexExt].downswing_sign;
  std::vector<Case> cases{
      {"pelvis downswing", kPelvisRotation, [](ActivationSchedule& s) { s.pelvis_ds_off_s = 5; }, 1},
      {"torso downswing", kTorsoRotation, [](ActivationSchedule& s) { s.torso_ds_off_s = 5; }, 1},
      {"pelvis MFG", kPelvisX, [](ActivationSchedule& s) { s.pelvis_mfg_off_s = 5; }, 1},
      {"trail elbow downswing", kTrailElbowFlexExt,
       [](ActivationSchedule& s) { s.elbow_bs_on_s = s.elbow_bs_off_s = s.elbow_ds_on_s = 0; s.elbow_ds_off_s = 5; },
       double(jointTable()[kTrailElbowFlexExt].downswing_sign)},
      {"trail elbow backswing", kTrailElbowFlexExt,
       [](ActivationSchedule& s) { s.elbow_bs_on_s = 0; s.elbow_bs_off_s = 5; s.elbow_ds_on_s = 5; s.elbow_ds_off_s = 5; },
       -double(jointTable()[kTrailElbowFlexExt].downswing_sign)},
      {"lead forearm downswing", kLeadForearmProSup,
       [](ActivationSchedule& s) { s.forearm_bs_on_s = s.forearm_bs_off_s = s.forearm_ds_on_s = 0; s.forearm_ds_off_s = 5; },
       double(jointTable()[kLeadForearmProSup].downswing_sign)},
      {"lead wrist downswing", kLeadWristUlnRad,
       [](ActivationSchedule& s) { s.wrist_bs_on_s = s.wrist_bs_off_s = s.wrist_ds_on_s = 0; s.wrist_ds_off_s = 5; },
       double(jointTable()[kLeadWristUlnRad].downswing_sign)},
      {"trail wrist backswing", kTrailWristUlnRad,
       [](ActivationSchedule& s) { s.wrist_bs_on_s = 0; s.wrist_bs_off_s = 5; s.wrist_ds_on_s = 5; s.wrist_ds_off_s = 5; },
       -double(jointTable()[kTrailWristUlnRad].downswing_sign)},
      {"lead shoulder flexion downswing", kLeadShoulderFlexExt,
       [](ActivationSchedule& s) { s.shoulder_ds_on_s = 0; s.shoulder_ds_off_s = 5; }, double(ds_lead_flex)},
      {"trail shoulder add/abd downswing", kTrailShoulderAddAbd,
       [](ActivationSchedule& s) { s.shoulder_ds_on_s = 0; s.shoulder_ds_off_s = 5; },
       double(jointTable()[kTrailShoulderAddAbd].downswing_sign)},
      {"lead shoulder add/abd backswing", kLeadShoulderAddAbd,
       [](ActivationSchedule& s) { s.shoulder_bs_off_s = 5; },
       -double(jointTable()[kLeadShoulderAddAbd].downswing_sign)},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    ActivationSchedule s = none;
    c.on(s);
    GolferSystem g(GolferParams{}, club(), address(), s, open);
    const auto a = g.accelerations(t, address().q, u);
    EXPECT_GT(c.expected_sign * (a[c.coord] - a0[c.coord]), 1.0);
  }
}

TEST(ClosedLoop, SevenDegreesOfFreedomAndClosedAtAddress) {
  GolferSystem g(GolferParams{}, club(), address(), ActivationSchedule{}, SwingSettings{});
  const SimTK::SimbodyMatterSubsystem& matter = g.system().getMatterSubsystem();
  // 13 mobilities, 6 weld equations: 7 degrees of freedom.
  EXPECT_EQ(g.state().getNU(), 13);
  EXPECT_EQ(g.state().getNQErr(), 6);
  EXPECT_LE(g.loopError(), 1e-9);
  // Mass: the modelled fraction of the golfer plus the club.
  EXPECT_NEAR(matter.calcSystemMass(g.state()), 0.6028 * 73.0 + club().massPropertiesInK().getMass(), 1e-9);
}

struct ReferenceSwing {
  SwingResult r;
  ReferenceSwing() {
    SwingSettings s;
    s.sample_interval_s = 0.001;
    r = simulateSwing(GolferParams{}, club(), address(), ActivationSchedule{}, s);
  }
};
const SwingResult& referenceSwing() {
  static const ReferenceSwing s;
  return s.r;
}

int column(const SwingResult& r, const std::string& name) {
  for (size_t i = 0; i < r.columns.size(); ++i)
    if (r.columns[i] == name) return int(i);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(Swing, LoopStaysClosedAndPowerBalances) {
  const SwingResult& r = referenceSwing();
  // Loop-closure tolerance 1e-7 m (SwingSettings); the issue asks <= 1e-6.
  EXPECT_LE(r.max_loop_error_m, 1e-6);
  // Active + passive work = change in KE + PE (the passive work includes
  // the joint damping and the pelvis damper, i.e. all dissipation). The
  // work is integrated with the state, so the balance is as good as the
  // integration: well inside the 1 % asked.
  EXPECT_LT(r.powerBalanceError(), 0.01);
  EXPECT_GT(r.active_work_J, 100.0);   // the muscles do the work of a swing
  EXPECT_LT(r.passive_work_J, 0.0);    // damping and stretched tissue absorb
  std::printf("  power balance: dE = %.2f J, active %.2f J, passive %.2f J, relative error %.1e\n",
              r.energy_end_J - r.energy_start_J, r.active_work_J, r.passive_work_J,
              r.powerBalanceError());
  // Every CSV row: loop error within tolerance; energy columns consistent.
  const int loop = column(r, "loop_error_m");
  for (const auto& row : r.rows) EXPECT_LE(row[loop], 1e-6);
}

TEST(Swing, ReferenceScheduleMakesACompleteSwing) {
  const SwingResult& r = referenceSwing();
  const int fx = column(r, "face_x_m"), fy = column(r, "face_y_m");
  double min_x = 1e9, max_y = -1e9;
  for (const auto& row : r.rows) {
    min_x = std::min(min_x, row[fx]);
    max_y = std::max(max_y, row[fy]);
  }
  const double x0 = r.rows.front()[fx];
  // Backswing: the head goes well back from the ball and up to a top.
  EXPECT_LT(min_x, x0 - 0.8);
  EXPECT_GT(max_y, 1.5);
  EXPECT_GT(r.top_of_backswing_s, 0.4);
  EXPECT_LT(r.top_of_backswing_s, 1.0);
  // Downswing: back through the ball's plane, after the top, toward the ball.
  ASSERT_TRUE(r.crossing.found);
  EXPECT_GT(r.crossing.time_s, r.top_of_backswing_s);
  EXPECT_LT(r.crossing.time_s, 1.2);
  EXPECT_GT(units::mpsToMph(r.crossing.speed_mps), 30.0);
  std::printf("  reference schedule: top %.3f s; ball plane at %.3f s, %.1f mph, %.0f mm high, "
              "%.0f mm toward the ball; peak %.1f mph\n",
              r.top_of_backswing_s, r.crossing.time_s, units::mpsToMph(r.crossing.speed_mps),
              1e3 * r.crossing.dy_m, 1e3 * r.crossing.dz_m, units::mpsToMph(r.peak_clubhead_speed_mps));
}

TEST(Swing, PelvisShiftsAbout50mmInTheDownswingWithoutAnImpulse) {
  const SwingResult& r = referenceSwing();
  const double shift = r.pelvis_x_at_crossing_m - r.pelvis_x_at_top_m;
  // Thesis Sec. 3.1.3: 51.2 +- 35.4 mm from the top to impact (elite golfers);
  // the stiffness and damping are tuned for about 50 mm with Table 4.4.
  EXPECT_GT(shift, 0.035);
  EXPECT_LT(shift, 0.075);
  // Held on its slider until the MFG starts, then released from rest: its
  // speed grows from zero at a finite acceleration (the arms' and trunk's
  // reaction, below 10 m/s^2), with no jump an impulse would cause.
  const int x = column(r, "pelvis_x_m"), v = column(r, "pelvis_x_mps");
  const double t_on = ActivationSchedule{}.pelvis_mfg_on_s;
  for (const auto& row : r.rows) {
    if (row[0] < t_on) EXPECT_EQ(row[x], 0.0);
    if (row[0] >= t_on && row[0] < t_on + 0.01) EXPECT_LE(std::abs(row[v]), 10.0 * (row[0] - t_on) + 1e-9);
  }
}

}  // namespace
}  // namespace golfdrive::golfer

namespace golfdrive::golfer {
namespace {

TEST(Swing, ClubheadSpeedConvergesWithIntegratorAccuracy) {
  // The default accuracy (1e-4) must reproduce the clubhead speed at the
  // ball plane of a tight run (1e-7) to 0.1 mph, the benchmark's criterion,
  // and the crossing time to 0.1 ms.
  SwingSettings loose, tight;
  loose.sample_interval_s = tight.sample_interval_s = -1;
  tight.accuracy = 1e-7;
  const SwingResult a = simulateSwing(GolferParams{}, club(), address(), ActivationSchedule{}, loose);
  const SwingResult b = simulateSwing(GolferParams{}, club(), address(), ActivationSchedule{}, tight);
  ASSERT_TRUE(a.crossing.found && b.crossing.found);
  EXPECT_NEAR(units::mpsToMph(a.crossing.speed_mps), units::mpsToMph(b.crossing.speed_mps), 0.1);
  EXPECT_NEAR(a.crossing.time_s, b.crossing.time_s, 1e-4);
  EXPECT_GT(b.steps, 2 * a.steps);  // the tight run really is a different integration
}

TEST(Swing, WithoutMusclesGravityAloneConservesEnergy) {
  // No generators, no passive tissue, no damping: the golfer falls from
  // address under gravity with the loop closed; KE + PE stays constant to
  // integrator accuracy and no work is counted.
  GolferParams g;
  g.muscles.pelvis_torque_Nm = g.muscles.torso_torque_Nm = g.muscles.shoulder_total_torque_Nm = 0;
  g.muscles.elbow_torque_Nm = g.muscles.forearm_torque_Nm = g.muscles.wrist_torque_Nm = 0;
  g.muscles.pelvis_force_N = 0;
  g.muscles.damping_Nms_per_rad = 0;
  g.muscles.pelvis_stiffness_N_per_m = g.muscles.pelvis_damping_Ns_per_m = 0;
  for (auto& p : g.muscles.passive) p = PassiveCurve{};
  SwingSettings s;
  s.sample_interval_s = 0.1;
  s.duration_s = 0.4;
  s.accuracy = 1e-6;
  const SwingResult r = simulateSwing(g, club(), address(), ActivationSchedule{}, s);
  EXPECT_EQ(r.active_work_J, 0.0);
  EXPECT_EQ(r.passive_work_J, 0.0);
  const double ke_end = r.rows.back()[column(r, "kinetic_energy_J")];
  // The arms, trunk and club really sag: about 1 J in 0.4 s with the arms
  // hanging nearly below the shoulders (Table 3.3's address; 2-3 J from the
  // earlier raised-arm address), far above the drift bound below.
  EXPECT_GT(ke_end, 0.5);
  EXPECT_LT(std::abs(r.energy_end_J - r.energy_start_J), 1e-4 * ke_end);
  std::printf("  gravity alone: KE after 0.4 s %.2f J, KE + PE drift %.1e J\n", ke_end,
              r.energy_end_J - r.energy_start_J);
}

}  // namespace
}  // namespace golfdrive::golfer

#include <thread>

namespace golfdrive::golfer {
namespace {

TEST(Swing, ParallelRunsMatchASequentialRunBitForBit) {
  // One Simbody system per run, so runs on several threads do not interact.
  SwingSettings s;
  s.sample_interval_s = -1;
  const SwingResult ref = simulateSwing(GolferParams{}, club(), address(), ActivationSchedule{}, s);
  std::array<SwingResult, 2> par;
  std::vector<std::thread> threads;
  for (auto& r : par)
    threads.emplace_back([&r, &s] {
      r = simulateSwing(GolferParams{}, club(), address(), ActivationSchedule{}, s);
    });
  for (auto& t : threads) t.join();
  for (const auto& r : par) {
    EXPECT_EQ(r.crossing.speed_mps, ref.crossing.speed_mps);
    EXPECT_EQ(r.energy_end_J, ref.energy_end_J);
    EXPECT_EQ(r.steps, ref.steps);
  }
}

TEST(Address, ConvergesForShortAndTallGolfers) {
  for (double h : {1.60, 1.90}) {
    SCOPED_TRACE(h);
    GolferParams g;
    g.body.height_m = h;
    g.body.mass_kg = 73.0 * std::pow(h / 1.74, 2);
    const AddressPose p = solveAddress(g, club(), AddressOptions{});
    EXPECT_TRUE(p.converged) << p.status;
    EXPECT_LE(p.closure_error_m, 1e-9);
    EXPECT_NEAR(p.p_GFaceCentre_m.y, AddressOptions{}.tee_height_m + AddressOptions{}.ball_radius_m, 1e-3);
  }
}

TEST(Address, UnphysicalGolferIsAnInputError) {
  GolferParams g;
  g.body.height_m = 0.5;
  EXPECT_THROW(solveAddress(g, club(), AddressOptions{}), InputError);
  g = GolferParams{};
  g.muscles.tau_act_s = 0;
  EXPECT_THROW(GolferSystem(g, club(), address(), ActivationSchedule{}, SwingSettings{}), InputError);
}

}  // namespace
}  // namespace golfdrive::golfer

namespace golfdrive::golfer {
namespace {

TEST(Swing, AnObserverCanEndTheSwingAtAnEvent) {
  // What the impact event needs: the clubhead body and frame H at each step,
  // and a way to stop there. Here: stop once the face centre is 1 m behind
  // its address X (during the backswing).
  SwingSettings s;
  s.sample_interval_s = 0.01;
  const double x0 = address().p_GFaceCentre_m.x;
  const SwingResult r = simulateSwing(
      GolferParams{}, club(), address(), ActivationSchedule{}, s,
      [x0](const GolferSystem& g, const SimTK::State& st) {
        const auto& c = g.club();
        return c.head.findStationLocationInGround(st, c.X_HeadBody_H.p())[0] < x0 - 1.0;
      });
  ASSERT_GT(r.stopped_at_s, 0.1);
  EXPECT_LT(r.stopped_at_s, 0.7);
  EXPECT_NEAR(r.rows.back()[0], r.stopped_at_s, 1e-12);
  EXPECT_LT(r.rows.back()[column(r, "face_x_m")], x0 - 1.0);
  EXPECT_LT(r.powerBalanceError(), 0.01);
}

}  // namespace
}  // namespace golfdrive::golfer
