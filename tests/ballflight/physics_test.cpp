// Physical expectations of the ball-flight model: limits, symmetry,
// balance laws and convergence.
#include <gtest/gtest.h>

#include <cmath>

#include "ballflight/ballflight.h"
#include "core/units.h"

using namespace golfdrive;
using namespace golfdrive::units;
using ballflight::FlightParams;
using ballflight::fly;

namespace {

LaunchConditions drive(double side_rpm = -357.0, double dir_deg = 4.1) {
  return {mphToMps(159.3), degToRad(19.7), degToRad(dir_deg), rpmToRadps(2110.0),
          rpmToRadps(side_rpm)};
}

ballflight::FlightResult flyLaunch(const FlightParams& p, const LaunchConditions& l) {
  return fly(p, ballflight::standAloneStart(l, p.ball));
}

}  // namespace

// Drag and lift off (no air): the flight must be the vacuum parabola, which
// lands back at its launch height after t = 2 v_y / g at x = v_x t.
TEST(BallFlightPhysics, VacuumParabola) {
  for (const char* how : {"zero density", "vacuum model"}) {
    FlightParams p;
    if (std::string(how) == "zero density")
      p.air_density_kgm3 = 0.0;
    else
      p.aero = ballflight::aeroModel("vacuum");
    const auto l = drive();
    const auto v = launchVectorsFromConditions(l).velocity_mps_InG;
    const auto r = flyLaunch(p, l);
    const double t = 2.0 * v.y / p.gravity_mps2;
    ASSERT_TRUE(r.landed);
    // The integrator is exact for a quadratic; the landing root is found
    // to ~1e-13 of a step: micrometres.
    EXPECT_NEAR(r.flight_time_s, t, 1e-9) << how;
    EXPECT_NEAR(r.carry_m, v.x * t, 1e-6) << how;
    EXPECT_NEAR(r.offline_m, v.z * t, 1e-6) << how;
    EXPECT_NEAR(r.apex_m, v.y * v.y / (2.0 * p.gravity_mps2), 1e-6) << how;
    EXPECT_NEAR(r.landing_angle_rad, l.launch_angle_rad, 1e-9) << how;
    EXPECT_NEAR(r.landing_speed_mps, l.ball_speed_mps, 1e-6) << how;
  }
}

// A ball launched straight at the target without sidespin stays on the
// target line exactly: nothing in the model breaks the left/right symmetry.
TEST(BallFlightPhysics, NoSidespinNoDirectionNoOffline) {
  FlightParams p;
  const auto r = flyLaunch(p, drive(0.0, 0.0));
  ASSERT_TRUE(r.landed);
  EXPECT_EQ(r.offline_m, 0.0);
  EXPECT_GT(r.carry_m, ydToM(250.0));
}

// Mirror symmetry about the target line: (direction, sidespin) -> (−, −)
// mirrors the landing point; carry, apex and time are unchanged.
TEST(BallFlightPhysics, MirrorSymmetry) {
  FlightParams p;
  for (double side : {150.0, 800.0, 2500.0}) {
    for (double dir : {0.0, 3.0}) {
      const auto right = flyLaunch(p, drive(side, dir));
      const auto left = flyLaunch(p, drive(-side, -dir));
      EXPECT_GT(right.offline_m, 0.0);
      EXPECT_NEAR(left.offline_m, -right.offline_m, 1e-9);
      EXPECT_NEAR(left.carry_m, right.carry_m, 1e-9);
      EXPECT_NEAR(left.apex_m, right.apex_m, 1e-9);
      EXPECT_NEAR(left.flight_time_s, right.flight_time_s, 1e-12);
    }
  }
}

// In still air drag only removes energy, lift does no work (it is normal to
// the velocity) and the spin-decay moment only slows the spin: total
// mechanical energy (translational + rotational + potential) must never
// increase along the trajectory. Allowed rise per sample: 1e-9 J, far
// below the ~0.5 mJ that drag removes per 10 ms sample at the end.
TEST(BallFlightPhysics, MechanicalEnergyNeverIncreases) {
  FlightParams p;
  p.integrator.sample_interval_s = 0.01;
  for (const auto& l : {drive(), drive(2000.0, -5.0),
                        LaunchConditions{mphToMps(80.0), degToRad(30.0), 0.0, rpmToRadps(8000.0), 0.0}}) {
    const auto r = flyLaunch(p, l);
    ASSERT_GT(r.trajectory.size(), 50u);
    const double m = p.ball.mass_kg, I = p.ball.inertiaOrSolidSphere_kgm2();
    double previous = INFINITY;
    for (const auto& s : r.trajectory) {
      const auto& v = s.velocity_mps_InG;
      const double e = 0.5 * m * dot(v, v) + 0.5 * I * s.spin_rate_radps * s.spin_rate_radps +
                       m * p.gravity_mps2 * s.position_m_InG.y;
      EXPECT_LE(e, previous + 1e-9) << "t = " << s.time_s;
      previous = e;
    }
  }
}

// Tightening the tolerance converges the landing: the default tolerance is
// within 1 mm of a result 1000x tighter, and each decade of tolerance
// brings the answer closer.
TEST(BallFlightPhysics, ConvergesAsToleranceTightens) {
  FlightParams reference;
  reference.integrator.relative_tolerance = reference.integrator.absolute_tolerance = 1e-11;
  const auto l = drive();
  const auto ref = flyLaunch(reference, l);
  double previous_error = INFINITY;
  for (double tol : {1e-5, 1e-6, 1e-7, 1e-8}) {
    FlightParams p;
    p.integrator.relative_tolerance = p.integrator.absolute_tolerance = tol;
    const auto r = flyLaunch(p, l);
    const double error = std::hypot(r.carry_m - ref.carry_m, r.offline_m - ref.offline_m);
    EXPECT_LT(error, previous_error * 1.01 + 1e-9) << "tol " << tol;
    previous_error = error;
    if (tol == 1e-7) {
      EXPECT_LT(error, 1e-3) << "default tolerance";
    }
  }
  EXPECT_LT(previous_error, 1e-4);
}

// Landing is located on the dense output, not at a step end: the landing
// centre height equals one radius, and carry is a smooth function of the
// launch (a located landing moves continuously; a step-end landing would
// jump by a step's length, metres). Finite-difference slopes over 1e-3 and
// 1e-5 m/s agree to 1 %, and lie between carry/v and the vacuum's 2 carry/v.
TEST(BallFlightPhysics, LandingLocatedNotStepped) {
  FlightParams p;
  const auto l = drive();
  const auto r = flyLaunch(p, l);
  EXPECT_NEAR(r.landing_position_m_InG.y, p.ball.radius_m(), 1e-12);
  auto slope = [&](double dv) {
    auto l2 = l;
    l2.ball_speed_mps += dv;
    return (flyLaunch(p, l2).carry_m - r.carry_m) / dv;
  };
  const double coarse = slope(1e-3), fine = slope(1e-5);
  EXPECT_NEAR(fine, coarse, 0.01 * coarse);
  EXPECT_GT(coarse, r.carry_m / l.ball_speed_mps);
  EXPECT_LT(coarse, 2.0 * r.carry_m / l.ball_speed_mps);
}

// Edge cases give finite, correct results.
TEST(BallFlightPhysics, EdgeCases) {
  FlightParams p;
  // Zero spin: no lift, a low drag-only flight, straight.
  auto zero_spin = drive(0.0, 0.0);
  zero_spin.backspin_radps = 0.0;
  const auto z = flyLaunch(p, zero_spin);
  ASSERT_TRUE(z.landed);
  EXPECT_TRUE(std::isfinite(z.carry_m));
  EXPECT_EQ(z.offline_m, 0.0);
  EXPECT_LT(z.carry_m, flyLaunch(p, drive(0.0, 0.0)).carry_m);  // backspin lift carries further
  EXPECT_EQ(z.landing_spin_radps, 0.0);
  // Zero speed from the ground: lands where it is, at once.
  const auto still = flyLaunch(p, LaunchConditions{});
  EXPECT_TRUE(still.landed);
  EXPECT_EQ(still.carry_m, 0.0);
  EXPECT_EQ(still.flight_time_s, 0.0);
  // A downward launch from the ground: lands at once.
  const auto down = flyLaunch(p, LaunchConditions{30.0, degToRad(-10.0), 0.0, 300.0, 0.0});
  EXPECT_TRUE(down.landed);
  EXPECT_EQ(down.carry_m, 0.0);
  // Straight up without spin: comes down where it went up.
  const auto up = flyLaunch(p, LaunchConditions{30.0, degToRad(90.0), 0.0, 0.0, 0.0});
  ASSERT_TRUE(up.landed);
  EXPECT_LT(std::fabs(up.carry_m), 1e-6);
  EXPECT_LT(std::fabs(up.offline_m), 1e-6);
  // Straight up with backspin: the spin axis of a vertical launch is taken
  // as +Z, and the Magnus force then drives the ball along X: finite.
  const auto up_spin = flyLaunch(p, LaunchConditions{30.0, degToRad(90.0), 0.0, 300.0, 0.0});
  ASSERT_TRUE(up_spin.landed);
  EXPECT_TRUE(std::isfinite(up_spin.carry_m) && std::isfinite(up_spin.offline_m));
  // Ball moving with the wind at the wind's speed: no air speed at the
  // start, still a finite result.
  FlightParams windy;
  windy.wind.velocity_mps_InG = {10.0, 0.0, 0.0};
  const auto drift = flyLaunch(windy, LaunchConditions{10.0, 0.0, 0.0, 0.0, 0.0});
  EXPECT_TRUE(drift.landed);
}

// Wind: a headwind shortens, a tailwind lengthens, a crosswind toward +Z
// pushes the ball right. With the log-law profile the wind measured at
// 10 m is stronger above 10 m and weaker below: a drive (apex ≈ 45 m,
// most of its flight above 10 m) loses more to it than to the constant
// 10 m wind. (For low spinning shots the comparison can go either way: a
// headwind also adds lift.)
TEST(BallFlightPhysics, WindEffects) {
  FlightParams calm, head, tail, cross, log_law;
  head.wind.velocity_mps_InG = {-4.47, 0.0, 0.0};
  tail.wind.velocity_mps_InG = {4.47, 0.0, 0.0};
  cross.wind.velocity_mps_InG = {0.0, 0.0, 4.47};
  log_law.wind = head.wind;
  log_law.wind.profile = ballflight::Wind::Profile::LogLaw;
  const auto l = drive(0.0, 0.0);
  const double c = flyLaunch(calm, l).carry_m;
  EXPECT_LT(flyLaunch(head, l).carry_m, c);
  EXPECT_GT(flyLaunch(tail, l).carry_m, c);
  EXPECT_GT(flyLaunch(cross, l).offline_m, ydToM(5.0));
  EXPECT_LT(flyLaunch(log_law, l).carry_m, flyLaunch(head, l).carry_m);
  // The profile itself: zero at the roughness length, the reference speed
  // at the reference height, logarithmic between.
  const auto& w = log_law.wind;
  EXPECT_EQ(norm(w.at(w.roughness_length_m)), 0.0);
  EXPECT_NEAR(norm(w.at(w.reference_height_m)), 4.47, 1e-12);
  EXPECT_NEAR(norm(w.at(1.0)) / 4.47, std::log(1.0 / 0.03) / std::log(10.0 / 0.03), 1e-12);
}

// Air density: the ICAO standard sea-level atmosphere (15 °C, 1013.25 hPa,
// dry) is 1.2250 kg/m³; humid air is lighter; altitude reduces density
// (about -11 % at 1000 m) and lengthens carry by about 1-2 % per 1000 ft
// (data.md).
TEST(BallFlightPhysics, AirDensityFromWeather) {
  ballflight::Weather w;
  EXPECT_NEAR(ballflight::airDensity_kgm3(w), 1.2250, 5e-4);
  w.pressure_hpa = 1013.25;
  EXPECT_NEAR(ballflight::airDensity_kgm3(w), 1.2250, 5e-4);
  ballflight::Weather humid = w;
  humid.relative_humidity_pct = 100.0;
  EXPECT_LT(ballflight::airDensity_kgm3(humid), ballflight::airDensity_kgm3(w));
  // Saturated at 15 °C: e_s ≈ 1705 Pa replaces dry air by vapour, lowering
  // density by e_s (1/R_d − 1/R_v) / T ≈ 0.0078 kg/m³.
  EXPECT_NEAR(ballflight::airDensity_kgm3(w) - ballflight::airDensity_kgm3(humid), 0.0078, 0.0003);
  ballflight::Weather high;
  high.altitude_m = 1000.0;
  EXPECT_NEAR(ballflight::airDensity_kgm3(high) / 1.225, 0.887, 0.01);  // ISA at 15 °C
  EXPECT_NEAR(ballflight::standardPressure_pa(1000.0), 89874.6, 1.0);    // ICAO table
  FlightParams sea, denver;
  ballflight::Weather mile;
  mile.altitude_m = ftToM(5280.0);
  denver.air_density_kgm3 = ballflight::airDensity_kgm3(mile);
  const double gain = flyLaunch(denver, drive()).carry_m / flyLaunch(sea, drive()).carry_m - 1.0;
  EXPECT_GT(gain / 5.28, 0.01);
  EXPECT_LT(gain / 5.28, 0.025);
}

TEST(BallFlightPhysics, BadParametersAreRejected) {
  const auto start = ballflight::standAloneStart(drive(), Ball{});
  FlightParams p;
  p.air_density_kgm3 = -1.0;
  EXPECT_THROW(fly(p, start), std::exception);
  p = FlightParams{};
  p.ball.mass_kg = 0.0;
  EXPECT_THROW(fly(p, start), std::exception);
  p = FlightParams{};
  auto bad = start;
  bad.velocity_mps_InG.x = NAN;
  EXPECT_THROW(fly(p, bad), std::exception);
  EXPECT_THROW(ballflight::aeroModel("no_such_model"), std::exception);
}
