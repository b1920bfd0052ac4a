// The impact extensions (impact/extensions.h) that a diagnosis fits: at
// its baseline each leaves the clubhead, and so the launch, exactly as the
// model has it; inside its bounds it changes the launch; names and keys are
// unique.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "../common/extension_checks.h"

#include "core/units.h"
#include "impact/extensions.h"

namespace golfdrive::impact {
namespace {

// A slightly off-centre strike, so that the CG and bulge matter too.
Delivery delivery() {
  Delivery d;
  d.clubhead_speed_mps = units::mphToMps(105.0);
  d.attack_angle_rad = units::degToRad(3.0);
  d.dynamic_loft_rad = units::degToRad(12.0);
  d.toe_m = 0.012;
  d.up_m = 0.006;
  return d;
}

LaunchConditions launchWith(const HeadExtension& e, const std::vector<double>& values) {
  Clubhead head;
  e.apply(values.data(), head);
  return impactFromDelivery(delivery(), head, Ball{}, impactModel(kDefaultImpactModel)).launch;
}

TEST(HeadExtensions, BaselineChangesNothingAndTheBoundsMoveTheLaunch) {
  const LaunchConditions reference =
      impactFromDelivery(delivery(), Clubhead{}, Ball{}, impactModel(kDefaultImpactModel)).launch;
  test_support::SeenNames seen;
  ASSERT_FALSE(headExtensions().empty());
  for (const auto& e : headExtensions()) {
    test_support::expectWellFormed(e.name, e.parameters, seen);
    // The baseline is the default head, to the last bit: mm keys converted
    // to m and back must return the same double.
    const LaunchConditions at_base = launchWith(e, test_support::baselineValues(e.parameters));
    EXPECT_TRUE(at_base.ball_speed_mps == reference.ball_speed_mps &&
                at_base.backspin_radps == reference.backspin_radps &&
                at_base.sidespin_radps == reference.sidespin_radps)
        << e.name;
    // Half-way to a bound some launch number moves by more than 0.01 % of
    // its value or 1 rpm: a parameter the launch cannot feel could not be fitted.
    for (std::size_t k = 0; k < e.parameters.size(); ++k) {
      const LaunchConditions moved = launchWith(e, test_support::halfwayToUpper(e.parameters, k));
      const bool speed = std::fabs(moved.ball_speed_mps - reference.ball_speed_mps) > 1e-4 * reference.ball_speed_mps;
      const bool spin = std::fabs(moved.backspin_radps - reference.backspin_radps) > units::rpmToRadps(1.0) ||
                        std::fabs(moved.sidespin_radps - reference.sidespin_radps) > units::rpmToRadps(1.0);
      EXPECT_TRUE(speed || spin) << e.parameters[k].key;
    }
  }
}

}  // namespace
}  // namespace golfdrive::impact
