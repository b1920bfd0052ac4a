// The rigid club behind the club interface: mass properties, the grip and
// clubhead frames it hands to the golfer, and its place in a system.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cstdio>

#include "core/input_error.h"
#include "core/units.h"
#include "shaft/shaft.h"

namespace golfdrive::shaft {
namespace {

TEST(RigidClub, MassAndBalanceOfATypicalDriver) {
  const ClubDescription d;
  const RigidClub club(d);
  const SimTK::MassProperties mp = club.massPropertiesInK();
  EXPECT_NEAR(mp.getMass(), d.head.mass_kg + d.shaft_mass_kg + d.grip_mass_kg, 1e-12);
  // Balance point from the grip end, along the shaft: a 45.75 in driver
  // with a ~200 g head balances about three quarters of the way down.
  const ClubGeometry g = club.geometry();
  const double balance_m = g.p_KButt[1] - mp.getMassCenter()[1];
  EXPECT_GT(balance_m / d.length_m, 0.70);
  EXPECT_LT(balance_m / d.length_m, 0.80);
  // Moment of inertia about the butt, perpendicular to the shaft, by the
  // parallel-axis theorem from the inertia about K.
  const SimTK::Inertia I_butt = mp.getInertia().shiftToMassCenter(mp.getMassCenter(), mp.getMass())
                                    .shiftFromMassCenter(g.p_KButt - mp.getMassCenter(), mp.getMass());
  const double moi_butt = I_butt.getMoments()[0];
  EXPECT_GT(moi_butt, 0.2);
  EXPECT_LT(moi_butt, 0.35);
  std::printf("  rigid driver: %.1f g, balance point %.1f in from the butt, MOI about the butt "
              "%.3f kg m^2\n", units::kgToG(mp.getMass()), units::mToIn(balance_m), moi_butt);
}

TEST(RigidClub, FramesPutTheShaftAtTheLieAndTheFaceAtTheEnd) {
  const ClubDescription d;
  const RigidClub club(d);
  const ClubGeometry g = club.geometry();
  // K's y axis is the shaft axis; in H it leans toward the golfer at the lie.
  const SimTK::Vec3 shaft_in_H = (~g.X_K_H).R() * SimTK::Vec3(0, 1, 0);
  EXPECT_NEAR(shaft_in_H[1], std::sin(d.head.lie_rad), 1e-12);
  EXPECT_NEAR(shaft_in_H[2], -std::cos(d.head.lie_rad), 1e-12);
  // K's x axis is H's x (toward the target at square address).
  const SimTK::Vec3 x_in_H = (~g.X_K_H).R() * SimTK::Vec3(1, 0, 0);
  EXPECT_NEAR(x_in_H[0], 1.0, 1e-12);
  // The shaft axis from the butt meets the sole plane (half a face height
  // below the face centre) one club length down.
  const SimTK::Vec3 p_H_butt = (~g.X_K_H) * g.p_KButt;
  const double sole_y = -d.head.face_half_height_m;
  const double along = (p_H_butt[1] - sole_y) / std::sin(d.head.lie_rad);
  EXPECT_NEAR(along, d.length_m, 1e-12);
  EXPECT_NEAR(g.hand_spacing_m, 0.060, 1e-12);
}

TEST(RigidClub, AddsOneBodyWithItsMassToASystem) {
  const RigidClub club{ClubDescription{}};
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::MobilizedBody::Pin hand(matter.updGround(), SimTK::Transform(),
                                 SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(0.01))),
                                 SimTK::Transform());
  const ClubBodies b = club.addTo(matter, forces, hand, SimTK::Transform(SimTK::Vec3(0, -0.1, 0)));
  system.realizeTopology();
  SimTK::State s = system.getDefaultState();
  system.realize(s, SimTK::Stage::Position);
  EXPECT_NEAR(matter.calcSystemMass(s), 1.0 + club.massPropertiesInK().getMass(), 1e-12);
  EXPECT_NEAR(b.total_mass_kg, club.massPropertiesInK().getMass(), 1e-12);
  EXPECT_EQ(s.getNU(), 1);  // the rigid club adds no mobility
  // The trail grip frame is hand_spacing further down the shaft than K.
  const SimTK::Vec3 lead = b.grip.findStationLocationInGround(s, b.X_GripBody_LeadGrip.p());
  const SimTK::Vec3 trail = b.grip.findStationLocationInGround(s, b.X_GripBody_TrailGrip.p());
  EXPECT_NEAR((lead - trail).norm(), 0.060, 1e-12);
}

TEST(RigidClub, RejectsImpossibleClubs) {
  ClubDescription d;
  d.length_m = 2.0;
  EXPECT_THROW(RigidClub{d}, InputError);
  EXPECT_THROW(makeClubModel("bamboo", ClubDescription{}), InputError);
}

}  // namespace
}  // namespace golfdrive::shaft
