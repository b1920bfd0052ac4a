// Flies the thesis's nominal launch (Table 5.5: 165.9 mph, 11.3 deg,
// 2626 rpm; carry 281 yd) through the installed library and prints the
// carry in yards, which the test checks.
#include <cstdio>

#include "ballflight/ballflight.h"
#include "core/units.h"

int main() {
  using namespace golfdrive;
  LaunchConditions launch;
  launch.ball_speed_mps = units::mphToMps(165.9);
  launch.launch_angle_rad = units::degToRad(11.3);
  launch.backspin_radps = units::rpmToRadps(2626.0);
  const ballflight::FlightParams params;
  const ballflight::FlightResult r = ballflight::fly(params, ballflight::standAloneStart(launch, params.ball));
  std::printf("%.1f\n", units::mToYd(r.carry_m));
  return r.landed ? 0 : 1;
}
