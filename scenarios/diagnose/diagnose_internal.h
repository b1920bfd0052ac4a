#pragma once
// Internal pieces of the diagnose task shared by its .cpp files (not part
// of the public interface in diagnose.h).
#include <array>
#include <string>
#include <vector>

#include "scenarios/diagnose/diagnose.h"

namespace golfdrive::scenarios::diagnosis {

using Outputs = std::array<double, kOutputCount>;   // golf units, in outputNames(kind) order

struct NumericFeature {
  std::string name;
  std::vector<double> values;   // NaN where missing
};
struct CategoricalFeature {
  std::string name;
  std::vector<std::string> values;   // "" where missing
};

struct ShotData {
  DataKind kind = DataKind::BallFlight;
  std::array<std::string, kOutputCount> output_names;
  std::vector<MeasuredShot> shots;            // ball flight: the recorded launch
  std::vector<impact::Delivery> deliveries;   // impact: the recorded delivery
  int similarity_features = 5;                // leading numeric features that place a shot (noise estimate)
  std::vector<Outputs> measured;      // NaN where not measured
  std::vector<int> lines;             // 1-based file line of each shot, for messages
  std::array<bool, kOutputCount> present{};
  std::vector<NumericFeature> numeric;          // launch-derived first, then extra columns
  std::vector<CategoricalFeature> categorical;  // club, session, golfer
};

/// The shots, their outcomes (range-checked) and features of the table;
/// impact data when it has a clubhead_speed_mph column.
ShotData loadShotData(const CsvTable& table);
ShotData loadImpactData(const CsvTable& table);

/// One or more catalog candidates applied in sequence, parameters concatenated.
struct Extension {
  std::vector<const Candidate*> parts;
  std::size_t size() const;
  std::string name() const;           // "baseline", "a" or "a+b"
  std::vector<std::string> keys() const;
  std::vector<double> baseline() const;
  std::vector<double> lower() const;
  std::vector<double> upper() const;
  std::vector<double> steps() const;
};

/// Model outputs of the shots `indices` with extension values x (threads > 1
/// splits the shots; results do not depend on the thread count).
std::vector<Outputs> predict(const ShotData& data, const std::vector<std::size_t>& indices,
                             const Extension& ext, const std::vector<double>& x, const DiagnoseOptions& options);

/// Difference-based noise sd per output from residuals (measured − model).
std::array<double, kOutputCount> estimateNoise(const ShotData& data, const std::vector<Outputs>& residual);

/// Cross-validated fit and score of `ext`; the full-data fit gives the
/// parameters and their uncertainty. With an empty extension: the baseline.
CandidateScore crossValidate(const ShotData& data, const Extension& ext, const std::vector<int>& fold,
                             int folds, const std::array<double, kOutputCount>& noise_sd,
                             const DiagnoseOptions& options);

/// Per-shot and mean held-out loss Σ (r/σ)² of a scored model's residuals
/// (and, for the baseline, its AIC/BIC).
void scoreLoss(CandidateScore& score, const std::array<double, kOutputCount>& noise_sd, bool baseline);

/// Correlations and binned means of residuals against every feature;
/// `significant` at Bonferroni-corrected level alpha over all pairs.
std::vector<FeatureStructure> residualStructure(const ShotData& data,
                                                const std::vector<std::array<double, kOutputCount>>& residual,
                                                double alpha);

ErrorTable errorTable(const std::vector<std::array<double, kOutputCount>>& residual);

}  // namespace golfdrive::scenarios::diagnosis
