// The torus face and the delivery form: the strike location round-trips
// through the ball position, the face normal turns by the bulge and roll
// curvatures, and the delivered clubhead speed is the face centre's.
#include <gtest/gtest.h>

#include <cmath>

#include "impact_test_support.h"

namespace golfdrive::impact {
using namespace testing;

TEST(ImpactGeometry, StrikeLocationRoundTripsThroughTheBallPosition) {
  const Clubhead h;
  const ImpactModel m = impactModel(kDefaultImpactModel);
  for (double toe : {-40.0, -15.0, 0.0, 22.0, 45.0})
    for (double up : {-20.0, 0.0, 9.0}) {
      if ((toe / 50) * (toe / 50) + (up / 28) * (up / 28) > 1) continue;
      const ImpactResult r = impactFromDelivery(delivery(100, 10.5, 1, -2, 3, toe, up), h, Ball{}, m);
      // 1e-12 m: closed-form geometry, round-off only.
      EXPECT_NEAR(units::mToMm(r.toe_m), toe, 1e-9);
      EXPECT_NEAR(units::mToMm(r.up_m), up, 1e-9);
      EXPECT_NEAR(r.contact_gap_m, 0.0, 1e-12);
    }
}

TEST(ImpactGeometry, NormalTurnsWithBulgeAndRollRadii) {
  // Zero loft and face angle: at (toe, 0) the normal turns toward the toe
  // by asin(toe/R_B); at (0, up) upward by asin(up/R_R) (torus centre lines).
  Clubhead h;
  h.loft_rad = 0.0;
  const ImpactModel m = impactModel("petersen_mcphee");
  const ImpactResult t = impactFromDelivery(delivery(100, 0, 0, 0, 0, 30, 0), h, Ball{}, m);
  EXPECT_NEAR(std::atan2(t.n_contact_InG.z, t.n_contact_InG.x), std::asin(0.030 / h.bulge_radius_m), 1e-12);
  EXPECT_NEAR(t.n_contact_InG.y, 0.0, 1e-12);
  const ImpactResult u = impactFromDelivery(delivery(100, 0, 0, 0, 0, 0, 20), h, Ball{}, m);
  EXPECT_NEAR(std::asin(u.n_contact_InG.y), std::asin(0.020 / h.roll_radius_m), 1e-12);
  // The face point lies behind the centre plane by the sagitta R − √(R² − s²).
  const double R = h.bulge_radius_m, s = 0.030;
  EXPECT_NEAR(t.p_GContact.x, -(R - std::sqrt(R * R - s * s)), 1e-12);
}

TEST(ImpactGeometry, DeliveredSpeedIsTheFaceCentreSpeed) {
  // With head spin, the CG moves at v_fc + ω × (p_Cg − p_fc).
  Delivery d = delivery(100, 10.5, -2, 3, 1);
  d.w_GH_InG = {5.0, -20.0, 35.0};
  HeadState s;
  Vec3 ball;
  stateFromDelivery(d, Clubhead{}, Ball{}, s, ball);
  const Vec3 p_GFc = s.p_GCg - s.R_GH.apply(Clubhead{}.p_HCg_InH);
  EXPECT_NEAR(norm(p_GFc), 0.0, 1e-15);
  const Vec3 v_fc = s.v_GCg_InG + cross(s.w_GH_InG, p_GFc - s.p_GCg);
  EXPECT_NEAR(norm(v_fc), d.clubhead_speed_mps, 1e-12);
  EXPECT_NEAR(std::asin(v_fc.y / norm(v_fc)), d.attack_angle_rad, 1e-12);
  EXPECT_NEAR(std::atan2(v_fc.z, v_fc.x), d.path_rad, 1e-12);
  // Face normal at the centre has the delivered face angle and loft.
  const Clubhead h;
  const Vec3 n_H{std::cos(h.loft_rad) * std::cos(h.face_angle_rad), std::sin(h.loft_rad),
                 std::cos(h.loft_rad) * std::sin(h.face_angle_rad)};
  const Vec3 n = s.R_GH.apply(n_H);
  EXPECT_NEAR(std::asin(n.y), d.dynamic_loft_rad, 1e-12);
  EXPECT_NEAR(std::atan2(n.z, n.x), d.face_angle_rad, 1e-12);
}

TEST(ImpactGeometry, DeliveryOfTheFaceInvertsStateFromDelivery) {
  // Whatever the head spin and strike location, the face centre's velocity
  // and normal of the delivered head state give back the delivery's speed
  // and four angles (to round-off); strike location and spin stay zero.
  const Clubhead h;
  for (const Delivery& d0 : {delivery(100, 10.5), delivery(85, 14, -4, 3, -2, 12, -5),
                             delivery(120, 6, 5, -6, 4, -20, 8)}) {
    Delivery d = d0;
    d.w_GH_InG = {3.0, -15.0, 40.0};
    HeadState s;
    Vec3 ball;
    stateFromDelivery(d, h, Ball{}, s, ball);
    const Vec3 p_GFc = s.p_GCg - s.R_GH.apply(h.p_HCg_InH);
    const Vec3 v_fc = s.v_GCg_InG + cross(s.w_GH_InG, p_GFc - s.p_GCg);
    const Delivery back = deliveryOfFace(v_fc, faceCentreNormal(h, s.R_GH));
    EXPECT_NEAR(back.clubhead_speed_mps, d.clubhead_speed_mps, 1e-12);
    EXPECT_NEAR(back.attack_angle_rad, d.attack_angle_rad, 1e-12);
    EXPECT_NEAR(back.path_rad, d.path_rad, 1e-12);
    EXPECT_NEAR(back.face_angle_rad, d.face_angle_rad, 1e-12);
    EXPECT_NEAR(back.dynamic_loft_rad, d.dynamic_loft_rad, 1e-12);
    EXPECT_EQ(back.toe_m, 0.0);
    EXPECT_EQ(norm(back.w_GH_InG), 0.0);
  }
}

}  // namespace golfdrive::impact
