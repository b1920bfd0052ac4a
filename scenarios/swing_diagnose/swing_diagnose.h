#pragma once
/// @file
/// `golfdrive diagnose-swing`: measured swing kinematics against the golfer
/// model's swing (docs/swing_diagnose.md). Both swings are normalised by
/// their events (address 0 %, top of the backswing kTopPercent, impact
/// 100 %) onto one grid; the residuals' structure per joint and phase says
/// what the model gets wrong; a catalog of named golfer-model extensions,
/// each fitted by Levenberg–Marquardt and scored on held-out time blocks,
/// gives the cause (or none) with the ball-flight diagnose's verdict (a
/// one-sided paired z of held-out losses, Bonferroni over the catalog) and
/// the gain in the measured kinematics and in the drive.

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/extension.h"
#include "golfer/golfer.h"
#include "scenarios/drive/drive.h"
#include "scenarios/io/swing_kinematics.h"

namespace golfdrive::scenarios {

// ------------------------------------------------------------ normalisation

/// Where the top of the backswing sits on the normalised clock: elite
/// drivers' backswing takes about three times their downswing (tempo
/// 3:1, Novosel & Garrity 2004; the thesis's nominal model swing: top 0.86 s,
/// impact 1.17 s, 73 %).
inline constexpr double kTopPercent = 75.0;
/// The common grid: 0, 1, ..., 100 % of address-to-impact.
inline constexpr int kSwingGridPoints = 101;

/// Time (s) at swing progress `percent`: piecewise linear through address
/// (0 %), top (kTopPercent) and impact (100 %).
double timeAtPercent(const SwingEventTimes& events, double percent);

/// One channel on the grid, SI; `sd` empty without SD data; NaN where the
/// data has no sample on both sides.
struct NormalisedChannel {
  std::string name;
  bool is_length = false;
  std::vector<double> value, sd;
};

struct NormalisedSwing {
  std::vector<double> percent;               ///< the grid
  std::vector<NormalisedChannel> channels;
  SwingEventTimes events;
  double impact_clubhead_speed_mps = 0.0;    ///< at impact; NaN when not measured
  const NormalisedChannel* channel(const std::string& name) const;
};

/// Linear interpolation of every channel at the grid's times.
NormalisedSwing normaliseSwing(const SwingKinematics& k, const SwingEventTimes& events);

/// The swing's phases on the normalised clock: backswing (address to top),
/// early and late downswing (top to the downswing's middle, to impact).
struct SwingPhase {
  std::string name;
  double from_percent, to_percent;
};
const std::vector<SwingPhase>& swingPhases();

// ------------------------------------------------------------------ catalog

/// A named golfer-model extension: its parameters (each with the value at
/// which it changes nothing and its plausible bounds) and how they change
/// the golfer. `apply` gets the values in the order of `parameters`. A
/// golfer extension (golfer/extensions.h: lumbar, pelvis_range,
/// shoulder_girdle) joins with one entry whose `apply` switches it on and
/// sets its parameters by name. Extensions keep the address pose (their
/// coordinates are zero there), so one address solve serves every point.
struct SwingCandidate {
  std::string name;
  std::string description;
  std::vector<ExtensionParameter> parameters;
  std::function<void(const double* values, golfer::GolferParams& golfer)> apply;
  std::vector<std::string> nests;   ///< candidates that are special cases of this one
  /// Where the fit starts, in `parameters` order; empty: at the baselines
  /// (an extension whose parameters act only away from its baseline).
  std::vector<double> start;
};

/// The catalog, in its fixed order.
const std::vector<SwingCandidate>& swingCandidateCatalog();
/// The candidate named `name`; throws InputError naming the known ones.
const SwingCandidate& swingCandidateNamed(const std::string& name);

// ------------------------------------------------------------------- task

struct SwingDiagnoseOptions {
  std::uint64_t seed = 1;    ///< the held-out blocks' fold split
  int blocks = 20;           ///< contiguous time blocks of the grid, the held-out items
  int folds = 5;
  int threads = 1;
  double family_alpha = 0.01;   ///< as the ball-flight diagnose
  /// Re-fit the scenario's 25 timings to the data ("best timings") before
  /// the candidates, which start from them.
  bool fit_timings = true;
  int timing_iterations = 6;    ///< Levenberg–Marquardt iterations of the timing fit
  int candidate_iterations = 8;
  /// Iterations of each fold's fit, started at the full-data fit (whose
  /// Jacobian it reuses): from there one or two Gauss–Newton steps reach a
  /// training set's minimum.
  int fold_iterations = 2;
  std::vector<std::string> candidates;   ///< catalog names; empty: the whole catalog
  bool fit_catalog = true;      ///< false: the comparison alone (what is wrong), cause none
  std::optional<std::array<double, 3>> events;   ///< address, top, impact (s) of the measured swing
  /// Progress of each stage ("timings", "candidates", "folds"): done of total.
  std::function<void(const std::string& stage, int done, int total)> progress;
};

/// Residuals measured − model of one channel over one phase (or the whole
/// swing): in the display unit (deg; mm for pelvis_x) and in SD units
/// (divided by the measured SD where the data has one, else by the
/// channel's noise sd).
struct ResidualSummary {
  std::string phase;       ///< a swingPhases() name or "swing"
  double rms = 0.0, bias = 0.0, max_abs = 0.0;   ///< display unit
  double rms_sd = 0.0;     ///< SD units
  /// Mean |value| of the measured and the model swing (display unit): the
  /// model under-rotates where its mean magnitude is the smaller.
  double measured_mean_abs = 0.0, model_mean_abs = 0.0;
  int count = 0;
};
struct ChannelResiduals {
  std::string name;
  std::string unit;        ///< "deg" or "mm"
  ResidualSummary swing;
  std::vector<ResidualSummary> phases;   ///< in swingPhases() order
  /// Sign in words at the worst phase: measured − model > 0 in a rotation
  /// means the model rotates less there.
  std::string reading;
};
struct ResidualStructure {
  std::vector<ChannelResiduals> channels;
  std::string worst_channel, worst_phase;   ///< the largest rms_sd
  double worst_rms_sd = 0.0;
  double total_rms_sd = 0.0;                ///< over every channel and grid point
};

/// A model swing (a schedule and a golfer), fitted and scored.
struct SwingModelScore {
  std::string name;
  std::map<std::string, double> parameters;     ///< full-data fit
  std::map<std::string, double> uncertainty;    ///< larger of the Hessian and jackknife sd
  std::vector<double> block_loss;               ///< held-out Σ z² per block
  double holdout_loss = 0.0;                    ///< mean of block_loss
  double z_vs_baseline = 0.0;
  bool significant = false;
  double aic = 0.0, bic = 0.0;
  NormalisedSwing swing;                        ///< the full-data fit's model swing
  ResidualStructure structure;                  ///< measured − that swing
  bool drive_struck = false;                    ///< its drive met the ball on the face and flew
  double clubhead_speed_mph = 0.0, carry_yd = 0.0;
  int evaluations = 0;
};

struct SwingDiagnoseReport {
  std::string source, sha256, format;
  std::string scenario;                 ///< the model's scenario (file name)
  SwingDiagnoseOptions options;
  NormalisedSwing measured;
  std::vector<std::string> channels;    ///< compared (in the data and the model)
  std::vector<std::string> ignored_columns;
  std::map<std::string, double> noise_sd;   ///< SI, difference-based, per channel
  SwingModelScore as_optimised;         ///< the scenario's schedule
  bool has_best_timings = false;
  SwingModelScore best_timings;         ///< its timings re-fitted to the data
  std::vector<SwingModelScore> candidates;
  double critical_z = 0.0;
  std::string cause = "none";
  std::string runner_up;
  double z_vs_runner_up = 0.0;
  bool distinct_from_runner_up = false;
  SwingModelScore extended;             ///< the cause, or the baseline for none
  bool fully_explained = true;
  std::vector<std::string> unexplained;
  double seconds = 0.0;
  int simulations = 0;                  ///< model drives run (the cache's misses)
  const SwingModelScore& baseline() const { return has_best_timings ? best_timings : as_optimised; }
};

/// The whole diagnosis of measured kinematics against the drive `setup`.
/// Throws InputError for data the model cannot be compared with (no shared
/// channel, events out of order).
SwingDiagnoseReport diagnoseSwing(const SwingKinematics& measured, const DriveSetup& setup,
                                  const SwingDiagnoseOptions& options);

nlohmann::json swingDiagnoseJson(const SwingDiagnoseReport& report);
void printSwingDiagnoseReport(std::ostream& out, const SwingDiagnoseReport& report);
/// channels.png (measured ± SD against the baseline and extended models,
/// one panel per channel), residuals.png (measured − model, SD units).
std::vector<std::string> writeSwingDiagnosePlots(const SwingDiagnoseReport& report, const std::string& dir);

}  // namespace golfdrive::scenarios
