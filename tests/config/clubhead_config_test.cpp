// The clubhead YAML reader (scenarios/config/clubhead_config.h), the default head
// file and the `golfdrive impact` command contract: one JSON object with
// the documented keys, exit code 2 with a clear message on bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

#include "../common/cli_test_util.h"
#include "core/input_error.h"
#include "core/units.h"
#include "impact/impact.h"
#include "scenarios/config/clubhead_config.h"

namespace golfdrive::impact {
namespace {

using testing_util::runGolfdrive;
using testing_util::scratchDir;
using testing_util::writeText;

const std::string kDefaultHeadFile = std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/clubs/driver_head.yaml";

std::string loadError(const std::string& yaml) {
  try {
    scenarios::readClubhead(scenarios::YamlMap::loadString(yaml, "head.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

nlohmann::json impactJson(const std::string& args) {
  const auto r = runGolfdrive("impact " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return nlohmann::json::parse(r.output);
}

}  // namespace

TEST(ClubheadConfig, DefaultHeadFileIsTheDefaultHead) {
  const Clubhead f = scenarios::loadClubheadFile(kDefaultHeadFile);
  const Clubhead d;
  // 1e-15: unit conversions of the same decimal numbers, round-off only.
  EXPECT_NEAR(f.mass_kg, d.mass_kg, 1e-15);
  EXPECT_NEAR(norm(f.p_HCg_InH - d.p_HCg_InH), 0.0, 1e-15);
  EXPECT_NEAR(f.inertia_about_cg_InH.xx, d.inertia_about_cg_InH.xx, 1e-15);
  EXPECT_NEAR(f.inertia_about_cg_InH.yy, d.inertia_about_cg_InH.yy, 1e-15);
  EXPECT_NEAR(f.inertia_about_cg_InH.zz, d.inertia_about_cg_InH.zz, 1e-15);
  EXPECT_NEAR(f.loft_rad, d.loft_rad, 1e-15);
  EXPECT_NEAR(f.lie_rad, d.lie_rad, 1e-15);
  EXPECT_NEAR(norm(f.p_HShaftTip_InH - d.p_HShaftTip_InH), 0.0, 1e-15);
  EXPECT_NEAR(f.bulge_radius_m, d.bulge_radius_m, 1e-15);
  EXPECT_NEAR(f.roll_radius_m, d.roll_radius_m, 1e-15);
  EXPECT_NEAR(f.face_half_width_m, d.face_half_width_m, 1e-15);
  EXPECT_NEAR(f.face_half_height_m, d.face_half_height_m, 1e-15);
  EXPECT_EQ(f.cor_at_centre, d.cor_at_centre);
  EXPECT_EQ(f.friction_coefficient, d.friction_coefficient);
  // The representative head: 200–204 g, CG ≈ 40 mm behind,
  // heel–toe MOI ≈ 5000 g·cm², 10.5°, COR 0.83.
  EXPECT_GE(units::kgToG(d.mass_kg), 200.0);
  EXPECT_LE(units::kgToG(d.mass_kg), 204.0);
  EXPECT_NEAR(units::mToMm(-d.p_HCg_InH.x), 40.0, 5.0);
  EXPECT_NEAR(d.inertia_about_cg_InH.yy * 1e7, 5000.0, 500.0);
}

TEST(ClubheadConfig, ReadsUnitsInKeyNames) {
  const Clubhead h = scenarios::readClubhead(scenarios::YamlMap::loadString(
      "mass_g: 204\ncg_mm: [-42.3, 2.9, 1.0]\n"
      "inertia_gcm2: {xx: 2843, yy: 5679, zz: 4085, xy: -733, xz: 530.2, yz: 0.5}\n"
      "loft_deg: 9.8\nbulge_radius_mm: 305\nface_width_mm: 90\n",
      "danaei.yaml"));
  EXPECT_NEAR(h.mass_kg, 0.204, 1e-15);
  EXPECT_NEAR(h.p_HCg_InH.x, -0.0423, 1e-15);
  EXPECT_NEAR(h.inertia_about_cg_InH.xy, -733e-7, 1e-18);
  EXPECT_NEAR(h.loft_rad, units::degToRad(9.8), 1e-15);
  EXPECT_NEAR(h.face_half_width_m, 0.045, 1e-15);
}

TEST(ClubheadConfig, BadValuesNameFileLineAndKey) {
  std::string e = loadError("loft_deg: 10\nmass_g: -200\n");
  EXPECT_NE(e.find("head.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("mass_g"), std::string::npos) << e;
  e = loadError("mass_g: 200\ninertia_gcm2: {xx: 1000, yy: 5000, zz: 2000}\n");
  EXPECT_NE(e.find("head.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("inertia_gcm2"), std::string::npos) << e;
  EXPECT_NE(e.find("triangle inequality"), std::string::npos) << e;
  e = loadError("inertia_gcm2: {xx: 2900, yy: 5000, zz: 4100, xy: 4000}\n");
  EXPECT_NE(e.find("not positive definite"), std::string::npos) << e;
  e = loadError("cor_at_centre: 1.3\n");
  EXPECT_NE(e.find("cor_at_centre"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(ClubheadConfig, ImpactModelByNameWithAdjustmentOverrides) {
  const ImpactModel d = scenarios::readImpactModel(scenarios::YamlMap::loadString("{}", "s.yaml"));
  EXPECT_EQ(d.name, kDefaultImpactModel);
  EXPECT_NEAR(d.adjustments.ball_centre_offset_up_m, -0.5e-3, 1e-15);
  EXPECT_NEAR(d.adjustments.ball_centre_offset_toe_m, -0.07e-3, 1e-15);
  const ImpactModel o = scenarios::readImpactModel(scenarios::YamlMap::loadString(
      "model: petersen_mcphee\nadded_head_mass_g: 1.5\n", "s.yaml"));
  EXPECT_EQ(o.name, "petersen_mcphee");
  EXPECT_NEAR(o.adjustments.added_head_mass_kg, 1.5e-3, 1e-15);
  EXPECT_EQ(o.adjustments.ball_centre_offset_up_m, 0.0);
  std::string e;
  try {
    scenarios::readImpactModel(scenarios::YamlMap::loadString("model: hertz\n", "s.yaml"));
  } catch (const InputError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("s.yaml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("petersen_mcphee"), std::string::npos) << e;
}

TEST(ImpactCli, JsonHasTheContractKeysAndPhysicalValues) {
  const auto j = impactJson("--speed-mph 100");
  for (const char* key : {"ball_speed_mph", "launch_angle_deg", "launch_direction_deg", "backspin_rpm",
                          "sidespin_rpm", "smash_factor", "spin_axis_deg", "toe_mm", "up_mm",
                          "on_face", "sliding", "head_speed_after_mph"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GE(j["smash_factor"].get<double>(), 1.44);
  EXPECT_LE(j["smash_factor"].get<double>(), 1.52);
  EXPECT_NEAR(j["dynamic_loft_deg"].get<double>(), 10.5, 1e-12);  // default: static loft
  // The default head file gives the same impact as the built-in default.
  const auto f = impactJson("--speed-mph 100 --club " + kDefaultHeadFile);
  EXPECT_DOUBLE_EQ(f["ball_speed_mph"].get<double>(), j["ball_speed_mph"].get<double>());
}

TEST(ImpactCli, BallSectionOfTheClubFileIsUsed) {
  // A lighter ball leaves faster (momentum: v_n ∝ 1/(1 + m/M)).
  const std::string dir = scratchDir("impact_cli_ball");
  writeText(dir + "/light.yaml", "ball:\n  mass_g: 40\n  diameter_mm: 42.67\n");
  const double light = impactJson("--speed-mph 100 --club " + dir + "/light.yaml")["ball_speed_mph"].get<double>();
  const double standard = impactJson("--speed-mph 100")["ball_speed_mph"].get<double>();
  EXPECT_GT(light, standard * 1.01);
}

TEST(ImpactCli, SignsFollowConventions) {
  EXPECT_LT(impactJson("--speed-mph 100 --toe-mm 20")["sidespin_rpm"].get<double>(), 0.0);
  EXPECT_GT(impactJson("--speed-mph 100 --toe-mm -20")["sidespin_rpm"].get<double>(), 0.0);
  const auto open = impactJson("--speed-mph 100 --face-deg 3");
  EXPECT_GT(open["launch_direction_deg"].get<double>(), 0.0);
  EXPECT_GT(open["sidespin_rpm"].get<double>(), 0.0);
  EXPECT_LT(impactJson("--speed-mph 100 --path-deg 4")["sidespin_rpm"].get<double>(), 0.0);
  EXPECT_GT(impactJson("--speed-mph 100 --up-mm 8")["launch_angle_deg"].get<double>(),
            impactJson("--speed-mph 100")["launch_angle_deg"].get<double>());
  EXPECT_GT(impactJson("--speed-mph 100 --loft-deg 13 --attack-deg 3")["launch_angle_deg"].get<double>(),
            impactJson("--speed-mph 100")["launch_angle_deg"].get<double>());
}

TEST(ImpactCli, BadInputExitsTwoWithAClearMessage) {
  auto r = runGolfdrive("impact --speed-mph 100 --toe-mm 60 --json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("off the face"), std::string::npos) << r.output;
  r = runGolfdrive("impact --speed-mph -5 --json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--speed-mph"), std::string::npos) << r.output;
  r = runGolfdrive("impact --json");
  EXPECT_EQ(r.exit_code, 2);
  r = runGolfdrive("impact --speed-mph 100 --model nonsense");
  EXPECT_EQ(r.exit_code, 2);
  const std::string dir = scratchDir("impact_cli");
  writeText(dir + "/bad.yaml", "mass_g: 200\ninertia_gcm2: {xx: 1000, yy: 5000, zz: 2000}\n");
  r = runGolfdrive("impact --speed-mph 100 --club " + dir + "/bad.yaml --json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bad.yaml:2"), std::string::npos) << r.output;
  writeText(dir + "/ball.yaml", "mass_g: 200\nball:\n  mass_g: -45\n");
  r = runGolfdrive("impact --speed-mph 100 --club " + dir + "/ball.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("ball.yaml:3"), std::string::npos) << r.output;
  writeText(dir + "/typo.yaml", "mass_gram: 200\n");
  r = runGolfdrive("impact --speed-mph 100 --club " + dir + "/typo.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("mass_gram"), std::string::npos) << r.output;
}

}  // namespace golfdrive::impact
