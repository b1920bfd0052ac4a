// `golfdrive shaft synth` and `golfdrive shaft tune` end to end: synthetic
// measured swings from a hidden club, a fit from a different start club,
// the tuned club file and tuning.json read back; bad measured-swing files
// as exit code 2 naming the file, the line and the expected range.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../common/command_log.h"

#include "scenarios/config/club_config.h"
#include "scenarios/tasks/shaft_task.h"

namespace golfdrive {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) { return test_support::freshTempDir("shaft_cli", name); }
int run(const std::string& args, const fs::path& log) {
  return test_support::runCommandToLog("shaft", args, log);
}
std::string slurp(const fs::path& p) { return test_support::slurpFile(p); }

const std::string kClubs = std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/clubs/";

// The hidden club: the default driver with a different EI shape (softer
// near the hands, stiffer at the tip), GJ 20 % low, more bending damping
// (the same hidden profile as tests/shaft/tuning_test.cpp).
void writeHiddenClub(const fs::path& file) {
  std::ofstream(file) << "name: hidden\nmodel: flexible\nlength_in: 45.75\ngrip_mass_g: 50\n"
                         "grip_length_in: 10.51\nbutt_counterweight_g: 0\nlead_grip_from_butt_in: 2.165\n"
                         "hand_spacing_in: 2.362\nshaft:\n  length_in: 44.0157\n"
                         "  mass_per_length_gpm: [64.0, -18.7835]\n  ei_nm2: [78.0, -70.0, 25.0, -5.0]\n"
                         "  gj_nm2: [32.0, -17.88912]\n  outer_diameter_mm: [15.5, -5.9034]\n"
                         "  bending_damping_ratio: 0.035\n  torsion_damping_ratio: 0.02\n"
                         "head_file: " << kClubs << "driver_head.yaml\n";
}

TEST(ShaftTuneCli, SynthThenTuneImprovesOnTheStartClubAndWritesAReadableClub) {
  const fs::path dir = tempDir("tune");
  writeHiddenClub(dir / "hidden.yaml");
  // Three short swings (2 train, 1 test) and few iterations: the plumbing
  // and a fit that moves the right way, in ~1 min of CPU. The recovery
  // itself (EI within 10 %) is tests/shaft's.
  ASSERT_EQ(run("synth --club " + (dir / "hidden.yaml").string() + " --count 3 --seed 4 --out " +
                    (dir / "swings").string(),
                dir / "synth.log"),
            0)
      << slurp(dir / "synth.log");
  ASSERT_TRUE(fs::exists(dir / "swings" / "swings.csv"));
  ASSERT_EQ(run("tune --club " + kClubs + "driver_default.yaml --swings " + (dir / "swings").string() +
                    " --test-fraction 0.34 --seed 2 --max-iterations 4 --threads 2 --out " + (dir / "out").string(),
                dir / "tune.log"),
            0)
      << slurp(dir / "tune.log");
  const std::string log = slurp(dir / "tune.log");
  EXPECT_NE(log.find("MAE at impact"), std::string::npos) << log;
  EXPECT_NE(log.find("start club, test"), std::string::npos) << log;

  const auto j = nlohmann::json::parse(slurp(dir / "out" / "tuning.json"));
  ASSERT_EQ(j["swings"].size(), 3u);
  int tests = 0;
  for (const auto& s : j["swings"]) tests += s["set"] == "test";
  EXPECT_EQ(tests, 1);
  EXPECT_GT(j["evaluations"].get<int>(), 0);
  EXPECT_GT(j["wall_s"].get<double>(), 0.0);
  const auto& mae = j["mae_at_impact"];
  for (const char* set : {"train", "test", "start_train", "start_test"})
    for (const char* k : {"toe_down_mm", "lead_mm", "twist_deg", "toe_down_sd_mm"})
      EXPECT_TRUE(mae[set][k].is_number()) << set << " " << k;
  // The hidden club's lead and toe-down at impact differ from the start
  // club's by several mm; the fit on the whole histories must cut the
  // test-swing error at least in half in four iterations (a smooth
  // least-squares problem that Levenberg-Marquardt reduces by orders of
  // magnitude within ~8 iterations, tests/shaft).
  const double start_err = mae["start_test"]["toe_down_mm"].get<double>() + mae["start_test"]["lead_mm"].get<double>();
  const double fit_err = mae["test"]["toe_down_mm"].get<double>() + mae["test"]["lead_mm"].get<double>();
  EXPECT_GT(start_err, 2.0);
  EXPECT_LT(fit_err, 0.5 * start_err);
  EXPECT_LT(mae["train"]["lead_mm"].get<double>(), mae["start_train"]["lead_mm"].get<double>());

  // The tuned club file is a club file, carrying the fitted profile.
  const scenarios::ClubConfig tuned = scenarios::loadClubFile((dir / "out" / "tuned_club.yaml").string());
  const scenarios::ClubConfig start = scenarios::loadClubFile(kClubs + "driver_default.yaml");
  EXPECT_EQ(tuned.model, "flexible");
  for (const auto& node : j["fitted"]["ei_nodes"]) {
    const double x = node["x_m"].get<double>();
    EXPECT_NEAR(tuned.description.shaft_profile.bending_stiffness_Nm2.at(x), node["fitted_ei_nm2"].get<double>(),
                1e-6 * node["fitted_ei_nm2"].get<double>());  // printed with 10 significant digits
  }
  EXPECT_NEAR(tuned.description.bending_damping_ratio, j["fitted"]["bending_damping_ratio"].get<double>(), 1e-7);
  // Everything not fitted is the start club's.
  EXPECT_NEAR(tuned.description.length_m, start.description.length_m, 1e-9);
  EXPECT_NEAR(tuned.description.head.mass_kg, start.description.head.mass_kg, 1e-9);
  EXPECT_NEAR(tuned.description.shaft_mass_kg, start.description.shaft_mass_kg, 1e-9);
  EXPECT_NEAR(tuned.description.head.p_HShaftTip_InH.z, start.description.head.p_HShaftTip_InH.z, 1e-9);
}

TEST(ShaftTuneCli, SwingShapesAreSeededAndInRange) {
  const auto a = scenarios::randomSwingShapes(6, 9), b = scenarios::randomSwingShapes(6, 9),
             c = scenarios::randomSwingShapes(6, 10);
  ASSERT_EQ(a.size(), 6u);
  bool differs = false;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].downswing_s, b[k].downswing_s);
    EXPECT_EQ(a[k].tilt_rad, b[k].tilt_rad);
    differs = differs || a[k].downswing_s != c[k].downswing_s;
    EXPECT_GE(a[k].downswing_s, 0.27);
    EXPECT_LE(a[k].downswing_s, 0.33);
    EXPECT_GE(a[k].backswing_scale, 0.9);
    EXPECT_LE(a[k].backswing_scale, 1.1);
  }
  EXPECT_TRUE(differs);
}

// A five-sample swing file; `bad_row` (1-based data row) gets `bad_cell`
// as its lead_mm.
void writeSwingSet(const fs::path& dir, const std::string& impact, int bad_row = 0, const std::string& bad_cell = "") {
  fs::create_directories(dir);
  std::ofstream f(dir / "swing_01.csv");
  f << "time_s,x_m,y_m,z_m,euler_y_rad,euler_x_rad,euler_z_rad,lead_mm,toe_down_mm\n";
  for (int i = 1; i <= 5; ++i)
    f << 0.01 * i << ",0,0.9,0,0,0.8," << -3.0 + 0.1 * i << "," << (i == bad_row ? bad_cell : "1.5") << ",-2\n";
  f.close();
  std::ofstream(dir / "swings.csv") << "file,impact_time_s\nswing_01.csv," << impact << "\nswing_01.csv,0.03\n";
}

void expectInputError(const fs::path& dir, const std::vector<std::string>& parts) {
  const fs::path log = dir / "log.txt";
  EXPECT_EQ(run("tune --club " + kClubs + "driver_default.yaml --swings " + dir.string() + " --out " +
                    (dir / "out").string(),
                log),
            2)
      << slurp(log);
  const std::string text = slurp(log);
  for (const auto& p : parts) EXPECT_NE(text.find(p), std::string::npos) << "missing '" << p << "' in: " << text;
  EXPECT_FALSE(fs::exists(dir / "out" / "tuning.json"));
}

TEST(ShaftTuneCli, BadCellsNameTheFileLineAndRange) {
  const fs::path root = tempDir("bad");
  writeSwingSet(root / "text", "0.03", 2, "abc");
  expectInputError(root / "text", {"swing_01.csv:3", "lead_mm", "is not a finite number"});
  writeSwingSet(root / "range", "0.03", 4, "900");
  expectInputError(root / "range", {"swing_01.csv:5", "lead_mm", "[-500"});
  writeSwingSet(root / "empty", "0.03", 1, "");
  expectInputError(root / "empty", {"swing_01.csv:2", "lead_mm", "empty"});
}

TEST(ShaftTuneCli, BadIndexNamesTheIndexLine) {
  const fs::path root = tempDir("index");
  writeSwingSet(root / "impact", "0.2");  // after the last sample (0.05 s)
  expectInputError(root / "impact", {"swings.csv:2", "impact_time_s", "outside [0.01"});
  writeSwingSet(root / "missing", "0.03");
  std::ofstream(root / "missing" / "swings.csv") << "file,impact_time_s\nswing_01.csv,0.03\nnone.csv,0.03\n";
  expectInputError(root / "missing", {"swings.csv:3", "none.csv"});
  writeSwingSet(root / "one", "0.03");
  std::ofstream(root / "one" / "swings.csv") << "file,impact_time_s\nswing_01.csv,0.03\n";
  expectInputError(root / "one", {"swings.csv", "at least 2"});
}

}  // namespace
}  // namespace golfdrive
