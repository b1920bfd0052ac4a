#pragma once
/// @file
/// Shaft tuning from measured deflections (thesis Sec. 4.2, Table 4.3):
/// fits a club's EI(x), GJ and damping to measured swings.

#include <string>
#include <vector>

#include "shaft/club_description.h"
#include "shaft/prescribed_grip.h"

namespace golfdrive::shaft {

/// One measured swing: the grip motion that drove it and the deflections
/// measured at `time_s` (the same clock), with the instant of impact.
struct MeasuredSwing {
  GripMotion grip;
  std::vector<double> time_s;
  std::vector<ShaftDeflection> deflection;
  double impact_time_s = 0.0;
  bool has_twist = true;  ///< false: the record carries no twist (twist_rad ignored)
};

struct ShaftTuningOptions {
  double train_fraction = 0.8;   ///< the rest are the test swings (at least one)
  std::uint64_t seed = 1;        ///< which swings are train and test
  bool fit_torsion = true;       ///< GJ scale (the twist record must carry it)
  bool fit_damping = true;       ///< the bending damping ratio
  int max_iterations = 25;       ///< Levenberg–Marquardt iterations
  int threads = 1;               ///< swings simulated in parallel
  PrescribedGripOptions simulation{0.2, 1e-5, 2e-3, 9.81};
};

/// Mean absolute error of the deflections at impact over a set of swings,
/// and the standard deviation of the absolute errors (thesis Table 4.3
/// gives MAE ± SD). Twist over the swings that carry it (twist_swings).
struct DeflectionError {
  double toe_down_m = 0.0, lead_m = 0.0, twist_rad = 0.0;
  double toe_down_sd_m = 0.0, lead_sd_m = 0.0, twist_sd_rad = 0.0;
  std::size_t twist_swings = 0;
};

struct ShaftTuningResult {
  ClubDescription fitted;             ///< the start club with the fitted EI, GJ, damping
  std::vector<double> ei_nodes_Nm2;   ///< fitted EI at the nodes below
  std::vector<double> node_x_m;       ///< nodes: clamp to tip of the installed shaft
  std::vector<std::size_t> train, test;
  DeflectionError train_mae, test_mae;  ///< at impact, as thesis Table 4.3
  DeflectionError start_test_mae;       ///< the start club's, for comparison
  DeflectionError start_train_mae;
  double gj_scale = 1.0;                ///< fitted GJ(x) / start GJ(x)
  int iterations = 0, simulations = 0;
  bool converged = false;
};

/// Fits EI(x) (a cubic: log EI at four nodes from the trail-hand clamp to
/// the tip; the butt end inside the hands cannot be seen by the swing and
/// keeps the start profile's shape), a GJ scale and the bending damping
/// ratio of `start` to the deflection histories of the training swings by
/// Levenberg–Marquardt (optim), with a smoothness prior on the third
/// difference of ln EI at the nodes (tuning.cpp: the EI fit alone is a flat
/// valley), then reports the impact MAE on train and test.
ShaftTuningResult tuneShaft(const ClubDescription& start, const std::vector<MeasuredSwing>& swings,
                            const ShaftTuningOptions& options);

}  // namespace golfdrive::shaft
