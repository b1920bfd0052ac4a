// The ball-flight extensions (ballflight/extensions.h) that a diagnosis
// fits: at its baseline each changes nothing, inside its bounds it changes
// the carry (so a fit can see it), and names and keys are unique.
#include <gtest/gtest.h>

#include <set>

#include "ballflight/extensions.h"
#include "core/units.h"

namespace golfdrive::ballflight {
namespace {

LaunchConditions drive() {
  LaunchConditions l;
  l.ball_speed_mps = units::mphToMps(160.0);
  l.launch_angle_rad = units::degToRad(12.0);
  l.backspin_radps = units::rpmToRadps(2500.0);
  l.sidespin_radps = units::rpmToRadps(300.0);
  return l;
}

FlightResult flyWith(const FlightExtension& e, const std::vector<double>& values) {
  FlightParams p;
  LaunchConditions l = drive();
  e.apply(values.data(), p, l);
  return fly(p, standAloneStart(l, p.ball));
}

std::vector<double> baselines(const FlightExtension& e) {
  std::vector<double> v;
  for (const auto& q : e.parameters) v.push_back(q.baseline);
  return v;
}

TEST(FlightExtensions, BaselineChangesNothingAndTheBoundsMoveTheBall) {
  const FlightParams plain;
  const FlightResult reference = fly(plain, standAloneStart(drive(), plain.ball));
  std::set<std::string> names, keys;
  ASSERT_FALSE(flightExtensions().empty());
  for (const auto& e : flightExtensions()) {
    EXPECT_TRUE(names.insert(e.name).second) << e.name;
    const std::vector<double> base = baselines(e);
    // Exactly the plain model: the baseline is the model itself.
    const FlightResult at_base = flyWith(e, base);
    EXPECT_EQ(at_base.carry_m, reference.carry_m) << e.name;
    EXPECT_EQ(at_base.offline_m, reference.offline_m) << e.name;
    for (std::size_t k = 0; k < e.parameters.size(); ++k) {
      const ExtensionParameter& q = e.parameters[k];
      EXPECT_TRUE(keys.insert(q.key).second) << q.key;
      EXPECT_LT(q.lower, q.baseline) << q.key;
      EXPECT_GT(q.upper, q.baseline) << q.key;
      EXPECT_GT(q.difference_step, 0.0) << q.key;
      // Half-way to a bound the landing point moves by more than 1 cm: a
      // parameter the flight cannot feel could not be fitted.
      std::vector<double> v = base;
      v[k] = 0.5 * (q.baseline + q.upper);
      const FlightResult moved = flyWith(e, v);
      const double dx = moved.carry_m - reference.carry_m, dz = moved.offline_m - reference.offline_m;
      EXPECT_GT(dx * dx + dz * dz, 1e-4) << q.key;
    }
  }
}

}  // namespace
}  // namespace golfdrive::ballflight
