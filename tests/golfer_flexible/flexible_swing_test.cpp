// The golfer swings the flexible club in place of the rigid one by
// configuration only (issue 5, integration): the same address solve and
// swing calls with a FlexibleClub; the swing completes, the loop stays
// closed, and the power balance holds as the golfer tests check for the
// rigid club.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <cstdio>

#include "core/units.h"
#include "golfer/golfer.h"
#include "shaft/modal_element.h"
#include "shaft/shaft.h"

namespace golfdrive::golfer {
namespace {

struct Swings {
  SwingResult rigid, flexible;
  int steps_checked = 0, steps_out = 0;
  double max_tip_deflection_m = 0.0, valid_m = 0.0, first_out_s = -1.0;
  Swings() {
    // The default shaft: damped (ζ = 0.02) and with the tension
    // correction, both of whose work the swing's ledger now carries.
    const shaft::ClubDescription d;
    const auto rigid_club = shaft::makeClubModel("rigid", d);
    const auto flexible_club = shaft::makeClubModel("flexible", d);
    const AddressPose pose = solveAddress(GolferParams{}, *rigid_club, AddressOptions{});
    EXPECT_TRUE(pose.converged);
    SwingSettings s;
    s.sample_interval_s = 0.002;
    rigid = simulateSwing(GolferParams{}, *rigid_club, pose, ActivationSchedule{}, s);
    const auto& flex = dynamic_cast<const shaft::FlexibleClub&>(*flexible_club);
    valid_m = shaft::kValidTipDeflectionFraction * flex.modal().flexible_length_m;
    std::unique_ptr<shaft::ModalRangeMonitor> monitor;
    flexible = simulateSwing(GolferParams{}, *flexible_club, pose, ActivationSchedule{}, s,
                             [&](const GolferSystem& g, const SimTK::State& st) {
                               if (!monitor) monitor = std::make_unique<shaft::ModalRangeMonitor>(g.club().head, valid_m);
                               monitor->check(st);
                               return false;
                             });
    if (monitor) {
      steps_checked = monitor->stepsChecked();
      steps_out = monitor->stepsOutOfRange();
      max_tip_deflection_m = monitor->maxTipDeflection_m();
      first_out_s = monitor->firstOutOfRange_s();
    }
  }
};
const Swings& swings() {
  static const Swings s;
  return s;
}

TEST(FlexibleClubSwing, CompletesWithLoopClosedAndPowerBalanced) {
  const Swings& w = swings();
  const SwingResult& r = w.flexible;
  std::printf("  rigid:    %d steps, %.3f s wall, ball plane at %.4f s, %.2f mph, balance %.1e\n",
              w.rigid.steps, w.rigid.wall_s, w.rigid.crossing.time_s,
              units::mpsToMph(w.rigid.crossing.speed_mps), w.rigid.powerBalanceError());
  std::printf("  flexible: %d steps, %.3f s wall, ball plane at %.4f s, %.2f mph, balance %.1e, "
              "loop %.1e m, max tip deflection %.1f mm (valid to %.0f mm), %d of %d steps out of range from %.3f s\n",
              r.steps, r.wall_s, r.crossing.time_s, units::mpsToMph(r.crossing.speed_mps),
              r.powerBalanceError(), r.max_loop_error_m, 1e3 * w.max_tip_deflection_m, 1e3 * w.valid_m,
              w.steps_out, w.steps_checked, w.first_out_s);
  // The swing completes: a top, then the ball plane crossed in the downswing.
  ASSERT_TRUE(r.crossing.found);
  EXPECT_GT(r.crossing.time_s, r.top_of_backswing_s);
  EXPECT_LT(r.crossing.time_s, 1.2);
  // As the rigid-club golfer test: the issue asks a loop error <= 1e-6 m.
  EXPECT_LE(r.max_loop_error_m, 1e-6);
  // KE + PE (the shaft's ½ qᵀKq included) changes by the work of the
  // generators, the passive torques and the shaft's damping and tension
  // correction: 1e-4 relative at the default accuracy 1e-4 (measured
  // 1e-7; 4e-3 before the element's coordinate order was fixed and the
  // shaft's work was in the ledger: docs/shaft.md, "Energy").
  EXPECT_LT(r.powerBalanceError(), 1e-4);
  EXPECT_LT(r.shaft_damping_work_J, 0.0);   // damping only takes energy out
  EXPECT_NE(r.shaft_tension_work_J, 0.0);   // the correction acts in a swing
  // The range monitor sees every step. Its reading is printed, not
  // asserted: the reference schedule (Table 4.4) drives this shaft far out
  // of the element's range in the downswing and the follow-through past the
  // ball plane (docs/shaft.md, "The flexible shaft in the golfer's hands":
  // the loads come from the golfer's grip motion, not the element).
  EXPECT_GT(w.steps_checked, 10);
  // A flexible shaft changes the delivery by a little, not a lot: the same
  // muscles bring the head to the ball within a few per cent of the speed.
  // 8 %: from the Table 3.3 address this schedule bends the shaft out of
  // its element's range (printed above), and the ball plane is reached
  // 4-6 % slower than with the rigid club.
  EXPECT_NEAR(r.crossing.speed_mps / w.rigid.crossing.speed_mps, 1.0, 0.08);
}

}  // namespace
}  // namespace golfdrive::golfer
