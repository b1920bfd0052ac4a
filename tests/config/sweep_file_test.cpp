// The sweep file and its overrides (scenarios/tasks/sweep_task.h): each variant's
// scenario is the base with its `set` applied, and every bad entry is an
// InputError at its line in the sweep file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "../common/input_error_of.h"
#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/config/sweep_variant.h"
#include "scenarios/tasks/sweep_task.h"

namespace golfdrive::scenarios {
namespace {

using ::testing::HasSubstr;

const std::string kScenarios = std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios";

// A sweep on `base` (a file in scenarios/) whose variants start on line 5.
std::string sweepText(const std::string& base, const std::string& variants) {
  return "name: test_sweep\ntask: sweep\nbase: " + base + "\nvariants:\n" + variants;
}

SweepScenario parse(const std::string& base, const std::string& variants) {
  return parseSweepScenario(sweepText(base, variants), "sweep.yaml", kScenarios);
}

Scenario variantScenario(const SweepScenario& sweep, std::size_t i) {
  return parseVariantScenario(sweep, i, variantScenarioText(sweep, i), "variant.yaml");
}

std::string errorOf(const std::function<void()>& f) { return testing_util::inputErrorOf(f); }

TEST(SweepFile, ReadsVariantsTheirOverridesAndThesisNumbers) {
  const SweepScenario s = parse("optimize_nominal.yaml",
                                "  - name: a\n"
                                "    set: {club.length_in: 44}\n"
                                "    thesis: {carry_yd: 274, sidespin_rpm: -396}\n"
                                "  - name: b\n");
  ASSERT_EQ(s.variants.size(), 2u);
  EXPECT_EQ(s.base_path, kScenarios + "/optimize_nominal.yaml");
  EXPECT_EQ(s.variants[0].name, "a");
  EXPECT_EQ(s.variants[0].line, 5);
  ASSERT_EQ(s.variants[0].set.size(), 1u);
  EXPECT_EQ(s.variants[0].set[0].key_path, "club.length_in");
  ASSERT_EQ(s.variants[0].thesis.size(), 2u);
  EXPECT_EQ(s.variants[0].thesis[1].first, "sidespin_rpm");
  EXPECT_EQ(s.variants[0].thesis[1].second, -396.0);
  EXPECT_TRUE(s.variants[1].set.empty());
}

TEST(SweepFile, NestedOverrideReplacesTheBaseValue) {
  const SweepScenario s = parse("optimize_nominal.yaml",
                                "  - name: short\n    set: {club.length_in: 44, club.head.mass_g: 210}\n"
                                "  - name: base\n");
  const Scenario shortened = variantScenario(s, 0), base = variantScenario(s, 1);
  EXPECT_NEAR(shortened.drive.club.length_m, units::inToM(44.0), 1e-12);
  EXPECT_NEAR(base.drive.club.length_m, units::inToM(46.0), 1e-12);
  EXPECT_NEAR(shortened.drive.club.head.mass_kg, units::gToKg(210.0), 1e-12);
  EXPECT_NEAR(base.drive.club.head.mass_kg, units::gToKg(204.35), 1e-12);
  // The rest of the base, FILE paths included (golfers/default.yaml, relative
  // to the base's folder), comes through unchanged.
  EXPECT_EQ(shortened.task, "optimize");
  EXPECT_EQ(shortened.optimize.max_evaluations, 20480);  // the base file's
  EXPECT_EQ(shortened.optimize.continuation.size(), base.optimize.continuation.size());
  EXPECT_EQ(shortened.drive.golfer.body.mass_kg, base.drive.golfer.body.mass_kg);
}

TEST(SweepFile, NewLeafInAnExistingMapAndNewTopLevelSection) {
  // optimize_nominal.yaml's tee has only length_in and it has no weather.
  const SweepScenario s = parse("optimize_nominal.yaml",
                                "  - name: moved\n"
                                "    set: {tee.ball_z_offset_mm: -20, weather: {wind_mps: [-4.4704, 0, 0]},"
                                " optimize.optimize_tee_length: true}\n");
  const Scenario v = variantScenario(s, 0);
  EXPECT_NEAR(v.drive.tee.ball_z_offset_m, -0.020, 1e-12);
  EXPECT_NEAR(v.drive.flight.wind.velocity_mps_InG.x, -4.4704, 1e-12);
  EXPECT_TRUE(v.optimize_space.tee_height);
}

TEST(SweepFile, MaxEvaluationsOverrideIsPartOfAnOptimizeVariantsText) {
  const SweepScenario s = parse("optimize_nominal.yaml", "  - name: a\n");
  const std::string text = variantScenarioText(s, 0, 120);
  EXPECT_NE(text, variantScenarioText(s, 0));
  EXPECT_EQ(parseVariantScenario(s, 0, text, "v.yaml").optimize.max_evaluations, 120);
  // A simulate base has no budget to override.
  const SweepScenario sim = parse("nominal_drive.yaml", "  - name: a\n");
  EXPECT_EQ(variantScenarioText(sim, 0, 120), variantScenarioText(sim, 0));
}

TEST(SweepFile, KeyWhoseParentIsNotInTheBaseIsAnErrorAtItsLine) {
  const SweepScenario s = parse("optimize_nominal.yaml",
                                "  - name: a\n"
                                "    set:\n"
                                "      club.length_in: 44\n"
                                "      weather.wind_mps: [1, 0, 0]\n");
  const std::string e = errorOf([&] { variantScenarioText(s, 0); });
  EXPECT_THAT(e, HasSubstr("sweep.yaml:8:"));
  EXPECT_THAT(e, HasSubstr("weather.wind_mps"));
  EXPECT_THAT(e, HasSubstr("'weather' is not in the base scenario"));
}

TEST(SweepFile, PathThroughAValueOrMalformedIsAnError) {
  const SweepScenario through = parse("optimize_nominal.yaml", "  - name: a\n    set: {club.length_in.x: 1}\n");
  const std::string e1 = errorOf([&] { variantScenarioText(through, 0); });
  EXPECT_THAT(e1, HasSubstr("sweep.yaml:6:"));
  EXPECT_THAT(e1, HasSubstr("'club.length_in' is a value"));
  const SweepScenario empty = parse("optimize_nominal.yaml", "  - name: a\n    set: {club..length_in: 1}\n");
  EXPECT_THAT(errorOf([&] { variantScenarioText(empty, 0); }), HasSubstr("not a dotted key path"));
}

TEST(SweepFile, ValueOfTheWrongKindIsAnErrorAtTheSetLine) {
  // A number where the base has a sequence.
  const SweepScenario seq = parse("nominal_drive.yaml", "  - name: a\n    set: {weather.wind_mps: 3}\n");
  const std::string e1 = errorOf([&] { variantScenarioText(seq, 0); });
  EXPECT_THAT(e1, HasSubstr("sweep.yaml:6:"));
  EXPECT_THAT(e1, HasSubstr("expected a sequence"));
  // A value the scenario reader rejects is reported at the set entry too.
  const SweepScenario range = parse("nominal_drive.yaml",
                                    "  - name: a\n    set:\n      seed: 3\n      tee.length_in: 9\n");
  const std::string e2 = errorOf([&] { variantScenario(range, 0); });
  EXPECT_THAT(e2, HasSubstr("sweep.yaml:8: variant 'a', set 'tee.length_in'"));
  EXPECT_THAT(e2, HasSubstr("out of range"));
  const SweepScenario text = parse("nominal_drive.yaml", "  - name: a\n    set: {club.length_in: long}\n");
  EXPECT_THAT(errorOf([&] { variantScenario(text, 0); }), HasSubstr("sweep.yaml:6: variant 'a', set 'club.length_in'"));
}

TEST(SweepFile, VariantNamesAreUniqueAndSafeFolderNames) {
  const std::string dup = errorOf([] { parse("nominal_drive.yaml", "  - name: a\n  - name: b\n  - name: A\n"); });
  EXPECT_THAT(dup, HasSubstr("sweep.yaml:7:"));
  EXPECT_THAT(dup, HasSubstr("names two variants"));
  for (const std::string bad : {"a/b", "..", ".hidden", "a b", "\"\""}) {
    const std::string e = errorOf([&] { parse("nominal_drive.yaml", "  - name: " + bad + "\n"); });
    EXPECT_THAT(e, HasSubstr("sweep.yaml:5:")) << bad;
    EXPECT_THAT(e, HasSubstr("cannot name a folder")) << bad;
  }
  EXPECT_NO_THROW(parse("nominal_drive.yaml", "  - name: 44in\n  - name: tail_wind-10.mph\n"));
}

TEST(SweepFile, BadSweepKeysAreErrors) {
  EXPECT_THAT(errorOf([] { parse("nominal_drive.yaml", "  - name: a\n    thesis: {carry_m: 3}\n"); }),
              HasSubstr("sweep.yaml:6: key 'variants.thesis.carry_m': not a compared key"));
  EXPECT_THAT(errorOf([] { parse("nominal_drive.yaml", "  - name: a\n    thesis: {carry_yd: far}\n"); }),
              HasSubstr("expected a number"));
  EXPECT_THAT(errorOf([] { parse("nominal_drive.yaml", "  - name: a\n    sett: {}\n"); }),
              HasSubstr("sweep.yaml:6: unknown key 'variants.sett'"));
  EXPECT_THAT(errorOf([] { parse("missing.yaml", "  - name: a\n"); }), HasSubstr("sweep.yaml:3: key 'base'"));
  EXPECT_THAT(errorOf([] { parse("nominal_launch.yaml", "  - name: a\n"); }),
              HasSubstr("not task flight"));
  EXPECT_THAT(errorOf([] { parse("nominal_drive.yaml", ""); }), HasSubstr("key 'variants'"));
}

TEST(SweepFile, ExperimentFilesParseAndEveryVariantIsAValidScenario) {
  for (const char* file : {"club_length.yaml", "tee_length.yaml", "wind.yaml"}) {
    const SweepScenario s = loadSweepFile(kScenarios + "/experiments/" + file);
    ASSERT_EQ(s.variants.size(), 3u) << file;
    for (std::size_t i = 0; i < s.variants.size(); ++i) {
      const Scenario v = variantScenario(s, i);
      EXPECT_EQ(v.task, "optimize") << file << " " << s.variants[i].name;
      EXPECT_FALSE(s.variants[i].thesis.empty()) << file;
    }
  }
  const SweepScenario wind = loadSweepFile(kScenarios + "/experiments/wind.yaml");
  EXPECT_NEAR(variantScenario(wind, 1).drive.flight.wind.velocity_mps_InG.x, -units::mphToMps(10.0), 1e-9);
  EXPECT_NEAR(variantScenario(wind, 2).drive.flight.wind.velocity_mps_InG.x, units::mphToMps(10.0), 1e-9);
  // The thesis's drivers for the noise study: flexible A1 and A2, one inch apart (Table 4.2).
  const SweepScenario drivers = loadSweepFile(kScenarios + "/experiments/driver_optimum.yaml");
  ASSERT_EQ(drivers.variants.size(), 2u);
  const Scenario a1 = variantScenario(drivers, 0), a2 = variantScenario(drivers, 1);
  EXPECT_EQ(a1.task, "optimize");
  EXPECT_EQ(a1.drive.club_model, "flexible");
  EXPECT_EQ(a2.drive.club_model, "flexible");
  EXPECT_NEAR(a1.drive.club.length_m - a2.drive.club.length_m, units::inToM(1.0), 1e-9);
  const SweepScenario tee = loadSweepFile(kScenarios + "/experiments/tee_length.yaml");
  EXPECT_NEAR(variantScenario(tee, 0).drive.tee.length_m, units::inToM(2.0), 1e-12);
  EXPECT_NEAR(variantScenario(tee, 0).drive.club.length_m, units::inToM(46.0), 1e-12);
}

}  // namespace
}  // namespace golfdrive::scenarios
