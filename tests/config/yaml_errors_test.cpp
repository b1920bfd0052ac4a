// Strict YAML reading: every kind of bad input names the file, the line,
// the key and what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/config/scenario.h"

using namespace golfdrive;
using namespace golfdrive::scenarios;
using ::testing::HasSubstr;

namespace {

const char* kGood = R"(name: t
task: flight
launch:
  ball_speed_mph: 150
  launch_angle_deg: 12
  launch_direction_deg: 0
  backspin_rpm: 2500
  sidespin_rpm: 0
)";

std::string errorOf(const std::string& text) {
  try {
    parseScenario(text, "case.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(YamlErrors, GoodScenarioParses) {
  const Scenario s = parseScenario(kGood, "case.yaml");
  EXPECT_EQ(s.task, "flight");
  EXPECT_NEAR(s.launch.ball_speed_mps, units::mphToMps(150.0), 1e-12);
  EXPECT_EQ(s.sha256.size(), 64u);
}

TEST(YamlErrors, UnknownKeyNamesFileLineAndKey) {
  const std::string e = errorOf(std::string(kGood) + "weather:\n  air_densty_kgm3: 1.2\n");
  EXPECT_THAT(e, HasSubstr("case.yaml:10:"));
  EXPECT_THAT(e, HasSubstr("unknown key 'weather.air_densty_kgm3'"));
}

TEST(YamlErrors, MissingRequiredKeyNamesKeyAndRange) {
  std::string text = kGood;
  text.erase(text.find("  backspin_rpm: 2500\n"), 20);
  const std::string e = errorOf(text);
  EXPECT_THAT(e, HasSubstr("case.yaml:3:"));  // the 'launch' section's line
  EXPECT_THAT(e, HasSubstr("launch.backspin_rpm"));
  EXPECT_THAT(e, HasSubstr("missing"));
  EXPECT_THAT(e, HasSubstr("[-15000, 15000]"));
}

TEST(YamlErrors, WrongTypeNamesKeyAndExpectedType) {
  std::string text = kGood;
  text.replace(text.find("150"), 3, "fast");
  const std::string e = errorOf(text);
  EXPECT_THAT(e, HasSubstr("case.yaml:4:"));
  EXPECT_THAT(e, HasSubstr("launch.ball_speed_mph"));
  EXPECT_THAT(e, HasSubstr("expected a number in [0, 250]"));
  EXPECT_THAT(e, HasSubstr("'fast'"));
}

TEST(YamlErrors, OutOfRangeNamesValueAndRange) {
  std::string text = kGood;
  text.replace(text.find("12"), 2, "95");
  const std::string e = errorOf(text);
  EXPECT_THAT(e, HasSubstr("case.yaml:5:"));
  EXPECT_THAT(e, HasSubstr("launch.launch_angle_deg"));
  EXPECT_THAT(e, HasSubstr("95 is out of range"));
  EXPECT_THAT(e, HasSubstr("[-90, 90]"));
}

TEST(YamlErrors, ConflictsAndChoicesAreErrors) {
  EXPECT_THAT(errorOf(std::string(kGood) + "weather:\n  air_density_kgm3: 1.2\n  temperature_c: 20\n"),
              HasSubstr("not both"));
  EXPECT_THAT(errorOf(std::string(kGood) + "flight:\n  aero_model: magic\n"),
              HasSubstr("'magic' is not one of: thesis, vacuum"));
  EXPECT_THAT(errorOf(std::string(kGood) + "weather:\n  wind_mps: [1, 2]\n"),
              HasSubstr("expected a list of 3 numbers"));
  EXPECT_THAT(errorOf("launch: [1, 2\n"), HasSubstr("case.yaml:"));  // syntax error
  EXPECT_THAT(errorOf("- 1\n- 2\n"), HasSubstr("expected a mapping"));
  EXPECT_THAT(errorOf(std::string(kGood) + "task: dance\n"), HasSubstr("case.yaml:9: key 'task' appears twice"));
  EXPECT_THAT(errorOf("task: dance\n"), HasSubstr("'dance' is not one of"));
}

TEST(YamlErrors, WeatherBlockGivesDensity) {
  const Scenario s = parseScenario(
      std::string(kGood) + "weather:\n  temperature_c: 15\n  altitude_m: 0\n  relative_humidity_pct: 0\n",
      "case.yaml");
  EXPECT_NEAR(s.flight.air_density_kgm3, 1.225, 5e-4);
}

TEST(YamlErrors, EmbeddedDefaultIsValid) {
  // The nominal drive: self-contained (no file references), task simulate,
  // driver A1 length-scaled to 46 in (thesis Sec. 5.1) on a 4 in tee.
  const Scenario s = embeddedDefaultScenario();
  EXPECT_EQ(s.name, "nominal_drive");
  EXPECT_EQ(s.task, "simulate");
  EXPECT_NEAR(s.drive.club.length_m, 46 * 0.0254, 1e-12);
  EXPECT_NEAR(s.drive.tee.length_m, 4 * 0.0254, 1e-12);
}
