/// @file
/// Reference swings: scenarios whose key numbers and sampled time series
/// are kept in tests/reference/<name>.expected.json and compared by the
/// tests with documented tolerances. `golfdrive reference --update`
/// regenerates them deliberately and prints what changed.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "scenarios/drive/drive.h"

namespace golfdrive::scenarios {

/// What a reference keeps of a drive: `key_numbers` (name -> value; null
/// when the drive has none, e.g. no carry for a miss) and `series` (swing
/// columns sampled every 10 ms: time, trunk and arm joints, clubhead
/// speed, shaft deflections when present).
nlohmann::json referenceRecord(const DriveResult& r);

/// One compared value.
struct ReferenceDifference {
  std::string what;          ///< "key carry_yd" or "series clubhead_speed_mph at 1.050 s"
  double expected = 0, actual = 0, tolerance = 0;
  bool within = true;        ///< |actual - expected| <= tolerance (null == null)
};

/// Every value of `expected` against `actual`; a missing key or a changed
/// sample count is a difference that is never within tolerance.
std::vector<ReferenceDifference> compareReference(const nlohmann::json& expected,
                                                  const nlohmann::json& actual);

/// The tolerance of a key or series column, with the reason in the source.
double referenceTolerance(const std::string& name);

/// The reference scenarios of a folder: every *.yaml, sorted by name, then
/// kEmbeddedReference, which stands for the embedded nominal drive (the
/// README's first command) with its record in <dir>/nominal_drive.expected.json.
std::vector<std::string> referenceScenarios(const std::string& dir);
inline constexpr const char* kEmbeddedReference = "<embedded>/nominal_drive.yaml";
/// Loads a reference scenario named by referenceScenarios().
struct Scenario;
Scenario loadReferenceScenario(const std::string& path);
/// `<dir>/<name>.expected.json` for `<dir>/<name>.yaml`.
std::string expectedPathFor(const std::string& scenario_path);

}  // namespace golfdrive::scenarios
