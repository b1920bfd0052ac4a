// The commands under hostile or unlucky input, as a user runs them: a
// device as a file, an output folder that cannot be made, a folder reused
// by a run that writes less, an integrator that gives up, a ball still in
// the air, an optimisation resumed with other settings, options out of
// range. Each ends with exit 2 and a message that names what is wrong, or
// with a complete, consistent folder.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <regex>
#include <string>

#include "../common/cli_test_util.h"

namespace golfdrive {
namespace {

namespace fs = std::filesystem;
using testing_util::readText;
using testing_util::runGolfdrive;
using testing_util::scratchDir;
using testing_util::writeText;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string nominalScenario() {
  return readText(std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/nominal_drive.yaml");
}

// The nominal scenario with `from` replaced by `to` (which must be there).
std::string nominalWith(const std::string& from, const std::string& to) {
  std::string s = nominalScenario();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

TEST(HostileCli, ADeviceAsTheGolferFileIsRefusedAtOnce) {
  const std::string dir = scratchDir("hostile_device");
  std::string s = nominalScenario();
  const auto golfer = s.find("golfer:\n");
  const auto club = s.find("\nclub:");
  s.replace(golfer, club - golfer, "golfer: /dev/zero");
  writeText(dir + "/s.yaml", s);
  const auto r = runGolfdrive("run " + dir + "/s.yaml --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "s.yaml:") && has(r.output, "key 'golfer'") && has(r.output, "/dev/zero") &&
              has(r.output, "is not a file"))
      << r.output;
}

TEST(HostileCli, AnOutputFolderThatCannotBeMadeIsBadInput) {
  for (const std::string out : {"/dev/null/x", "/proc/golfdrive"}) {
    const auto r = runGolfdrive("run " + std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/nominal_launch.yaml --out " + out);
    EXPECT_EQ(r.exit_code, 2) << r.output;  // was exit 1, a filesystem_error
    EXPECT_TRUE(has(r.output, out) && has(r.output, "cannot create the output directory")) << r.output;
  }
}

// A hit, then a strike off the face in the same folder: the second run's
// folder holds its own files only (no flight.csv, no flight plots from the
// first), results.json says it completed, and no INCOMPLETE mark is left.
TEST(HostileCli, AReusedFolderKeepsNoFileOfTheEarlierRun) {
  const std::string dir = scratchDir("hostile_reuse");
  const std::string out = dir + "/out";
  ASSERT_EQ(runGolfdrive("run --out " + out).exit_code, 0);
  ASSERT_TRUE(fs::exists(out + "/flight.csv"));
  std::size_t first_plots = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out + "/plots")) ++first_plots;

  writeText(dir + "/flex.yaml", nominalWith("  model: rigid", "  model: flexible"));
  const auto r = runGolfdrive("run " + dir + "/flex.yaml --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(has(r.output, "OFF THE FACE")) << r.output;  // this club misses the face centre
  EXPECT_FALSE(fs::exists(out + "/flight.csv"));
  EXPECT_FALSE(fs::exists(out + "/INCOMPLETE"));
  std::size_t second_plots = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out + "/plots")) ++second_plots;
  EXPECT_LT(second_plots, first_plots);  // no trajectory plots of the first run's flight
  const auto j = nlohmann::json::parse(readText(out + "/results.json"));
  EXPECT_EQ(j["status"], "completed");
  for (const auto& e : fs::recursive_directory_iterator(out)) EXPECT_NE(e.path().extension(), ".partial");
}

// A flexible shaft of EI 2 N·m² without damping (every key in range): the
// integrator cannot follow it. The swing up to the failure is kept and
// results.json says what happened; the command fails as for bad input.
TEST(HostileCli, AnIntegratorFailureKeepsTheSwingAndSaysSo) {
  const std::string dir = scratchDir("hostile_integrator");
  std::string s = nominalWith("  model: rigid", "  model: flexible");
  s = std::regex_replace(s, std::regex("ei_nm2: \\[[^\\]]*\\]"), "ei_nm2: [2, 0, 0, 0]");
  s = std::regex_replace(s, std::regex("(bending|torsion)_damping_ratio: [0-9.]+"), "$1_damping_ratio: 0");
  writeText(dir + "/soft.yaml", s);
  const auto r = runGolfdrive("run " + dir + "/soft.yaml --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "soft.yaml") && has(r.output, "integration")) << r.output;
  const auto j = nlohmann::json::parse(readText(dir + "/out/results.json"));
  EXPECT_EQ(j["status"], "integrator_failure");
  const double t_fail = j["failure_time_s"].get<double>();
  EXPECT_GT(t_fail, 0.0);
  EXPECT_LT(t_fail, 1.2);
  const std::string swing = readText(dir + "/out/swing.csv");
  EXPECT_GT(std::count(swing.begin(), swing.end(), '\n'), 2);
}

TEST(HostileCli, ABallStillInTheAirHasNoCarry) {
  const std::string dir = scratchDir("hostile_airborne");
  writeText(dir + "/short.yaml", nominalWith("  sample_interval_s: 0.01", "  sample_interval_s: 0.01\n  max_flight_time_s: 1"));
  const auto r = runGolfdrive("run " + dir + "/short.yaml --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "flight.max_flight_time_s") && has(r.output, "still in the air")) << r.output;
}

TEST(HostileCli, FlightOptionsOutOfRangeSayWhichAndHow) {
  const auto neg = runGolfdrive("flight --ball-speed-mph -5");
  EXPECT_EQ(neg.exit_code, 2);
  EXPECT_TRUE(has(neg.output, "ball_speed_mph = -5 is out of range")) << neg.output;
  const auto huge = runGolfdrive("flight --ball-speed-mph 1e308");
  EXPECT_EQ(huge.exit_code, 2);
  EXPECT_TRUE(has(huge.output, "1e+308")) << huge.output;
  EXPECT_LT(huge.output.size(), 400u) << huge.output;
}

// CLI11 reads numbers as strtod does: 0x1A was 26 mph, and NaN passed
// every range check.
TEST(HostileCli, OptionNumbersAreDecimal) {
  const auto hex = runGolfdrive("flight --ball-speed-mph 150 --launch-direction-deg 0x1A");
  EXPECT_EQ(hex.exit_code, 2);
  EXPECT_TRUE(has(hex.output, "--launch-direction-deg") && has(hex.output, "0x1A")) << hex.output;
  const auto nan = runGolfdrive("impact --loft-deg nan");
  EXPECT_EQ(nan.exit_code, 2);
  EXPECT_TRUE(has(nan.output, "'nan' is not a decimal number")) << nan.output;
  EXPECT_EQ(runGolfdrive("flight --ball-speed-mph 150 --launch-angle-deg 1.2e1 --wind=-1,0,0.5").exit_code, 0);
}

TEST(HostileCli, AnEmptyArgumentIsNotZero) {
  const auto r = runGolfdrive("flight --ball-speed-mph 150 --launch-angle-deg ''");
  EXPECT_EQ(r.exit_code, 2);  // flew at 0 deg
  EXPECT_TRUE(has(r.output, "--launch-angle-deg") && has(r.output, "empty argument")) << r.output;
  const auto positional = runGolfdrive("run '' --out x");
  EXPECT_EQ(positional.exit_code, 2);
  EXPECT_TRUE(has(positional.output, "run scenario: an empty argument")) << positional.output;
}

// A sweep's base is a scenario of its own: a bad value in it is an error
// even where every variant sets that key (it was silently overridden).
TEST(HostileCli, ASweepBaseIsCheckedAsWritten) {
  const std::string dir = scratchDir("hostile_sweep_base");
  writeText(dir + "/base.yaml", nominalWith("  length_in: 4", "  length_in: 0x4"));
  writeText(dir + "/sweep.yaml", "task: sweep\nbase: base.yaml\nvariants:\n  - name: a\n    set: {tee.length_in: 3}\n");
  const auto r = runGolfdrive("sweep " + dir + "/sweep.yaml --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "base.yaml:") && has(r.output, "0x4")) << r.output;
}

TEST(HostileCli, AnImpactOffTheFaceNamesTheOptions) {
  const auto r = runGolfdrive("impact --speed-mph 100 --toe-mm 1e5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.output, "--toe-mm") && has(r.output, "off the face")) << r.output;
}

TEST(HostileCli, AnEmptyOutputNameIsBadInput) {
  const std::string dir = scratchDir("hostile_empty_out");
  writeText(dir + "/shots.csv", "ball_speed_mph,launch_angle_deg,launch_direction_deg,backspin_rpm,sidespin_rpm\n150,12,0,2500,0\n");
  for (const std::string& args : {std::string(" --json ''"), " --json " + dir + "/d.json --report ''"}) {
    const auto r = runGolfdrive("diagnose " + dir + "/shots.csv" + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_TRUE(has(r.output, "an empty")) << r.output;
  }
}

TEST(HostileCli, APathTheFilesystemRefusesIsBadInput) {
  std::string deep;
  for (int i = 0; i < 2100; ++i) deep += "a/";
  const auto r = runGolfdrive("replay " + deep);
  EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 300);  // was exit 1, "File name too long"
}

TEST(HostileCli, NonUtf8InAScenarioIsBadInputAndInAPathIsWrittenReplaced) {
  const std::string dir = scratchDir("hostile_utf8");
  writeText(dir + "/latin1.yaml", "name: caf\xe9\ntask: flight\nlaunch: {ball_speed_mph: 150, launch_angle_deg: 12, "
                                  "launch_direction_deg: 0, backspin_rpm: 2500, sidespin_rpm: 0}\n");
  const auto bad = runGolfdrive("run " + dir + "/latin1.yaml --out " + dir + "/o1");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_TRUE(has(bad.output, "latin1.yaml:1:") && has(bad.output, "not UTF-8")) << bad.output;
  const std::string odd = dir + "/out_\xe9";
  const auto ok = runGolfdrive("run " + std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/nominal_launch.yaml --out '" + odd + "'");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NO_THROW(nlohmann::json::parse(readText(odd + "/results.json")));
}

// A resumed optimisation must be the same problem: the tee, the seed and
// the budget decide its answer, so a change to any is refused by name.
TEST(HostileCli, ResumeRefusesAnotherScenarioSeedOrBudget) {
  const std::string dir = scratchDir("hostile_resume");
  writeText(dir + "/s.yaml", nominalScenario());
  writeText(dir + "/s3.yaml", nominalWith("  length_in: 4", "  length_in: 3"));
  const std::string base = "optimize " + dir + "/s.yaml --out " + dir + "/o --max-evals 24 --no-local";
  ASSERT_EQ(runGolfdrive(base).exit_code, 0);
  const auto seed = runGolfdrive(base + " --resume --seed 7");
  EXPECT_EQ(seed.exit_code, 2);
  EXPECT_TRUE(has(seed.output, "'seed' differs")) << seed.output;
  const auto budget = runGolfdrive("optimize " + dir + "/s.yaml --out " + dir + "/o --max-evals 30 --no-local --resume");
  EXPECT_EQ(budget.exit_code, 2);
  EXPECT_TRUE(has(budget.output, "'max_evaluations' differs")) << budget.output;
  const auto tee = runGolfdrive("optimize " + dir + "/s3.yaml --out " + dir + "/o --max-evals 24 --no-local --resume");
  EXPECT_EQ(tee.exit_code, 2);
  EXPECT_TRUE(has(tee.output, "'problem' differs")) << tee.output;
  EXPECT_EQ(runGolfdrive(base + " --resume").exit_code, 0);
}

}  // namespace
}  // namespace golfdrive
