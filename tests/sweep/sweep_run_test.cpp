// Running a sweep (scenarios/tasks/sweep_task.h) on the simulate nominal drive:
// two tees, the comparison files, the numbers of each variant run alone,
// and --resume keeping a finished variant's files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../common/command_log.h"
#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/tasks/simulate_task.h"
#include "scenarios/tasks/sweep_task.h"
#include "scenarios/tasks/task_registry.h"

namespace golfdrive::scenarios {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A sweep whose variants run as `golfdrive run` runs them.
SweepRunOptions registryRun() {
  SweepRunOptions o;
  o.run_variant = runTask;
  return o;
}

const std::string kNominal = std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/nominal_drive.yaml";

// Two tees under the nominal schedule; only results.json is written (the
// swing, flight, replay and plot files are the drive's own business).
std::string twoTeeSweep(double second_tee_in) {
  std::ostringstream s;
  s << "name: two_tees\ntask: sweep\nbase: " << kNominal << "\nthesis_source: made-up numbers\nvariants:\n"
    << "  - name: tee4\n"
       "    set: {tee.length_in: 4, outputs: {swing_csv: false, flight_csv: false, replay: false, plots: false}}\n"
       "    thesis: {carry_yd: 250, tee_length_in: 4}\n"
    << "  - name: tee_short\n"
       "    set: {tee.length_in: " << second_tee_in
    << ", outputs: {swing_csv: false, flight_csv: false, replay: false, plots: false}}\n";
  return s.str();
}

SweepScenario twoTees(double second_tee_in = 3.8) {
  return parseSweepScenario(twoTeeSweep(second_tee_in), "two_tees.yaml", "");
}

std::vector<std::vector<std::string>> readCsv(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ss(line);
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

std::string cell(const std::vector<std::vector<std::string>>& csv, std::size_t row, const std::string& column) {
  for (std::size_t c = 0; c < csv[0].size(); ++c)
    if (csv[0][c] == column) return c < csv[row].size() ? csv[row][c] : "";
  ADD_FAILURE() << "no column " << column;
  return "";
}

// The nominal drive on a tee of `tee_in`, run by itself with the loader
// and the simulate task -- no sweep code involved.
nlohmann::json aloneKeyNumbers(double tee_in, const fs::path& dir) {
  Scenario s = loadScenarioFile(kNominal);
  s.drive.tee.length_m = units::inToM(tee_in);
  s.drive.outputs = {false, false, false, false};
  return driveKeyNumbers(runDriveScenario(s, dir.string()));
}

TEST(SweepRun, TwoTeesWriteComparisonRowsEqualToEachVariantAlone) {
  const fs::path dir = test_support::freshTempDir("sweep", "two_tees");
  const std::vector<SweepRow> rows = runSweep(twoTees(), (dir / "sweep").string(), registryRun());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_FALSE(rows[0].reused);

  const auto csv = readCsv(dir / "sweep" / "comparison.csv");
  ASSERT_EQ(csv.size(), 3u);  // header + 2 variants
  EXPECT_EQ(csv[1][0], "tee4");
  EXPECT_EQ(csv[2][0], "tee_short");
  EXPECT_DOUBLE_EQ(std::stod(cell(csv, 1, "tee_length_in")), 4.0);
  EXPECT_NEAR(std::stod(cell(csv, 2, "tee_length_in")), 3.8, 1e-9);
  EXPECT_EQ(cell(csv, 1, "thesis_carry_yd"), "250");
  EXPECT_EQ(cell(csv, 2, "thesis_carry_yd"), "");  // not given for this variant
  EXPECT_EQ(cell(csv, 1, "cost"), "");              // a simulate run has no cost
  for (const auto& header : csv[0]) EXPECT_NE(header, "thesis_ball_speed_mph");  // no variant gives it

  // Every key number equals the variant's drive run alone: a number to 10
  // significant digits, or an empty cell where the drive has none (a miss).
  const nlohmann::json alone4 = aloneKeyNumbers(4.0, dir / "alone4");
  const nlohmann::json alone38 = aloneKeyNumbers(3.8, dir / "alone38");
  for (const char* key : {"clubhead_speed_mph", "attack_angle_deg", "club_path_deg", "face_angle_deg",
                          "ball_speed_mph", "launch_angle_deg", "launch_direction_deg", "backspin_rpm",
                          "sidespin_rpm", "carry_yd", "offline_yd"}) {
    for (const auto& [row, alone] : {std::pair{1, &alone4}, std::pair{2, &alone38}}) {
      const std::string ours = cell(csv, std::size_t(row), key);
      if ((*alone)[key].is_null()) {
        EXPECT_EQ(ours, "") << key << " row " << row;
        continue;
      }
      ASSERT_NE(ours, "") << key << " row " << row;
      const double expected = (*alone)[key].get<double>();
      EXPECT_NEAR(std::stod(ours), expected, 1e-8 * std::max(1.0, std::fabs(expected))) << key << " row " << row;
    }
  }
  // When the nominal swing strikes both balls, the lower one launches differently.
  if (alone4["launch_angle_deg"].is_number() && alone38["launch_angle_deg"].is_number()) {
    EXPECT_NE(cell(csv, 1, "launch_angle_deg"), cell(csv, 2, "launch_angle_deg"));
  }

  const std::string md = test_support::slurpFile(dir / "sweep" / "comparison.md");
  EXPECT_THAT(md, HasSubstr("| key | tee4 | thesis | Δ | tee_short | thesis | Δ |"));
  EXPECT_THAT(md, HasSubstr("| carry_yd |"));
  EXPECT_THAT(md, HasSubstr("made-up numbers"));
  // Each variant's whole scenario is kept beside its results.
  EXPECT_THAT(test_support::slurpFile(dir / "sweep" / "tee_short" / "scenario.yaml"), HasSubstr("length_in: 3.8"));
}

TEST(SweepRun, ResumeKeepsAFinishedVariantAndRunsAnUnfinishedOne) {
  const fs::path dir = test_support::freshTempDir("sweep", "resume");
  const std::string out = (dir / "sweep").string();
  runSweep(twoTees(), out, registryRun());
  const fs::path kept = dir / "sweep" / "tee4" / "results.json";
  const fs::path redone = dir / "sweep" / "tee_short" / "results.json";
  const auto kept_time = fs::last_write_time(kept);
  // The second variant was killed before it finished.
  fs::remove(redone);

  // Without --resume the folder is refused, pointing at --resume; the
  // command line turns that into exit code 2.
  try {
    runSweep(twoTees(), out, registryRun());
    ADD_FAILURE() << "an existing sweep folder was overwritten";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--resume"));
  }
  std::ofstream(dir / "two_tees.yaml") << twoTeeSweep(3.8);
  EXPECT_EQ(test_support::runCommandToLog("sweep", (dir / "two_tees.yaml").string() + " --out " + out, dir / "cli.log"),
            kExitBadInput);
  EXPECT_THAT(test_support::slurpFile(dir / "cli.log"), HasSubstr("pass --resume"));
  EXPECT_EQ(fs::last_write_time(kept), kept_time);

  SweepRunOptions resume = registryRun();
  resume.resume = true;
  const std::vector<SweepRow> rows = runSweep(twoTees(), out, resume);
  EXPECT_TRUE(rows[0].reused);
  EXPECT_FALSE(rows[1].reused);
  EXPECT_EQ(fs::last_write_time(kept), kept_time) << "a finished variant was run again";
  EXPECT_TRUE(fs::exists(redone));
  EXPECT_EQ(readCsv(dir / "sweep" / "comparison.csv").size(), 3u);

  // A variant whose text changed since is not mixed with the old run.
  try {
    runSweep(twoTees(3.7), out, resume);
    ADD_FAILURE() << "a changed variant reused another variant's folder";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("another text of variant 'tee_short'"));
  }
}

TEST(SweepRun, ResumedOptimizeVariantContinuesFromItsCheckpoints) {
  const fs::path dir = test_support::freshTempDir("sweep", "optimize");
  const std::string base = std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/optimize_nominal.yaml";
  const SweepScenario sweep = parseSweepScenario(
      "name: one\ntask: sweep\nbase: " + base + "\nvariants:\n  - name: short_club\n"
      "    set: {club.length_in: 44, optimize: {algorithm: cmaes}}\n",
      "one.yaml", "");
  SweepRunOptions options = registryRun();
  // One run of one CMA-ES generation (the base's continuation replaced: its
  // steps would get a share of 20 each): the test is about the files.
  options.max_evaluations = 20;
  const std::string out = (dir / "sweep").string();
  const std::vector<SweepRow> first = runSweep(sweep, out, options);
  const fs::path variant = dir / "sweep" / "short_club";
  ASSERT_TRUE(fs::exists(variant / "global_stage.json"));
  EXPECT_THAT(test_support::slurpFile(variant / "scenario.yaml"), HasSubstr("max_evals: 20"));
  const auto stage_time = fs::last_write_time(variant / "global_stage.json");

  // Killed after its global stage: no results, the record unfinished.
  fs::remove(variant / "results.json");
  std::string record = test_support::slurpFile(variant / "sweep_variant.json");
  const std::string finished = "\"finished\": true";
  ASSERT_NE(record.find(finished), std::string::npos);
  record.replace(record.find(finished), finished.size(), "\"finished\": false");
  std::ofstream(variant / "sweep_variant.json") << record;

  options.resume = true;
  const std::vector<SweepRow> resumed = runSweep(sweep, out, options);
  EXPECT_FALSE(resumed[0].reused);
  EXPECT_TRUE(fs::exists(variant / "results.json"));
  EXPECT_EQ(fs::last_write_time(variant / "global_stage.json"), stage_time) << "the global stage ran again";
  // The same optimisation: its best cost and evaluations come back.
  const std::size_t cost = 14, evaluations = 15;
  ASSERT_EQ(sweepKeyNames()[cost], "cost");
  ASSERT_EQ(sweepKeyNames()[evaluations], "evaluations");
  ASSERT_TRUE(first[0].values[cost] && resumed[0].values[cost]);
  EXPECT_DOUBLE_EQ(*resumed[0].values[cost], *first[0].values[cost]);
  EXPECT_EQ(*resumed[0].values[evaluations], *first[0].values[evaluations]);
}

}  // namespace
}  // namespace golfdrive::scenarios
