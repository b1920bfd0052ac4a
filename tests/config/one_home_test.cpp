// Each quantity a scenario gives is read, checked and converted in one
// place: the tee (a whole tee's length; the golfer's address and the
// optimiser's tee variable get the ball's height from it), the club length
// (the shaft module's limits, read back exactly in inches), and the ball
// (one struct, one reader for the flight's and the clubhead file's
// sections).
#include <gmock/gmock.h>
#include <cmath>
#include <gtest/gtest.h>

#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/config/ball_config.h"
#include "scenarios/config/club_config.h"
#include "scenarios/config/golfer_config.h"
#include "scenarios/config/scenario.h"
#include "shaft/shaft.h"
#include "../common/cli_test_util.h"
#include "../common/input_error_of.h"

namespace golfdrive::scenarios {
namespace {

using ::testing::HasSubstr;

const std::string kNominal =
    golfdrive::testing_util::readText(std::string(GOLFDRIVE_SOURCE_DIR) + "/scenarios/nominal_drive.yaml");

// The nominal scenario with its tee section's "length_in: 4" replaced.
std::string withTee(const std::string& tee_line) {
  std::string text = kNominal;
  const std::string old = "tee:\n  length_in: 4\n";
  text.replace(text.find(old), old.size(), "tee:\n  " + tee_line + "\n");
  return text;
}

std::string errorOf(const std::function<void()>& f) { return testing_util::inputErrorOf(f); }

TEST(OneHome, TeeLengthIsTheOnlyTeeKeyAndConvertsOnce) {
  const Scenario s = parseScenario(withTee("length_in: 3"), "t.yaml");
  EXPECT_EQ(s.drive.tee.length_m, units::inToM(3.0));
  EXPECT_NEAR(s.drive.tee.ballBottomHeight_m(), units::inToM(2.5), 1e-15);  // 0.5 in in the ground
  EXPECT_EQ(TeeSetup::lengthForBallBottomHeight_m(s.drive.tee.ballBottomHeight_m()), s.drive.tee.length_m);
  // The range's ends read back exactly in inches and are inside.
  EXPECT_NO_THROW(parseScenario(withTee("length_in: 4.5"), "t.yaml"));
  EXPECT_NO_THROW(parseScenario(withTee("length_in: 0.6"), "t.yaml"));
  const std::string e = errorOf([] { parseScenario(withTee("length_in: 4.51"), "t.yaml"); });
  EXPECT_THAT(e, HasSubstr("tee.length_in"));
  EXPECT_THAT(e, HasSubstr("[0.6, 4.5]"));
  // A golfer file does not tee the ball: the key that a drive used to
  // overwrite silently is an error naming the key that counts.
  const std::string g = errorOf([] {
    readGolferConfig(YamlMap::loadString("address:\n  tee_height_in: 2\n", "g.yaml"));
  });
  EXPECT_THAT(g, HasSubstr("g.yaml:2"));
  EXPECT_THAT(g, HasSubstr("address.tee_height_in"));
  EXPECT_THAT(g, HasSubstr("tee.length_in"));
}

TEST(OneHome, OptimizedTeeIsGivenAsTeeLengths) {
  const auto read = [](const std::string& section) {
    ScheduleSpaceOptions space;
    const YamlMap root = YamlMap::loadString("optimize:\n" + section, "o.yaml");
    readOptimizeOptions(root.map("optimize"), space);
    return space;
  };
  const ScheduleSpaceOptions defaults = read("  max_evals: 100\n");
  EXPECT_FALSE(defaults.tee_height);
  // The default search: a 1.5-4 in tee, the ball's bottom 1-3.5 in up.
  EXPECT_NEAR(TeeSetup::lengthForBallBottomHeight_m(defaults.tee_height_min_m), units::inToM(1.5), 1e-15);
  EXPECT_NEAR(TeeSetup::lengthForBallBottomHeight_m(defaults.tee_height_max_m), units::inToM(4.0), 1e-15);
  const ScheduleSpaceOptions s =
      read("  optimize_tee_length: true\n  tee_length_min_in: 2\n  tee_length_max_in: 3\n");
  EXPECT_TRUE(s.tee_height);
  EXPECT_EQ(s.tee_height_min_m, TeeSetup{units::inToM(2.0)}.ballBottomHeight_m());
  EXPECT_EQ(s.tee_height_max_m, TeeSetup{units::inToM(3.0)}.ballBottomHeight_m());
  for (const char* old : {"optimize_tee_height: true", "tee_height_min_in: 1", "tee_height_max_in: 3"}) {
    const std::string e = errorOf([&] { read(std::string("  ") + old + "\n"); });
    EXPECT_THAT(e, HasSubstr("o.yaml:2"));
    EXPECT_THAT(e, HasSubstr("tee_length_min_in"));
  }
  EXPECT_THAT(errorOf([&] { read("  tee_length_min_in: 3\n  tee_length_max_in: 2\n"); }),
              HasSubstr("greater than"));
}

TEST(OneHome, ClubLengthLimitsAreTheShaftModulesInEveryReader) {
  // 48 in (the Rules of Golf's cap) is inside every reader and the model,
  // and reads as exactly the module's limit; a hair more is outside.
  const ClubConfig at_cap = readClubConfig(YamlMap::loadString("length_in: 48\nshaft: {length_in: 48}\n", "c.yaml"), ".");
  EXPECT_EQ(at_cap.description.length_m, shaft::kMaxClubLength_m);
  EXPECT_NO_THROW(shaft::makeClubModel("rigid", at_cap.description));
  const GolferConfig g = readGolferConfig(YamlMap::loadString("club:\n  length_in: 48\n", "g.yaml"));
  EXPECT_EQ(g.club.length_m, shaft::kMaxClubLength_m);
  const std::string club_e =
      errorOf([] { readClubConfig(YamlMap::loadString("length_in: 48.001\n", "c.yaml"), "."); });
  const std::string golfer_e =
      errorOf([] { readGolferConfig(YamlMap::loadString("club:\n  length_in: 48.001\n", "g.yaml")); });
  for (const std::string& e : {club_e, golfer_e}) EXPECT_THAT(e, HasSubstr("[30, 48]"));
  shaft::ClubDescription too_long;
  too_long.length_m = std::nextafter(shaft::kMaxClubLength_m, 2.0);
  EXPECT_THAT(errorOf([&] { shaft::makeClubModel("rigid", too_long); }), HasSubstr("length_m"));
}

TEST(OneHome, OneBallReaderForTheFlightAndTheClubheadFile) {
  const std::string section = "ball:\n  mass_g: 45.5\n  diameter_mm: 42.8\n  inertia_gcm2: 80\n";
  const Scenario flight = parseScenario(
      "name: b\ntask: flight\nlaunch: {ball_speed_mph: 150, launch_angle_deg: 12, launch_direction_deg: 0,"
      " backspin_rpm: 2500, sidespin_rpm: 0}\n" + section, "f.yaml");
  const YamlMap root = YamlMap::loadString(section, "h.yaml");
  const Ball direct = readBall(root.map("ball"));
  EXPECT_EQ(flight.flight.ball.mass_kg, direct.mass_kg);
  EXPECT_EQ(flight.flight.ball.diameter_m, direct.diameter_m);
  EXPECT_EQ(flight.flight.ball.inertia_kgm2, direct.inertia_kgm2);
  EXPECT_NEAR(direct.inertia_kgm2, 80e-7, 1e-18);
  // Without an inertia, a solid sphere that follows mass and diameter.
  const Ball solid = readBall(YamlMap::loadString("mass_g: 50\n", "h.yaml"));
  EXPECT_NEAR(solid.inertiaOrSolidSphere_kgm2(), 0.4 * 0.050 * solid.radius_m() * solid.radius_m(), 1e-18);
  // Unknown keys and an impossible mass distribution name their key.
  EXPECT_THAT(errorOf([] { readBall(YamlMap::loadString("mass_gg: 45\n", "h.yaml")); }), HasSubstr("mass_gg"));
  const std::string shell = errorOf([] { readBall(YamlMap::loadString("inertia_gcm2: 200\n", "h.yaml")); });
  EXPECT_THAT(shell, HasSubstr("inertia_gcm2"));
  EXPECT_THAT(shell, HasSubstr("I/(m r²)"));
}

}  // namespace
}  // namespace golfdrive::scenarios
