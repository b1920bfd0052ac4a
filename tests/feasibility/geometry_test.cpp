// The closed-form pieces of the feasibility monitor: the ball window's
// distance (point and swept step), the capsule distance, the joint ranges.
#include <gtest/gtest.h>

#include <cmath>

#include "golfer/golfer.h"
#include "golfer/segment_geometry.h"

namespace golfdrive::golfer {
namespace {

BallWindow window() {
  BallWindow w;
  w.p_GFaceAtAddress_m = {0.10, 0.07, 0.55};
  w.ball_centre_height_m = 0.07;
  return w;  // x in [0.10, 0.50], z in [0.40, 0.70] at y = 0.07
}

TEST(BallWindow, ZeroInsideEuclideanOutside) {
  const BallWindow w = window();
  EXPECT_EQ(w.distance_m({0.30, 0.07, 0.60}), 0.0);
  EXPECT_EQ(w.distance_m({0.10, 0.07, 0.40}), 0.0);  // corner belongs to the window
  EXPECT_TRUE(w.contains_xz({0.30, 0.50, 0.60}));
  EXPECT_FALSE(w.contains_xz({0.05, 0.07, 0.60}));
  EXPECT_FALSE(w.contains_xz({0.30, 0.07, 0.71}));
  // Above the window: the height difference.
  EXPECT_NEAR(w.distance_m({0.30, 0.17, 0.60}), 0.10, 1e-15);
  // Behind the back edge, inside toward the golfer and low: all three.
  EXPECT_NEAR(w.distance_m({0.00, 0.04, 0.20}), std::sqrt(0.01 + 0.0009 + 0.04), 1e-15);
  // Past the front edge, beyond the far side.
  EXPECT_NEAR(w.distance_m({0.60, 0.07, 0.90}), std::hypot(0.10, 0.20), 1e-15);
}

TEST(BallWindow, AStepThroughTheWindowCountsEvenWhenBothEndsMissIt) {
  const BallWindow w = window();
  // 0.2 m above and 0.2 m below, piercing the window's middle.
  EXPECT_EQ(w.pathDistance_m({0.25, 0.27, 0.55}, {0.35, -0.13, 0.55}), 0.0);
  EXPECT_GT(w.distance_m({0.25, 0.27, 0.55}), 0.19);
  // Passing 0.1 m inside the near side (z = 0.30), level: the side's distance.
  EXPECT_NEAR(w.pathDistance_m({-0.2, 0.07, 0.30}, {0.8, 0.07, 0.30}), 0.10, 1e-12);
  // Piercing the plane beside the window: the distance to its nearest edge.
  EXPECT_NEAR(w.pathDistance_m({0.30, 0.17, 0.30}, {0.30, -0.03, 0.30}), 0.10, 1e-12);
  // A step that never approaches: its nearer end decides.
  EXPECT_NEAR(w.pathDistance_m({0.30, 0.37, 0.55}, {0.30, 0.27, 0.55}), 0.20, 1e-12);
  // Order of the ends does not matter (mirror of the path).
  EXPECT_DOUBLE_EQ(w.pathDistance_m({0.8, 0.2, 0.1}, {-0.3, 0.1, 0.2}),
                   w.pathDistance_m({-0.3, 0.1, 0.2}, {0.8, 0.2, 0.1}));
}

TEST(SegmentDistance, CrossingParallelSkewAndDegenerate) {
  using V = SimTK::Vec3;
  // Crossing at right angles, 0.3 apart along z.
  EXPECT_NEAR(segmentDistance(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 0.3), V(0, 1, 0.3)), 0.3, 1e-15);
  // Parallel, overlapping in x: their separation.
  EXPECT_NEAR(segmentDistance(V(0, 0, 0), V(2, 0, 0), V(1, 0.5, 0), V(3, 0.5, 0)), 0.5, 1e-15);
  // Collinear, apart: the gap between the near ends.
  EXPECT_NEAR(segmentDistance(V(0, 0, 0), V(1, 0, 0), V(1.5, 0, 0), V(3, 0, 0)), 0.5, 1e-15);
  // Skew, closest points beyond one segment's end: end point to line.
  EXPECT_NEAR(segmentDistance(V(0, 0, 0), V(1, 0, 0), V(2, -1, 1), V(2, 1, 1)), std::sqrt(2.0),
              1e-15);
  // Point against segment, both ways; point against point.
  EXPECT_NEAR(segmentDistance(V(0.5, 0.2, 0), V(0.5, 0.2, 0), V(0, 0, 0), V(1, 0, 0)), 0.2, 1e-15);
  EXPECT_NEAR(segmentDistance(V(0, 0, 0), V(1, 0, 0), V(0.5, 0.2, 0), V(0.5, 0.2, 0)), 0.2, 1e-15);
  EXPECT_NEAR(segmentDistance(V(0, 0, 0), V(0, 0, 0), V(0, 3, 4), V(0, 3, 4)), 5.0, 1e-15);
  // Symmetric in its two segments.
  EXPECT_DOUBLE_EQ(segmentDistance(V(0.1, 0.2, 0.3), V(1, -1, 2), V(-1, 0, 1), V(2, 1, -1)),
                   segmentDistance(V(-1, 0, 1), V(2, 1, -1), V(0.1, 0.2, 0.3), V(1, -1, 2)));
}

TEST(RangeOfMotion, OrderedMirroredAndHoldingTheThesisAddress) {
  const auto rom = rangeOfMotion();
  for (int c = 0; c < kNumCoords; ++c) EXPECT_LT(rom[c].first, 0.0) << jointTable()[c].name;
  for (int c = 0; c < kNumCoords; ++c) EXPECT_GT(rom[c].second, 0.0) << jointTable()[c].name;
  // Mirrored conventions: the same anatomical range on both sides.
  EXPECT_EQ(rom[kLeadShoulderFlexExt], rom[kTrailShoulderFlexExt]);
  EXPECT_EQ(rom[kLeadShoulderAddAbd], rom[kTrailShoulderAddAbd]);
  EXPECT_EQ(rom[kLeadWristUlnRad], rom[kTrailWristUlnRad]);
  // Table 3.3's typical address solution is a feasible posture.
  const AddressPose t = table33Guess();
  for (int c = 0; c < kNumCoords; ++c) {
    EXPECT_GE(t.q[c], rom[c].first) << jointTable()[c].name;
    EXPECT_LE(t.q[c], rom[c].second) << jointTable()[c].name;
  }
  // Where the passive torque of Eq. 3.5 (Table 3.2) turns on in flexion,
  // adduction, supination and ulnar deviation, the joint is still in range.
  const auto passive = MuscleParams::defaultPassive();
  for (int c = kLeadShoulderFlexExt; c < kNumCoords; ++c)
    EXPECT_GT(passive[c].theta1_rad, rom[c].first) << jointTable()[c].name;
}

TEST(RangeOfMotion, LiesAtOrBeyondThePassiveBreakpoints) {
  // A limit inside a Table 3.2 breakpoint would flag postures that the
  // model's passive torque (Eq. 3.5) does not yet resist, so any swing that
  // reaches the breakpoint would break it unopposed.
  const auto rom = rangeOfMotion();
  const auto passive = MuscleParams::defaultPassive();
  for (int c = kPelvisRotation; c < kNumCoords; ++c) {
    EXPECT_LE(rom[c].first, passive[c].theta1_rad) << jointTable()[c].name;
    EXPECT_GE(rom[c].second, passive[c].theta2_rad) << jointTable()[c].name;
  }
  // Stiff stops (k >= 10 /rad): the limit is at least one e-folding length
  // past the breakpoint, where the passive torque has risen e-fold, so the
  // stop resists before the limit is reached.
  int stiff = 0;
  for (int c = kPelvisRotation; c < kNumCoords; ++c) {
    const PassiveCurve& p = passive[c];
    if (p.k2 >= 10.0) {
      ++stiff;
      EXPECT_LE(rom[c].first, p.theta1_rad - 1.0 / p.k2) << jointTable()[c].name;
    }
    if (p.k4 >= 10.0) {
      ++stiff;
      EXPECT_GE(rom[c].second, p.theta2_rad + 1.0 / p.k4) << jointTable()[c].name;
      // At the limit the passive torque opposes the motion by at least e k3.
      const double T_Nm = -p.k3_Nm * std::exp(-p.k4 * (p.theta2_rad - rom[c].second));
      EXPECT_LE(T_Nm, -std::exp(1.0) * p.k3_Nm) << jointTable()[c].name;
    }
  }
  // Table 3.2's stiff stops: both wrists' radial deviation and the elbow's
  // extension.
  EXPECT_EQ(stiff, 3);
  // The lead wrist's radial limit stays anatomical: within the 20-35 deg
  // reported for the wrist cock at the top of elite drives.
  const double deg = SimTK::Pi / 180.0;
  EXPECT_GE(rom[kLeadWristUlnRad].second, 20 * deg);
  EXPECT_LE(rom[kLeadWristUlnRad].second, 35 * deg);
}

}  // namespace
}  // namespace golfdrive::golfer
