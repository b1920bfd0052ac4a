// The impact against published numbers and closed forms: the planar
// closed form of data.md (Penner 2001; Petersen & McPhee 2009) when the
// head's inertia is isotropic and its CG on the face normal; the driver
// smash factor; independence of the speed scale.
#include <gtest/gtest.h>

#include <cmath>

#include "impact_test_support.h"

namespace golfdrive::impact {
using namespace testing;
namespace {

// A head whose inertia is isotropic (I_y about every axis) with its CG a
// depth d behind the face centre along the face normal.
Clubhead planarHead(double d_m, double I_y) {
  Clubhead h;
  h.inertia_about_cg_InH = {I_y, I_y, I_y, 0.0, 0.0, 0.0};
  const double L = h.loft_rad;
  h.p_HCg_InH = Vec3{std::cos(L), std::sin(L), 0.0} * (-d_m);
  return h;
}

}  // namespace

TEST(ImpactClosedForm, PlanarCentreStrikeMatchesDataMd) {
  // data.md: v_n = (1+e) V cos θ / (1 + m/M),
  // v_t = V sin θ / (1/k + 1 + m/M + m d²/I_y), ω = v_t / (k r).
  const double d = 0.040, I_y = 4500e-7;
  const Clubhead h = planarHead(d, I_y);
  const Ball b;
  const ImpactModel model = impactModel("petersen_mcphee");
  for (double speed_mph : {60.0, 100.0, 125.0}) {
    for (double loft_deg : {8.0, 10.5, 14.0}) {
      SCOPED_TRACE(loft_deg);
      // Attack angle chosen so that the spin loft θ = loft − attack varies.
      const double attack_deg = -3.0;
      const Delivery del = delivery(speed_mph, loft_deg, attack_deg);
      const ImpactResult r = impactFromDelivery(del, h, b, model);
      ASSERT_TRUE(r.on_face);
      ASSERT_FALSE(r.sliding);
      const double V = del.clubhead_speed_mps;
      const double theta = units::degToRad(loft_deg - attack_deg);
      const double m = b.mass_kg, M = h.mass_kg, e = h.cor_at_centre;
      const double k = b.inertiaOrSolidSphere_kgm2() / (m * b.radius_m() * b.radius_m());
      const double v_n = (1 + e) * V * std::cos(theta) / (1 + m / M);
      const double v_t = V * std::sin(theta) / (1 / k + 1 + m / M + m * d * d / I_y);
      const double w = v_t / (k * b.radius_m());
      const Vec3& n = r.n_contact_InG;
      // 1e-12 relative: the same formula evaluated two ways, round-off only.
      EXPECT_NEAR(dot(r.ball_velocity_InG, n), v_n, 1e-12 * v_n);
      EXPECT_NEAR(norm(r.ball_velocity_InG - n * dot(r.ball_velocity_InG, n)), v_t, 1e-12 * v_n);
      EXPECT_NEAR(norm(r.ball_spin_InG), w, 1e-10 * w);
      EXPECT_NEAR(r.launch.backspin_radps, w, 1e-10 * w);  // all of it backspin
      EXPECT_NEAR(r.launch.sidespin_radps, 0.0, 1e-9 * w);
      EXPECT_NEAR(r.launch.launch_direction_rad, 0.0, 1e-12);
    }
  }
}

TEST(ImpactClosedForm, FrictionlessFaceLaunchesAlongTheNormalWithoutSpin) {
  // μ = 0: the closure must slide with a purely normal impulse; the ball
  // leaves along n with no spin, at the normal speed of the closed form.
  Clubhead h = planarHead(0.040, 4500e-7);
  h.friction_coefficient = 0.0;
  const Ball b;
  const Delivery del = delivery(100.0, 12.0, 2.0, 3.0, -1.0);
  const ImpactResult r = impactFromDelivery(del, h, b, impactModel("petersen_mcphee"));
  EXPECT_TRUE(r.sliding);
  const Vec3 v_hat = r.ball_velocity_InG / norm(r.ball_velocity_InG);
  EXPECT_NEAR(norm(v_hat - r.n_contact_InG), 0.0, 1e-12);
  EXPECT_NEAR(norm(r.ball_spin_InG), 0.0, 1e-9);
  const Vec3 v_fc{std::cos(del.attack_angle_rad) * std::cos(del.path_rad), std::sin(del.attack_angle_rad),
                  std::cos(del.attack_angle_rad) * std::sin(del.path_rad)};
  const double V_n = del.clubhead_speed_mps * dot(v_fc, r.n_contact_InG);
  const double expected = (1 + h.cor_at_centre) * V_n / (1 + b.mass_kg / h.mass_kg);
  EXPECT_NEAR(norm(r.ball_velocity_InG), expected, 1e-12 * expected);
}

TEST(ImpactClosedForm, CentreStrikeSmashFactorOfAModernDriver) {
  // Tour drivers reach ball speed ≈ 1.48–1.50 × clubhead speed; the issue
  // asks 1.44–1.52 for the default head at 10.5° loft, centre strike.
  for (const auto& name : impactModelNames()) {
    SCOPED_TRACE(name);
    const ImpactResult r =
        impactFromDelivery(delivery(100.0, 10.5), Clubhead{}, Ball{}, impactModel(name));
    const double smash = r.launch.ball_speed_mps / units::mphToMps(100.0);
    EXPECT_GE(smash, 1.44);
    EXPECT_LE(smash, 1.52);
    // Launch below the loft and a driver's backspin (2000–3500 rpm at 100 mph).
    EXPECT_LT(r.launch.launch_angle_rad, units::degToRad(10.5));
    EXPECT_GT(units::radpsToRpm(r.launch.backspin_radps), 2000.0);
    EXPECT_LT(units::radpsToRpm(r.launch.backspin_radps), 3500.0);
  }
}

TEST(ImpactClosedForm, AddedMassRaisesBallSpeedAsMomentumPredicts) {
  // Danaei's added head mass alone enters through m/M in v_n: the ratio of
  // ball speeds follows (1 + m/M0)/(1 + m/(M0+ΔM)) to within the small
  // tangential terms (1e-4 of the speed at 10.5° loft).
  const Clubhead h;
  const Ball b;
  const ImpactModel plain = impactModel("petersen_mcphee");
  const ImpactModel adjusted = impactModel("petersen_mcphee_adjusted");
  ImpactModel mass_only = plain;
  mass_only.adjustments.added_head_mass_kg = adjusted.adjustments.added_head_mass_kg;
  const double dM = mass_only.adjustments.added_head_mass_kg;
  EXPECT_GT(dM, 0.0);
  EXPECT_LT(dM, 0.003);  // "less than 3 g" (Danaei et al. 2020)
  const ImpactResult r0 = impactFromDelivery(delivery(100, 10.5), h, b, plain);
  const ImpactResult r1 = impactFromDelivery(delivery(100, 10.5), h, b, mass_only);
  const double expected = (1 + b.mass_kg / h.mass_kg) / (1 + b.mass_kg / (h.mass_kg + dM));
  EXPECT_NEAR(r1.launch.ball_speed_mps / r0.launch.ball_speed_mps, expected, 1e-4);
  // The ball-centre offset toward the sole lowers backspin and launch
  // (Danaei et al. cut the original model's spin excess this way).
  const ImpactResult r2 = impactFromDelivery(delivery(100, 10.5), h, b, adjusted);
  EXPECT_LT(r2.launch.backspin_radps, r1.launch.backspin_radps);
  EXPECT_LT(r2.launch.launch_angle_rad, r1.launch.launch_angle_rad);
}

TEST(ImpactClosedForm, SmashFactorAndAnglesIndependentOfSpeedScale) {
  // Rigid-body impulse–momentum is linear in the velocities: scaling every
  // velocity scales the ball's velocity and spin alike.
  const Clubhead h;
  const Ball b;
  const ImpactModel model = impactModel(kDefaultImpactModel);
  Delivery base = delivery(60.0, 11.0, 2.0, 3.0, -1.5, 12.0, -6.0);
  base.w_GH_InG = {3.0, -8.0, 20.0};
  const ImpactResult r0 = impactFromDelivery(base, h, b, model);
  for (double scale : {0.5, 1.7, 2.2}) {
    Delivery d = base;
    d.clubhead_speed_mps *= scale;
    d.w_GH_InG = d.w_GH_InG * scale;
    const ImpactResult r = impactFromDelivery(d, h, b, model);
    // 1e-12: round-off only.
    EXPECT_NEAR(r.launch.ball_speed_mps / d.clubhead_speed_mps,
                r0.launch.ball_speed_mps / base.clubhead_speed_mps, 1e-12);
    EXPECT_NEAR(r.launch.launch_angle_rad, r0.launch.launch_angle_rad, 1e-12);
    EXPECT_NEAR(r.launch.launch_direction_rad, r0.launch.launch_direction_rad, 1e-12);
    EXPECT_NEAR(r.launch.backspin_radps / scale, r0.launch.backspin_radps, 1e-9 * r0.launch.backspin_radps);
    EXPECT_NEAR(r.launch.sidespin_radps / scale, r0.launch.sidespin_radps, 1e-9 * r0.launch.backspin_radps);
  }
}

}  // namespace golfdrive::impact
