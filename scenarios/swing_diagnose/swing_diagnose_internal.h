#pragma once
// Internal pieces of diagnose-swing shared by its .cpp files.
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "scenarios/swing_diagnose/swing_diagnose.h"

namespace golfdrive::scenarios::swingdiag {

/// A model swing on the normalised grid and its drive.
struct ModelSwing {
  bool ok = false;             ///< simulated and its events found
  std::string failure;         ///< why not
  NormalisedSwing swing;
  bool struck = false;
  double clubhead_speed_mph = 0.0;   ///< face centre crossing its address X plane
  double carry_yd = 0.0;             ///< when struck
};

/// Runs model drives: one rig (address pose solved once, a club per
/// worker) and setup per worker, every result cached by its point so a
/// fit's repeated points (a fold fit's start and first Jacobian are the
/// full fit's) cost nothing. Results depend only on the point.
class ModelEvaluator {
public:
  ModelEvaluator(const DriveSetup& setup, int threads, bool events_by_speed);
  /// The drive of `golfer` under `schedule`; `key` identifies the point
  /// (candidate values and timings) for the cache.
  ModelSwing evaluate(const golfer::GolferParams& golfer, const golfer::ActivationSchedule& schedule,
                      const std::vector<double>& key, int worker);
  int threads() const { return int(m_rigs.size()); }
  const DriveSetup& setup() const { return m_setup; }
  int simulations() const;

private:
  DriveSetup m_setup;
  bool m_events_by_speed;
  std::vector<DriveSetup> m_setups;
  std::vector<DriveAtAddress> m_rigs;
  mutable std::mutex m_mutex;
  std::map<std::vector<double>, ModelSwing> m_cache;
  int m_simulations = 0;
};

/// The comparison: the measured swing, the channels both have, each
/// point's scale (the measured SD, else the channel's noise sd) and the
/// held-out blocks.
struct Comparison {
  const NormalisedSwing* measured = nullptr;
  std::vector<std::string> channels;
  std::vector<std::vector<double>> scale;   // [channel][grid point], SI
  std::vector<int> block_of_point;          // grid point -> block
  std::vector<int> fold_of_block;
  int folds = 5;
};

/// z = (measured − model)/scale per channel and grid point; NaN where the
/// measured swing has no value; kFailedZ everywhere for a failed model.
inline constexpr double kFailedZ = 30.0;
std::vector<std::vector<double>> zResiduals(const Comparison& c, const ModelSwing& model);

/// Per-block Σ z² (NaN points left out).
std::vector<double> blockLoss(const Comparison& c, const std::vector<std::vector<double>>& z);

/// Noise sd per channel from measured − model on the grid: Gasser, Sroka &
/// Jennen-Steinmetz (1986) pseudo-residuals (r_{i−1} − 2r_i + r_{i+1})/√6,
/// which a smooth model error leaves out; floored at kNoiseFloor.
inline constexpr double kNoiseFloorAngle_rad = 0.0017453292519943296;   ///< 0.1 deg
inline constexpr double kNoiseFloorLength_m = 0.001;
double noiseSd(const std::vector<double>& residual, bool is_length);

/// Residual structure of measured − model.
ResidualStructure residualStructure(const Comparison& c, const NormalisedSwing& model);

/// The golfer with candidate values applied.
golfer::GolferParams candidateGolfer(const golfer::GolferParams& base, const SwingCandidate& cand,
                                     const std::vector<double>& values);

}  // namespace golfdrive::scenarios::swingdiag
