#pragma once
/// @file
/// The robust swing cost: an extension of the thesis's optimisation (it had
/// none), opt-in through `optimize.robustness` (config/optimize_file.h). A
/// candidate schedule is scored by its EXPECTED drive cost over N fixed
/// timing-noise draws of ±h ms instead of by its one nominal swing.
///
/// 1. The nominal swing is SwingCost::evaluate's (thesis Sec. 3.5.3: the
///    imposed centre-face impact at the ball window, the feasibility
///    levels, the hip raise). It decides the candidate's level and where
///    the ball is teed: the tee position this swing needs
///    (SwingEvaluation::p_GBallCentre_m). A candidate that is not a strike
///    (window missed, ground, intersection, range of motion, failure) keeps
///    its nominal cost: the draws cannot rescue an infeasible nominal, and
///    the levels' ranking stays the thesis's.
/// 2. For a strike, each draw k = 1..N shifts every one of the 21 timings
///    by its own offset, uniform in [-h, +h], drawn once from
///    std::mt19937_64(seed) exactly as `golfdrive noise` draws its swings
///    (timing_noise.h: the same offsets as the first N swings of a noise
///    study with that seed and half-width; the sequencing repaired alike).
///    Common random numbers: every candidate sees the same N offsets, so
///    the difference of two candidates' costs is not drowned in sampling
///    noise and a search sees one fixed (piecewise smooth) function.
/// 3. Each draw is a full drive (simulateDrive) with a real ball on the
///    nominal's tee, from the nominal's posture (the hips raised as the
///    nominal's were): struck on the face, off the face or missed, as the
///    noise study decides it (strikeOutcome). Its cost:
///      face       Eq. 3.16, −C + (O/15)² (yd), capped at kFeasibleCap
///      off_face   off_face_penalty_yd
///      missed     miss_penalty_yd (so is a drive a module rejects)
///    The noisy swings' own feasibility (range of motion, ground) is not
///    judged, as the noise study does not judge it: the noise is the
///    golfer's, not a schedule the search may choose.
/// 4. The cost is the mean of the N draws' costs (the nominal swing is not
///    one of them: it is a point of zero probability under the noise, and
///    the mean is then an unbiased estimate of the expectation); a strike
///    beyond the flexible shaft's range adds shaftRangeCost_yd's step to
///    it, and the repair factor multiplies it, as for the nominal cost.
///
/// The draws of one candidate run one after another on the worker that
/// evaluates the candidate; the optimisers spread the candidates of a
/// generation over the workers (optim.h), so every core is busy and the
/// result is the same for any thread count and any worker.

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/drive/drive.h"
#include "scenarios/drive/swing_cost.h"
#include "scenarios/drive/timing_noise.h"

namespace golfdrive::scenarios {

/// `optimize.robustness` (config/optimize_file.h reads it and checks the
/// ranges given there).
struct RobustnessOptions {
  bool enabled = false;              ///< off: the thesis's cost, unchanged
  int draws = 16;                    ///< N, 1..256
  double timing_noise_s = 0.006;     ///< h: the thesis's ±6 ms (Sec. 5.2)
  double miss_penalty_yd = 100.0;    ///< a missed draw's cost, 0..900
  double off_face_penalty_yd = 50.0; ///< an off-face draw's cost, 0..900
  std::uint64_t seed = 1;            ///< of the draws; default: the scenario's seed
};

/// One noisy draw of a candidate.
struct RobustDraw {
  std::string strike;       ///< "face", "off_face", "missed" or "error"
  double cost_yd = 0.0;
  double carry_yd = 0.0, offline_yd = 0.0;  ///< a "face" draw's
  double clubhead_speed_mph = 0.0;          ///< at contact (face and off_face)
  int sequencing_clamps = 0;
};

struct RobustEvaluation {
  SwingEvaluation nominal;  ///< the candidate's own swing (its cost: the nominal cost)
  double cost = kFailureCost;  ///< the robust cost (= nominal.cost when not scored)
  bool scored = false;         ///< the draws ran (the nominal is a strike)
  int struck = 0, off_face = 0, missed = 0, errors = 0;
  double mean_draw_cost_yd = 0.0;
  double struck_mean_carry_yd = 0.0, struck_carry_sd_yd = 0.0;  ///< over the "face" draws
  std::vector<RobustDraw> draws;
};

/// SwingCost plus the draws: one pool of workers, each with its golfer
/// system (SwingCost's) and its own club and drive setup for the draws.
class RobustSwingCost {
public:
  /// InputError for options outside RobustnessOptions' ranges.
  RobustSwingCost(const SwingOptimizationSetup& setup, const RobustnessOptions& options, int workers);
  ~RobustSwingCost();
  RobustSwingCost(const RobustSwingCost&) = delete;
  RobustSwingCost& operator=(const RobustSwingCost&) = delete;

  const SwingCost& nominalCost() const { return m_cost; }
  const RobustnessOptions& options() const { return m_options; }
  /// The draws' offsets (s), the same for every candidate.
  const std::vector<Timings>& offsets() const { return m_offsets; }

  /// The robust cost of x on `worker` (deterministic: the same x gives the
  /// same result on any worker). `abandon_above` reaches the nominal swing
  /// (SwingCost::evaluate): a nominal stopped above it is a penalty level,
  /// whose cost is the robust cost too.
  RobustEvaluation evaluate(const std::vector<double>& x, int worker,
                            double abandon_above = std::numeric_limits<double>::infinity());

private:
  struct DrawWorker;
  RobustDraw runDraw(DrawWorker& w, const Timings& offsets_s) const;

  SwingCost m_cost;
  RobustnessOptions m_options;
  std::vector<Timings> m_offsets;
  std::vector<std::unique_ptr<DrawWorker>> m_draw_workers;
};

}  // namespace golfdrive::scenarios
