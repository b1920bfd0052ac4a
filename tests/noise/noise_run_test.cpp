// Running the timing-noise study (scenarios/tasks/noise_task.h) on the nominal
// drive with a few swings: zero noise repeats the nominal drive exactly,
// the results do not depend on the thread count, seeds matter, and the
// command writes its files and rejects bad input with exit code 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../common/command_log.h"
#include "core/units.h"
#include "scenarios/drive/drive.h"
#include "scenarios/tasks/simulate_task.h"
#include "scenarios/tasks/noise_task.h"

namespace golfdrive::scenarios {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kNominal = std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/nominal_drive.yaml";
// The nominal drive as a noise scenario (written by the suite's set-up).
fs::path g_noise_file;

Scenario nominalNoise(int swings, double halfwidth_ms, int seed) {
  Scenario s = loadNoiseFile(g_noise_file.string());
  s.noise.swings = swings;
  s.noise.timing_halfwidth_s = halfwidth_ms * 1e-3;
  s.noise.seed = static_cast<std::uint64_t>(seed);
  s.drive.outputs.plots = false;
  return s;
}

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string c;
    std::istringstream ss(line);
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

// The nominal drive's scenario as a noise scenario in a scratch folder (its
// golfer, club and schedule are inline, so the file may live anywhere).
class NoiseRun : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    std::ifstream in(kNominal);
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    text.replace(text.find("task: simulate"), 14, "task: noise");
    g_noise_file = test_support::freshTempDir("noise", "scenario") / "nominal_noise.yaml";
    std::ofstream(g_noise_file) << text << "noise:\n  swings: 4\n";
  }
};

// The thesis's driver files: each driver's unperturbed swing (its own
// optimised schedule, the ball teed where `golfdrive window` puts that
// swing's centre-face impact) strikes the face centre. 1 mm: the tee
// offsets are written to 0.1 mm and the window point is the optimiser's
// imposed impact, the drive's the first contact it localises to 1 µs.
// The thesis's drivers, and the brittle and robust nominal optima
// (docs/noise.md "Robust against brittle"): each file tees the ball where
// its swing's centre-face impact is.
TEST(NoiseExperimentFiles, EachDriverStrikesItsFaceCentreUnperturbed) {
  for (const char* driver : {"A1", "A2", "nominal", "robust"}) {
    const Scenario s = loadNoiseFile(std::string(GOLFDRIVE_SOURCE_DIR) +
                                          "/scenarios/experiments/timing_noise_" + driver + ".yaml");
    DriveSetup setup = s.drive;
    setup.swing.sample_interval_s = -1.0;  // no time series
    const DriveResult r = simulateDrive(setup, prepareDrive(setup));
    ASSERT_TRUE(r.strike_on_face) << driver;
    EXPECT_LT(std::hypot(r.impact.toe_m, r.impact.up_m), 1e-3) << driver;
    EXPECT_TRUE(r.flown) << driver;
  }
}

TEST_F(NoiseRun, ZeroHalfWidthRepeatsTheNominalDriveExactly) {
  const fs::path dir = test_support::freshTempDir("noise", "zero");
  NoiseRunOptions options;
  options.threads = 2;
  const NoiseStudy study = runNoiseStudy(nominalNoise(3, 0.0, 1), dir.string(), options);

  // The nominal drive run on its own, as golfdrive run does.
  Scenario alone = loadScenarioFile(kNominal);
  const DriveAtAddress rig = prepareDrive(alone.drive);
  const nlohmann::json expected = driveKeyNumbers(simulateDrive(alone.drive, rig));
  ASSERT_EQ(expected["carry_yd"].is_number(), true) << "the nominal drive strikes the ball";
  EXPECT_EQ(driveKeyNumbers(study.nominal), expected);
  ASSERT_EQ(study.swings.size(), 3u);
  for (const NoiseSwing& s : study.swings) {
    EXPECT_EQ(s.strike, "face");
    EXPECT_EQ(s.sequencing_clamps, 0);
    EXPECT_EQ(s.numbers, noiseNumbers(study.nominal));
  }
  const auto csv = csvRows(test_support::slurpFile(dir / "noise.csv"));
  ASSERT_EQ(csv.size(), 4u);
  for (std::size_t c = 22; c < csv[0].size(); ++c) {  // past index and the 21 offsets
    EXPECT_EQ(csv[1][c], csv[2][c]) << csv[0][c];
    EXPECT_EQ(csv[1][c], csv[3][c]) << csv[0][c];
  }
  const auto summary = nlohmann::json::parse(test_support::slurpFile(dir / "summary.json"));
  EXPECT_EQ(summary["counts"]["struck"], 3);
  EXPECT_DOUBLE_EQ(summary["nominal"]["carry_yd"].get<double>(), expected["carry_yd"].get<double>());
  EXPECT_NEAR(summary["mean"]["carry_yd"].get<double>(), expected["carry_yd"].get<double>(), 1e-9);
  EXPECT_NEAR(summary["standard_deviation"]["carry_yd"].get<double>(), 0.0, 1e-9);
}

TEST_F(NoiseRun, SameSeedSameFileOnOneAndTwoThreadsOtherSeedDiffers) {
  const fs::path dir = test_support::freshTempDir("noise", "threads");
  NoiseRunOptions one, two;
  one.threads = 1, two.threads = 2;
  // 8 swings: about a third of the nominal's noisy swings reach the ball.
  const Scenario s = nominalNoise(8, 6.0, 11);
  runNoiseStudy(s, (dir / "one").string(), one);
  const NoiseStudy b = runNoiseStudy(s, (dir / "two").string(), two);
  const std::string csv_one = test_support::slurpFile(dir / "one" / "noise.csv");
  EXPECT_EQ(csv_one, test_support::slurpFile(dir / "two" / "noise.csv"));
  EXPECT_EQ(b.threads, 2);
  const auto rows = csvRows(csv_one);
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_EQ(rows[0][0], "index");
  EXPECT_EQ(rows[0][1], "offset_pelvis_bs_off_ms");
  for (std::size_t r = 1; r < rows.size(); ++r)
    for (int c = 1; c <= kNumTimings; ++c) EXPECT_LE(std::fabs(std::stod(rows[r][c])), 6.0);

  // Noise of ±6 ms moves the strike: no swing that reaches the ball repeats
  // the nominal's strike location.
  int contacts = 0, moved = 0;
  for (const NoiseSwing& sw : b.swings)
    if (sw.number("toe_mm")) ++contacts, moved += *sw.number("toe_mm") != units::mToMm(b.nominal.impact.toe_m);
  EXPECT_GT(contacts, 0);
  EXPECT_EQ(moved, contacts);

  // Another seed: other offsets, and other outcomes (the columns past the
  // offsets differ in some row).
  runNoiseStudy(nominalNoise(8, 6.0, 12), (dir / "other").string(), two);
  const auto other = csvRows(test_support::slurpFile(dir / "other" / "noise.csv"));
  ASSERT_EQ(other.size(), rows.size());
  int rows_with_other_offsets = 0, rows_with_other_outcomes = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    rows_with_other_offsets += std::vector<std::string>(rows[r].begin() + 1, rows[r].begin() + 22) !=
                               std::vector<std::string>(other[r].begin() + 1, other[r].begin() + 22);
    rows_with_other_outcomes += std::vector<std::string>(rows[r].begin() + 22, rows[r].end()) !=
                                std::vector<std::string>(other[r].begin() + 22, other[r].end());
  }
  EXPECT_EQ(rows_with_other_offsets, 8);
  EXPECT_GT(rows_with_other_outcomes, 0);
}

TEST_F(NoiseRun, CommandWritesItsFilesAndRejectsBadInput) {
  const fs::path dir = test_support::freshTempDir("noise", "cli");
  const int code = test_support::runCommandToLog(
      "noise", g_noise_file.string() + " --out " + (dir / "out").string() + " --threads 2 --swings 2", dir / "log.txt");
  const std::string log = test_support::slurpFile(dir / "log.txt");
  ASSERT_EQ(code, 0) << log;
  EXPECT_THAT(log, HasSubstr("Noise    2 swings"));
  EXPECT_THAT(log, HasSubstr("major axis"));
  for (const char* f : {"noise.csv", "summary.json", "plots/strike_locations.png", "plots/landing.png"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  EXPECT_GT(fs::file_size(dir / "out" / "plots" / "strike_locations.png"), 1000u);
  const auto summary = nlohmann::json::parse(test_support::slurpFile(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["task"], "noise");
  EXPECT_EQ(summary["counts"]["swings"], 2);
  for (const char* k : {"major_axis_deg", "major_extent_mm", "minor_extent_mm", "major_sd_mm"})
    EXPECT_TRUE(summary["strike_pattern"][k].is_number()) << k;

  const fs::path bad = dir / "bad.yaml";
  std::ofstream(bad) << test_support::slurpFile(g_noise_file) << "  timing_halfwidth_ms: 80\n";
  const int bad_code = test_support::runCommandToLog("noise", bad.string() + " --out " + (dir / "bad").string(),
                                                     dir / "bad_log.txt");
  EXPECT_EQ(bad_code, 2);
  EXPECT_THAT(test_support::slurpFile(dir / "bad_log.txt"), HasSubstr("noise.timing_halfwidth_ms"));
}

}  // namespace
}  // namespace golfdrive::scenarios
