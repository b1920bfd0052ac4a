#pragma once
/// @file
/// The ball's one reader: a `ball` section (of a scenario, a flight file or
/// a clubhead file), golf units in the key names, every key optional:
///   mass_g          1-200     (default 45.93, conventions.md)
///   diameter_mm     10-200    (default 42.67)
///   inertia_gcm2    1-1000    about a diameter (default: solid sphere,
///                             0.4·m·r², following mass and diameter)
/// The ball as a whole must pass findBallProblem() (core/ball.h); unknown
/// keys are rejected.

#include "core/ball.h"
#include "scenarios/config/yaml_reader.h"

namespace golfdrive::scenarios {

/// `section`'s keys over the defaults of Ball; InputError names the file,
/// line and key.
Ball readBall(const YamlMap& section);

}  // namespace golfdrive::scenarios
