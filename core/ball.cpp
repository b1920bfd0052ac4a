#include "core/ball.h"

#include <cstdio>

namespace golfdrive {
namespace {

std::string rangeText(double value, double lo, double hi, const char* unit) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "= %.6g is outside [%.6g, %.6g] %s", value, lo, hi, unit);
  return buf;
}

}  // namespace

BallProblem findBallProblem(const Ball& b) {
  if (!(b.mass_kg >= 1e-3 && b.mass_kg <= 1.0)) return {"mass_kg", rangeText(b.mass_kg, 1e-3, 1.0, "kg")};
  if (!(b.diameter_m >= 0.01 && b.diameter_m <= 0.2))
    return {"diameter_m", rangeText(b.diameter_m, 0.01, 0.2, "m")};
  const double r = b.radius_m();
  const double k = b.inertiaOrSolidSphere_kgm2() / (b.mass_kg * r * r);
  if (!(k >= 0.05 && k <= 2.0 / 3.0 + 1e-12))
    return {"inertia_kgm2", "gives I/(m r²) " + rangeText(k, 0.05, 2.0 / 3.0, "") +
                                " (2/3 is a thin shell, 0.4 a solid sphere)"};
  return {};
}

}  // namespace golfdrive
