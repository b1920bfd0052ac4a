#pragma once
/// @file
/// The golf ball, one definition for the impact and the flight: mass,
/// diameter and moment of inertia about a diameter, SI, with the one check
/// of what a ball may physically be.

#include <string>

namespace golfdrive {

/// Defaults: the ball of the Rules of Golf (conventions.md), 45.93 g and
/// 42.67 mm, a solid sphere (0.4·m·r² = 83.63 g·cm², the value Danaei et
/// al. (2020) used).
struct Ball {
  double mass_kg = 0.04593;
  double diameter_m = 0.04267;
  /// About a diameter; <= 0 means the solid sphere's 0.4·m·r², which then
  /// follows the mass and diameter.
  double inertia_kgm2 = 0.0;

  double radius_m() const { return 0.5 * diameter_m; }
  double inertiaOrSolidSphere_kgm2() const {
    return inertia_kgm2 > 0.0 ? inertia_kgm2 : 0.4 * mass_kg * radius_m() * radius_m();
  }
};

/// The first property of a ball that is not physical: the struct field and
/// what is wrong, with the accepted range. `field` is empty when all is well.
struct BallProblem {
  std::string field;
  std::string message;
};
/// Mass 1 g to 1 kg; diameter 10 to 200 mm; I/(m r²) from 0.05 to 2/3
/// (2/3 is a thin shell, 0.4 a solid sphere; a real ball's core and cover
/// keep it near 0.4). NaN fails every range.
BallProblem findBallProblem(const Ball& ball);

}  // namespace golfdrive
