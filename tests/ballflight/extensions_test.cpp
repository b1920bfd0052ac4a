// The ball-flight extensions (ballflight/extensions.h) that a diagnosis
// fits: at its baseline each changes nothing, inside its bounds it changes
// the carry (so a fit can see it), and names and keys are unique.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "../common/extension_checks.h"

#include "ballflight/extensions.h"
#include "core/units.h"

namespace golfdrive::ballflight {
namespace {

// 160 mph, 12 deg up, straight at the target, 2500 rpm back, 300 rpm side.
LaunchConditions drive() {
  return {units::mphToMps(160.0), units::degToRad(12.0), 0.0, units::rpmToRadps(2500.0), units::rpmToRadps(300.0)};
}

FlightResult flyWith(const FlightExtension& e, const std::vector<double>& values) {
  FlightParams p;
  LaunchConditions l = drive();
  e.apply(values.data(), p, l);
  return fly(p, standAloneStart(l, p.ball));
}

TEST(FlightExtensions, BaselineChangesNothingAndTheBoundsMoveTheBall) {
  const FlightParams plain;
  const FlightResult reference = fly(plain, standAloneStart(drive(), plain.ball));
  test_support::SeenNames seen;
  ASSERT_FALSE(flightExtensions().empty());
  for (const auto& e : flightExtensions()) {
    test_support::expectWellFormed(e.name, e.parameters, seen);
    // Exactly the plain model: the baseline is the model itself.
    const FlightResult at_base = flyWith(e, test_support::baselineValues(e.parameters));
    EXPECT_TRUE(at_base.carry_m == reference.carry_m && at_base.offline_m == reference.offline_m) << e.name;
    // Half-way to a bound the landing point moves by more than 1 cm: a
    // parameter the flight cannot feel could not be fitted.
    for (std::size_t k = 0; k < e.parameters.size(); ++k) {
      const FlightResult moved = flyWith(e, test_support::halfwayToUpper(e.parameters, k));
      EXPECT_GT(std::hypot(moved.carry_m - reference.carry_m, moved.offline_m - reference.offline_m), 0.01)
          << e.parameters[k].key;
    }
  }
}

}  // namespace
}  // namespace golfdrive::ballflight
