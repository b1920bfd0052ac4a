// `golfdrive diagnose-swing` end to end: the model's own swing.csv from
// `golfdrive run` diagnosed against its own scenario gives none with
// residuals ~0 (and its timings stay where they were), and bad input is
// exit code 2 naming the file, line and column.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "../common/command_log.h"
#include "scenarios/swing_diagnose/swing_diagnose.h"

namespace golfdrive {
namespace {

namespace fs = std::filesystem;

int run(const std::string& command, const std::string& args, const fs::path& log) {
  return test_support::runCommandToLog(command, args, log);
}
std::string slurp(const fs::path& p) { return test_support::slurpFile(p); }

TEST(DiagnoseSwingCli, TheModelsOwnSwingGivesNone) {
  const fs::path dir = test_support::freshTempDir("diagnose_swing", "self");
  ASSERT_EQ(run("run", "--out " + (dir / "run").string(), dir / "run.log"), 0) << slurp(dir / "run.log");
  const fs::path json = dir / "out.json", report = dir / "report";
  ASSERT_EQ(run("diagnose-swing", (dir / "run" / "swing.csv").string() + " --json " + json.string() + " --report " +
                                      report.string() + " --threads 2 --seed 3",
                dir / "log.txt"),
            0)
      << slurp(dir / "log.txt");
  const auto j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["cause"], "none");
  EXPECT_TRUE(j["fully_explained"].get<bool>());
  EXPECT_TRUE(j["parameters"].empty());
  EXPECT_EQ(j["candidates"].size(), scenarios::swingCandidateCatalog().size());   // the whole catalog
  for (const auto& c : j["candidates"]) EXPECT_FALSE(c["significant"].get<bool>()) << c["name"];
  EXPECT_EQ(j["events"]["how"], "clubhead path");
  // swing.csv holds 9 significant digits: the residuals are round-off.
  for (const char* model : {"as_optimised", "best_timings", "extended"})
    for (const auto& [name, c] : j[model]["structure"]["channels"].items())
      EXPECT_LT(c["swing"]["rms"].get<double>(), 1e-4) << model << " " << name;
  // The best timings are the scenario's (within a microsecond).
  EXPECT_NEAR(j["best_timings"]["parameters"]["torso_bs_off_s"].get<double>(), 0.840869, 1e-6);
  EXPECT_NEAR(j["gain"]["carry_yd_change"].get<double>(), 0.0, 1e-9);
  for (const char* k : {"baseline", "extended", "uncertainty", "critical_z", "noise_sd"}) EXPECT_TRUE(j.contains(k)) << k;
  for (const char* f : {"report.txt", "channels.png", "residuals.png"}) EXPECT_TRUE(fs::exists(report / f)) << f;
  EXPECT_NE(slurp(report / "report.txt").find("Verdict: cause none"), std::string::npos);
}

TEST(DiagnoseSwingCli, BadInputIsExitTwoNamingFileLineAndColumn) {
  const fs::path dir = test_support::freshTempDir("diagnose_swing", "bad");
  std::string csv = "time_s,torso_rotation_deg,event\n";
  for (int i = 0; i < 12; ++i)
    csv += std::to_string(0.1 * i) + "," + (i == 4 ? std::string("1e9") : std::to_string(-i)) + "," +
           (i == 8 ? "top" : i == 11 ? "impact" : "") + "\n";
  std::ofstream(dir / "bad.csv") << csv;
  EXPECT_EQ(run("diagnose-swing", (dir / "bad.csv").string() + " --json " + (dir / "o.json").string(), dir / "log.txt"), 2);
  const std::string log = slurp(dir / "log.txt");
  EXPECT_NE(log.find("bad.csv:6: column 'torso_rotation_deg'"), std::string::npos) << log;
  EXPECT_NE(log.find("[-360, 360] deg"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "o.json"));
}

// An OpenSim .mot (no clubhead data: the events come from --events),
// read with --format mot whatever its extension, compared on the joints it
// maps, the catalog cut to one candidate.
TEST(DiagnoseSwingCli, MotionFileWithGivenEvents) {
  const fs::path dir = test_support::freshTempDir("diagnose_swing", "mot");
  std::string mot = "swing\ninDegrees=yes\nendheader\ntime\tpelvis_rotation\tlumbar_rotation\tarm_flex_r\n";
  for (int i = 0; i <= 120; ++i) {
    const double t = 0.01 * i, top = 0.9, impact = 1.17;
    const double turn = t <= top ? -t / top : -1.0 + (t - top) / (impact - top) * 1.4;
    mot += std::to_string(t) + "\t" + std::to_string(60.0 * turn) + "\t" + std::to_string(45.0 * turn) + "\t" +
           std::to_string(30.0) + "\n";
  }
  std::ofstream(dir / "swing.txt") << mot;
  const fs::path json = dir / "out.json";
  ASSERT_EQ(run("diagnose-swing", (dir / "swing.txt").string() + " --format mot --events 0,0.9,1.17 --no-timing-fit "
                                      "--candidates torso_passive --threads 2 --json " + json.string(),
                dir / "log.txt"),
            0)
      << slurp(dir / "log.txt");
  const auto j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["input"]["format"], "mot");
  EXPECT_EQ(j["events"]["how"], "given");
  EXPECT_DOUBLE_EQ(j["events"]["top_s"].get<double>(), 0.9);
  EXPECT_EQ(j["channels"], nlohmann::json({"pelvis_rotation", "torso_rotation", "trail_shoulder_flex_ext"}));
  EXPECT_TRUE(j["best_timings"].is_null());
  EXPECT_EQ(j["candidates"].size(), 1u);
}

}  // namespace
}  // namespace golfdrive
