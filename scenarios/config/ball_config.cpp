#include "scenarios/config/ball_config.h"

#include "core/units.h"

namespace golfdrive::scenarios {

Ball readBall(const YamlMap& m) {
  Ball ball;
  ball.mass_kg = units::gToKg(m.number("mass_g", {1.0, 200.0}, units::kgToG(ball.mass_kg)));
  ball.diameter_m = units::mmToM(m.number("diameter_mm", {10.0, 200.0}, units::mToMm(ball.diameter_m)));
  if (m.has("inertia_gcm2")) ball.inertia_kgm2 = units::gcm2ToKgm2(m.number("inertia_gcm2", {1.0, 1000.0}));
  m.finish();
  const BallProblem p = findBallProblem(ball);
  if (!p.field.empty()) {
    const std::string key = p.field == "inertia_kgm2" ? "inertia_gcm2"
                            : p.field == "mass_kg"    ? "mass_g"
                                                      : "diameter_mm";
    m.fail(m.has(key) ? key : "", "ball " + p.field + " " + p.message);
  }
  return ball;
}

}  // namespace golfdrive::scenarios
