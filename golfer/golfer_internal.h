#pragma once
// Internal to golfer/: the muscle generators as data (muscles.cpp), shared
// by the Simbody force (system.cpp) and the recorded outputs.
#include <vector>

#include "golfer/golfer.h"

namespace golfdrive::golfer {

/// A joint's pair of generators: downswing (acting along ds_sign) and
/// backswing (opposite), each with its own T_max, omega_max and timing.
struct Generator {
  Coord coord;
  double ds_sign;
  double T_ds, T_bs, omega_ds, omega_bs;
  double bs_on, bs_off, ds_on, ds_off;
};

std::vector<Generator> generators(const MuscleParams& m, const ActivationSchedule& s);
/// Net torque of both generators of `g` at time t and joint rate u.
double generatorTorque(const MuscleParams& m, const Generator& g, double t, double u);
/// The muscle parameters the system uses: the golfer's, with the pelvis_range
/// extension's passive curve when it is on (equal to g.muscles when off).
MuscleParams effectiveMuscles(const GolferParams& g);
/// The lumbar extension's generator pair: the torso pair's timings, ω_max
/// and direction, with the lumbar maximum torque (`gens` holds the torso's).
Generator lumbarGenerator(const MuscleParams& m, const LumbarExtension& l,
                          const std::vector<Generator>& gens);
/// Throws InputError unless the body size and muscle strengths are physical.
void validateGolfer(const GolferParams& g);

void addOutputs(const MuscleParams& m, const ActivationSchedule& s,
                const std::vector<Generator>& gens, double t,
                const std::array<double, kNumCoords>& q, const std::array<double, kNumCoords>& u,
                GeneratorOutput& out);

}  // namespace golfdrive::golfer
