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
    shaft::ClubDescription d;
    // Undamped shaft: the golfer's work integrals do not include the
    // shaft's internal dissipation, so without it the balance is a check
    // of the whole flexible system (the tension correction's own work,
    // which is not a potential force, is what remains).
    d.bending_damping_ratio = d.torsion_damping_ratio = 0.0;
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
  EXPECT_LT(r.powerBalanceError(), 0.01);
  // The range monitor sees every step. Its reading is printed, not
  // asserted: this undamped shaft leaves the element's range in the
  // downswing (≈ 160 mm toe-up at 0.8 s) and the follow-through past the
  // ball plane (no impact here) whips the head far beyond it, which the
  // monitor reports; a physical swing-range result needs the shaft damping
  // and the impact, not this energy check.
  EXPECT_GT(w.steps_checked, 10);
  // A flexible shaft changes the delivery by a little, not a lot: the same
  // muscles bring the head to the ball within a few per cent of the speed.
  // 8 %: from the Table 3.3 address this schedule bends the undamped shaft
  // out of its element's range from 0.98 s (printed above), and the ball
  // plane is reached 5.7 % slower than with the rigid club (2.4 % from the
  // earlier raised-arm address).
  EXPECT_NEAR(r.crossing.speed_mps / w.rigid.crossing.speed_mps, 1.0, 0.08);
}

}  // namespace
}  // namespace golfdrive::golfer
