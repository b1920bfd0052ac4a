// Golfer and schedule YAML, and the `golfdrive swing` command.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "../common/cli_test_util.h"
#include "core/input_error.h"
#include "scenarios/config/golfer_config.h"

namespace golfdrive::scenarios {
namespace {

using testing_util::readText;
using testing_util::runGolfdrive;
using testing_util::scratchDir;
using testing_util::writeText;

const std::string kSource = GOLFDRIVE_SOURCE_DIR;

std::string errorOf(const std::string& yaml, bool schedule = false) {
  try {
    const YamlMap m = YamlMap::loadString(yaml, "test.yaml");
    if (schedule)
      readSchedule(m);
    else
      readGolferConfig(m);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GolferYaml, ShippedFilesEqualTheCodeDefaults) {
  const GolferConfig c = loadGolferFile(kSource + "/scenarios/golfers/default.yaml");
  const GolferConfig d;
  EXPECT_NEAR(c.golfer.body.height_m, d.golfer.body.height_m, 1e-12);
  EXPECT_NEAR(c.golfer.body.torso_forward_tilt_rad, d.golfer.body.torso_forward_tilt_rad, 1e-12);
  EXPECT_NEAR(c.golfer.muscles.pelvis_damping_Ns_per_m, d.golfer.muscles.pelvis_damping_Ns_per_m, 1e-12);
  EXPECT_EQ(c.golfer.muscles.shoulder_split, d.golfer.muscles.shoulder_split);
  EXPECT_NEAR(c.club.length_m, d.club.length_m, 1e-12);
  EXPECT_NEAR(c.address.elbow_target_rad, d.address.elbow_target_rad, 1e-3);
  EXPECT_EQ(c.swing.integrator, d.swing.integrator);
  EXPECT_NEAR(c.swing.sample_interval_s, d.swing.sample_interval_s, 1e-12);

  const golfer::ActivationSchedule s = loadScheduleFile(kSource + "/scenarios/schedules/table_4_4.yaml");
  const golfer::ActivationSchedule t;  // Table 4.4
  EXPECT_EQ(s.pelvis_bs_off_s, t.pelvis_bs_off_s);
  EXPECT_EQ(s.wrist_ds_off_s, t.wrist_ds_off_s);
  EXPECT_EQ(s.trail_ratio_ds, t.trail_ratio_ds);
  EXPECT_EQ(s.pelvis_mfg_off_s, t.pelvis_mfg_off_s);
}

TEST(GolferYaml, BadInputNamesFileLineKeyAndRange) {
  std::string e = errorOf("height_cm: 300\n");
  EXPECT_NE(e.find("test.yaml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("height_cm"), std::string::npos) << e;
  EXPECT_NE(e.find("230"), std::string::npos) << e;  // the accepted range
  e = errorOf("club:\n  length_in: 52\n");
  EXPECT_NE(e.find("length_in"), std::string::npos) << e;
  e = errorOf("swing:\n  integrator: euler\n");
  EXPECT_NE(e.find("integrator"), std::string::npos) << e;
  e = errorOf("heigth_cm: 180\n");  // a typo is not silently ignored
  EXPECT_NE(e.find("heigth_cm"), std::string::npos) << e;
  e = errorOf("address:\n  pelvis_height_min: 0.55\n  pelvis_height_max: 0.45\n");
  EXPECT_NE(e.find("pelvis_height_min"), std::string::npos) << e;
  e = errorOf("shoulder_torque_split: product\n");
  EXPECT_NE(e.find("shoulder_torque_split"), std::string::npos) << e;
  EXPECT_NE(e.find("vector"), std::string::npos) << e;  // the accepted choices
  e = errorOf("isometric_torques_Nm:\n  shoulder_total: -5\n");
  EXPECT_NE(e.find("isometric_torques_Nm.shoulder_total"), std::string::npos) << e;
  e = errorOf("isometric_torques_Nm:\n  shoulder: 200\n");  // not a key of that map
  EXPECT_NE(e.find("shoulder"), std::string::npos) << e;
}

TEST(GolferYaml, ShoulderTorqueSplitIsReadFromTheFile) {
  using Split = golfer::MuscleParams::ShoulderSplit;
  EXPECT_EQ(readGolferConfig(YamlMap::loadString("shoulder_torque_split: sum\n", "t.yaml"))
                .golfer.muscles.shoulder_split,
            Split::kSum);
  // Absent, the default: the vector reading (golfer.h, docs/golfer.md).
  EXPECT_EQ(readGolferConfig(YamlMap::loadString("mass_kg: 73\n", "t.yaml")).golfer.muscles.shoulder_split,
            Split::kVector);
}

TEST(GolferYaml, RangeOfMotionDegreesReplaceTheNamedJointsOnly) {
  const GolferConfig c = readGolferConfig(YamlMap::loadString(
      "range_of_motion_deg:\n  lead_wrist_deviation: [-35, 45]\n", "t.yaml"));
  const auto defaults = golfer::rangeOfMotion();
  EXPECT_NEAR(c.golfer.range_of_motion[golfer::kLeadWristUlnRad].second, 45 * M_PI / 180, 1e-12);
  EXPECT_NEAR(c.golfer.range_of_motion[golfer::kLeadWristUlnRad].first, -35 * M_PI / 180, 1e-12);
  for (int j = 0; j < golfer::kNumCoords; ++j)
    if (j != golfer::kLeadWristUlnRad) {
      EXPECT_EQ(c.golfer.range_of_motion[j], defaults[j]) << j;
    }
  std::string e = errorOf("range_of_motion_deg:\n  lead_wrist_deviation: [40, 30]\n");
  EXPECT_NE(e.find("test.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("min < max"), std::string::npos) << e;
  e = errorOf("range_of_motion_deg:\n  lead_wrist: [-35, 45]\n");  // not a joint's name
  EXPECT_NE(e.find("lead_wrist"), std::string::npos) << e;
  e = errorOf("range_of_motion_deg:\n  pelvis_x: [-1, 1]\n");  // the slider is not a rotation
  EXPECT_NE(e.find("pelvis_x"), std::string::npos) << e;
  e = errorOf("range_of_motion_deg:\n  torso_rotation: [-60]\n");
  EXPECT_NE(e.find("torso_rotation"), std::string::npos) << e;
}

// extensions: each named one is switched on, its given parameters set,
// the others at the golfer catalog's defaults; keys and ranges are the
// catalog's (golfer/extensions.h).
TEST(GolferYaml, ExtensionsAreSwitchedOnWithTheirParameters) {
  const GolferConfig c = readGolferConfig(YamlMap::loadString(
      "extensions:\n  lumbar: {stiffness_Nm_per_rad: 80, max_torque_Nm: 120}\n  shoulder_girdle: {}\n", "t.yaml"));
  const golfer::GolferExtensions& e = c.golfer.extensions;
  const golfer::GolferExtensions defaults;
  EXPECT_TRUE(e.lumbar.enabled);
  EXPECT_EQ(e.lumbar.stiffness_Nm_per_rad, 80.0);
  EXPECT_EQ(e.lumbar.max_torque_Nm, 120.0);
  EXPECT_EQ(e.lumbar.damping_Nms_per_rad, defaults.lumbar.damping_Nms_per_rad);
  EXPECT_TRUE(e.shoulder_girdle.enabled);
  EXPECT_EQ(e.shoulder_girdle.stiffness_N_per_m, defaults.shoulder_girdle.stiffness_N_per_m);
  EXPECT_FALSE(e.pelvis_range.enabled);
  // Without the section the golfer is the plain model.
  EXPECT_FALSE(readGolferConfig(YamlMap::loadString("mass_kg: 73\n", "t.yaml")).golfer.extensions.any());
}

TEST(GolferYaml, BadExtensionNamesFileLineKeyAndRange) {
  std::string e = errorOf("mass_kg: 73\nextensions:\n  lumbar:\n    stiffness_Nm_per_rad: 2\n");
  EXPECT_NE(e.find("test.yaml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("extensions.lumbar.stiffness_Nm_per_rad"), std::string::npos) << e;
  EXPECT_NE(e.find("100000"), std::string::npos) << e;   // the catalog's range 5 - 1e5
  e = errorOf("extensions:\n  lumbar: {max_torque_Nm: 500}\n");
  EXPECT_NE(e.find("max_torque_Nm"), std::string::npos) << e;
  EXPECT_NE(e.find("400"), std::string::npos) << e;
  e = errorOf("extensions:\n  lumbar: {stiffness: 80}\n");   // not a parameter's name (no unit)
  EXPECT_NE(e.find("stiffness"), std::string::npos) << e;
  e = errorOf("extensions:\n  spine: {}\n");   // not an extension's name
  EXPECT_NE(e.find("spine"), std::string::npos) << e;
  e = errorOf("extensions:\n  pelvis_range: {breakpoint_scale: .nan}\n");
  EXPECT_NE(e.find("breakpoint_scale"), std::string::npos) << e;
}

TEST(SwingCommand, BadExtensionExitsWithCode2) {
  const std::string dir = scratchDir("swing_bad_extension");
  writeText(dir + "/g.yaml", "extensions:\n  shoulder_girdle:\n    stiffness_N_per_m: 10\n");
  const auto r = runGolfdrive("swing --golfer " + dir + "/g.yaml --out " + dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("g.yaml:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stiffness_N_per_m"), std::string::npos) << r.output;
}

TEST(ScheduleYaml, SequencingAndMissingKeysAreErrors) {
  std::string text = readText(kSource + "/scenarios/schedules/table_4_4.yaml");
  EXPECT_EQ(errorOf(text, true), "");
  std::string bad = text;
  bad.replace(bad.find("elbow_ds_off_s: 1.069"), 21, "elbow_ds_off_s: 0.900");
  std::string e = errorOf(bad, true);
  EXPECT_NE(e.find("elbow_ds_off_s"), std::string::npos) << e;
  EXPECT_NE(e.find("elbow_ds_on_s"), std::string::npos) << e;
  bad = text;
  bad.erase(bad.find("lead_ratio_bs"), std::string("lead_ratio_bs: 0.927\n").size());
  e = errorOf(bad, true);
  EXPECT_NE(e.find("lead_ratio_bs"), std::string::npos) << e;
}

TEST(SwingCommand, WritesTheSwingCsvAndSummary) {
  const std::string dir = scratchDir("swing_cmd");
  const auto r = runGolfdrive("swing --golfer " + kSource + "/scenarios/golfers/default.yaml --schedule " +
                              kSource + "/scenarios/schedules/table_4_4.yaml --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = readText(dir + "/swing.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  for (const char* col : {"time_s", "pelvis_x_m", "trail_elbow_flex_ext_rad", "lead_wrist_deviation_radps",
                          "pelvis_rotation_mtg_Nm", "trail_wrist_flex_ext_passive_Nm", "grip_vx_mps",
                          "clubhead_speed_mph", "loop_error_m", "kinetic_energy_J",
                          "potential_energy_J", "active_work_J", "passive_work_J"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  // 1.2 s at 2 ms: 601 rows plus the header.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 602);
  const std::string json = readText(dir + "/swing.json");
  EXPECT_NE(json.find("clubhead_speed_at_ball_plane_mph"), std::string::npos);
  EXPECT_NE(json.find("golfdrive_version"), std::string::npos);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  // The ball sits on the drive's default tee: 4 in, 0.5 in of it in the
  // ground, so its centre is 3.5 in + one radius (42.67 mm / 2) up.
  const nlohmann::json j = nlohmann::json::parse(json);
  EXPECT_EQ(j["tee_length_in"].get<double>(), 4.0);
  EXPECT_NEAR(j["address"]["ball_centre_mm"][1].get<double>(), 3.5 * 25.4 + 42.67 / 2, 1e-9);
  const auto bad = runGolfdrive("swing --tee-length-in 9 --out " + dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--tee-length-in"), std::string::npos) << bad.output;
}

TEST(SwingCommand, BadInputExitsWithCode2) {
  const std::string dir = scratchDir("swing_bad");
  writeText(dir + "/g.yaml", "mass_kg: -5\n");
  const auto r = runGolfdrive("swing --golfer " + dir + "/g.yaml --out " + dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("mass_kg"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace golfdrive::scenarios
