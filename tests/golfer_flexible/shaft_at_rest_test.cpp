// The flexible club in the golfer at address: settleShaftAtRest puts the
// shaft at its static equilibrium under gravity with the grip held where
// the address pose has it, and shaftRange reads the element's valid range
// (shaft.h). The reference is the FE beam (beam.h) loaded by the same
// gravity expressed in the clamp's beam axes.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>

#include "golfer/golfer.h"
#include "shaft/beam.h"
#include "shaft/modal_element.h"
#include "shaft/shaft.h"

namespace golfdrive::golfer {
namespace {

TEST(FlexibleClubAtAddress, SettlesToTheFeStaticDeflectionUnderGravity) {
  const shaft::ClubDescription d;
  const shaft::FlexibleClub club(d);
  const auto rigid = shaft::makeClubModel("rigid", d);
  const AddressPose pose = solveAddress(GolferParams{}, *rigid, AddressOptions{});
  ASSERT_TRUE(pose.converged);
  SwingSettings s;
  GolferSystem golfer(GolferParams{}, club, pose, ActivationSchedule{}, s);
  SimTK::State& state = golfer.state();
  const shaft::ClubBodies& b = golfer.club();
  // The golfer system starts its shaft at rest under gravity
  // (golfer/system.cpp), not undeformed.
  EXPECT_GT(shaft::shaftRange(b, state).tip_deflection_m, 1e-3);
  const std::array<double, 5> q = shaft::modalCoordinates(b, state);

  golfer.system().realize(state, SimTK::Stage::Position);
  const SimTK::Rotation R_GF = b.grip.getBodyRotation(state) * club.X_K_Clamp().R();
  const SimTK::Vec3 g_F = ~R_GF * SimTK::Vec3(0, -9.81, 0);
  const auto fe = shaft::feStaticTipUnderGravity(club.installedProfile(), club.tipBody(), club.clamp(),
                                                 120, Vec3{g_F[0], g_F[1], g_F[2]});
  std::printf("  settled tip (dy, thy, dz, thz, phi) = (%.3f mm, %.4f, %.3f mm, %.4f, %.5f); "
              "FE (%.3f mm, %.4f, %.3f mm, %.4f, %.5f)\n",
              1e3 * q[0], q[1], 1e3 * q[2], q[3], q[4], 1e3 * fe[0], fe[1], 1e3 * fe[2], fe[3], fe[4]);
  // The modal element's static tip deflection under a tip force is exact
  // and under the shaft's own weight within 2 % in the lead plane
  // (FlexibleClub.StaticDeflectionUnderGravityMatchesFe). At address the
  // droop is mostly toe-down, where the head's CG (57 mm toe-ward of the
  // shaft line) adds a tip moment, carried by the lead plane's Ritz basis
  // (one basis for both planes, modal_basis.cpp): measured 2.7 % low.
  // 4 % bounds that; a shaft released undeformed (0) or the tip-force
  // shape alone would be far outside.
  const double modal = std::hypot(q[0], q[2]), ref = std::hypot(fe[0], fe[2]);
  EXPECT_GT(ref, 1e-3);  // a driver droops by millimetres under its weight
  EXPECT_NEAR(modal / ref, 1.0, 0.04);
  EXPECT_NEAR(q[0], fe[0], 0.04 * ref);
  EXPECT_NEAR(q[2], fe[2], 0.04 * ref);

  // At rest the head's coordinates do not accelerate relative to the grip
  // beyond what the golfer's own (unbalanced) address imposes: with the
  // grip held (udot = 0), the residual of the head's equilibrium is zero,
  // so a second settle moves nothing.
  shaft::settleShaftAtRest(b, state);
  for (int i = 0; i < shaft::kModalCoordinates; ++i)
    EXPECT_NEAR(shaft::modalCoordinates(b, state)[std::size_t(i)], q[std::size_t(i)], 1e-9);

  const shaft::ShaftRange range = shaft::shaftRange(b, state);
  EXPECT_NEAR(range.tip_deflection_m, modal, 1e-12);
  EXPECT_TRUE(range.within_valid_range);
}

TEST(FlexibleClubAtAddress, RangeFlagTripsAtTheElementLimits) {
  const shaft::ClubDescription d;
  const shaft::FlexibleClub club(d);
  const auto rigid = shaft::makeClubModel("rigid", d);
  const AddressPose pose = solveAddress(GolferParams{}, *rigid, AddressOptions{});
  GolferSystem golfer(GolferParams{}, club, pose, ActivationSchedule{}, SwingSettings{});
  SimTK::State& state = golfer.state();
  const shaft::ClubBodies& b = golfer.club();
  const double limit_m = shaft::kValidTipDeflectionFraction * b.flexible_length_m;
  EXPECT_GT(b.flexible_length_m, 0.9);  // 45.75 in club, clamp at the trail hand
  for (int i = 0; i < 5; ++i) shaft::setModalCoordinate(b, state, i, 0.0);  // undo the droop
  shaft::setModalCoordinate(b, state, 2, 0.99 * limit_m);
  EXPECT_TRUE(shaft::shaftRange(b, state).within_valid_range);
  shaft::setModalCoordinate(b, state, 2, 1.01 * limit_m);
  EXPECT_FALSE(shaft::shaftRange(b, state).within_valid_range);
  shaft::setModalCoordinate(b, state, 2, 0.0);
  shaft::setModalCoordinate(b, state, 3, 1.01 * shaft::kModalSlopeLimit_rad);
  EXPECT_FALSE(shaft::shaftRange(b, state).within_valid_range);
  EXPECT_NEAR(shaft::shaftRange(b, state).bending_slope_rad, 1.01 * shaft::kModalSlopeLimit_rad, 1e-12);

  // A rigid club has no modal coordinates: always in range.
  GolferSystem rigid_golfer(GolferParams{}, *rigid, pose, ActivationSchedule{}, SwingSettings{});
  EXPECT_TRUE(shaft::shaftRange(rigid_golfer.club(), rigid_golfer.state()).within_valid_range);
  EXPECT_EQ(rigid_golfer.club().flexible_length_m, 0.0);
}

}  // namespace
}  // namespace golfdrive::golfer
