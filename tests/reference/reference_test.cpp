// Reference swings: every scenario in tests/reference/ is run and compared
// with its stored record (key numbers and 10 ms time series) within the
// tolerances of scenarios/tasks/reference_task.cpp, which say why each is what it is.
// `golfdrive reference --update` regenerates the records deliberately.
#include <gtest/gtest.h>

#include <fstream>

#include "scenarios/tasks/reference_task.h"
#include "scenarios/config/scenario.h"

namespace golfdrive::scenarios {
namespace {

const std::string kDir = std::string(GOLFDRIVE_SOURCE_DIR) + "/tests/reference";

nlohmann::json load(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  return nlohmann::json::parse(in);
}

TEST(ReferenceSwings, EveryScenarioHasARecord) {
  const auto files = referenceScenarios(kDir);
  ASSERT_GE(files.size(), 3u);  // two swings in files and the embedded nominal drive
  for (const auto& f : files) {
    std::ifstream in(expectedPathFor(f));
    EXPECT_TRUE(in) << f << " has no stored record: run golfdrive reference --update";
  }
}

TEST(ReferenceSwings, MatchTheirRecords) {
  for (const std::string& path : referenceScenarios(kDir)) {
    SCOPED_TRACE(path);
    const Scenario s = loadReferenceScenario(path);
    ASSERT_EQ(s.task, "simulate");
    const DriveResult r = simulateDrive(s.drive, prepareDrive(s.drive));
    const nlohmann::json actual = referenceRecord(r);
    const auto diffs = compareReference(load(expectedPathFor(path)), actual);
    ASSERT_FALSE(diffs.empty());
    int beyond = 0;
    for (const auto& d : diffs)
      if (!d.within && ++beyond <= 10)
        ADD_FAILURE() << d.what << ": expected " << d.expected << ", got " << d.actual
                      << " (tolerance " << d.tolerance << ")";
    EXPECT_EQ(beyond, 0);
  }
}

TEST(ReferenceSwings, ComparisonFlagsAChangeBeyondTolerance) {
  // The comparison itself: a record against a copy with one value moved
  // by twice its tolerance, and one null turned into a number.
  nlohmann::json a = {{"key_numbers", {{"clubhead_speed_mph", 100.0}, {"carry_yd", nullptr}}},
                      {"series", {{"time_s", {0.0, 0.01}}, {"clubhead_speed_mph", {0.0, 1.0}}}}};
  nlohmann::json b = a;
  b["key_numbers"]["clubhead_speed_mph"] = 100.0 + 2 * referenceTolerance("clubhead_speed_mph");
  b["key_numbers"]["carry_yd"] = 250.0;
  b["series"]["clubhead_speed_mph"][1] = 1.0 + 0.5 * referenceTolerance("clubhead_speed_mph");
  int beyond = 0;
  for (const auto& d : compareReference(a, b)) beyond += !d.within;
  EXPECT_EQ(beyond, 2);
  for (const auto& d : compareReference(a, a)) EXPECT_TRUE(d.within) << d.what;
}

}  // namespace
}  // namespace golfdrive::scenarios
