// The address pose (Eq. 3.6 with Ipopt): convergence over club lengths and
// tee heights, what the pose achieves, and its likeness to Table 3.3.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/units.h"
#include "golfer/golfer.h"
#include "shaft/shaft.h"

namespace golfdrive::golfer {
namespace {

void expectGoodAddress(const AddressPose& p, const AddressOptions& o, double lie_rad) {
  ASSERT_TRUE(p.converged) << p.status;
  EXPECT_LE(p.closure_error_m, 1e-9);
#ifndef __SANITIZE_ADDRESS__
  EXPECT_LT(p.solve_time_s, 1.0);  // Release build (bench drive measures it: 49 ms)
#endif
  // Under ASan (./test.sh --sanitize, -O1, shadow memory) a solve takes
  // 2.7-4.0 s on a loaded 2-core machine: the time says nothing of the code
  // there, so only the Release build checks it.
  // Face centre behind the ball at its centre height (1 mm), shaft not leaning
  // (0.5 deg), trail elbow at its 20 deg target (0.05 rad). The club is held
  // flatter than its lie, with the toe up: Table 3.3's posture (arms
  // hanging below the shoulders, h = 0.5) puts this skeleton's lead grip
  // point 0.82 m above the ground, which holds a 44-48 in driver at
  // 43-49 deg (the head's lie is 58 deg); the weak lie term of Eq. 3.6
  // (AddressOptions::lie_weight) gives way to it. 40-55 deg is the band a
  // driver's shaft makes with the ground at address when the hands hang
  // below the shoulders.
  EXPECT_NEAR(p.p_GFaceCentre_m.x, o.ball_x_m - o.ball_radius_m, 1e-3);
  EXPECT_NEAR(p.p_GFaceCentre_m.y, o.tee_height_m + o.ball_radius_m, 1e-3);
  EXPECT_LT(std::abs(p.shaft_lean_rad), units::degToRad(0.5));
  EXPECT_GT(p.lie_rad, units::degToRad(40.0));
  EXPECT_LT(p.lie_rad, std::min(lie_rad, units::degToRad(55.0)));
  EXPECT_NEAR(p.q[kTrailElbowFlexExt], o.elbow_target_rad, 0.05);
  for (int c = 1; c < kNumCoords; ++c) {
    EXPECT_GE(p.q[c], jointTable()[c].min);
    EXPECT_LE(p.q[c], jointTable()[c].max);
  }
  // Ipopt may sit on a bound within its bound relaxation (1e-8 relative).
  EXPECT_LE(std::abs(p.lead_shoulder_offset_InTorso_m.x), o.max_shoulder_adjust_m + 1e-7);
}

TEST(Address, ConvergesOverClubLengthAndTeeHeightGrid) {
  const GolferParams g;
  double worst_time = 0;
  for (double length_in : {44.0, 45.0, 46.0, 47.0, 48.0})
    for (double tee_in : {2.0, 3.0, 4.0}) {
      SCOPED_TRACE(std::to_string(length_in) + " in club, " + std::to_string(tee_in) + " in tee");
      shaft::ClubDescription d;
      d.length_m = units::inToM(length_in);
      const shaft::RigidClub club(d);
      AddressOptions o;
      o.tee_height_m = units::inToM(tee_in);
      const AddressPose p = solveAddress(g, club, o);
      expectGoodAddress(p, o, d.head.lie_rad);
      worst_time = std::max(worst_time, p.solve_time_s);
    }
  std::printf("  address grid 44-48 in x 2-4 in: slowest solve %.3f s\n", worst_time);
}

TEST(Address, LooksLikeTable33) {
  // Table 3.3 (46 in club, 4 in tee) in this model's conventions: every
  // angle within 0.1 rad of it. The solve pulls toward Table 3.3's angles
  // (AddressOptions::table33_weight) while the loop closure, the face at the
  // ball and the trail elbow's 20 deg target must hold exactly, so what is
  // tested is that Table 3.3's posture closes the loop in this skeleton
  // with small shoulder adjustments (measured: largest departure 0.07 rad,
  // lead shoulder adduction).
  shaft::ClubDescription d;
  d.length_m = units::inToM(46.0);
  const shaft::RigidClub club(d);
  AddressOptions o;
  o.tee_height_m = units::inToM(4.0);
  const AddressPose p = solveAddress(GolferParams{}, club, o);
  ASSERT_TRUE(p.converged);
  const AddressPose t = table33Guess();
  for (int c = 1; c < kNumCoords; ++c) {
    SCOPED_TRACE(jointTable()[c].name);
    std::printf("  %-26s model %6.2f  Table 3.3 %6.2f rad\n", jointTable()[c].name, p.q[c], t.q[c]);
    EXPECT_NEAR(p.q[c], t.q[c], 0.1);
  }
  EXPECT_NEAR(p.pelvis_height_fraction, t.pelvis_height_fraction, 0.03);
}

}  // namespace
}  // namespace golfdrive::golfer
