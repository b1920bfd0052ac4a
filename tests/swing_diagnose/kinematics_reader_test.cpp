// The kinematics readers: units, SD columns, events (given, in the file,
// detected), the OpenSim .mot format and its mapping, bad cells, and the
// event normalisation.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/swing_diagnose/swing_diagnose.h"

namespace golfdrive::scenarios {
namespace {

// A synthetic swing: address 0 s, top 0.8 s, impact 1.1 s. Torso rotation
// goes to −90 deg at the top and back to +30 deg at impact; the clubhead
// speed is slowest at the top and peaks at impact.
std::string syntheticCsv(bool degrees, bool with_sd, bool with_events) {
  std::string text = std::string("time_s,torso_rotation_") + (degrees ? "deg" : "rad") +
                     (with_sd ? ",torso_rotation_sd_deg" : "") + ",pelvis_x_m,clubhead_speed_mph" +
                     (with_events ? ",event" : "") + "\n";
  for (int i = 0; i <= 120; ++i) {
    const double t = i * 0.01;
    const double deg = t <= 0.8 ? -90.0 * t / 0.8 : -90.0 + 120.0 * (t - 0.8) / 0.3;
    const double speed_mph = t <= 0.8 ? 20.0 * std::sin(units::kPi * t / 0.8) : 100.0 * std::min(1.0, (t - 0.8) / 0.3);
    char row[200];
    std::snprintf(row, sizeof row, "%.2f,%.9g%s,%.4f,%.6f%s\n", t, degrees ? deg : units::degToRad(deg),
                  with_sd ? ",5" : "", 0.001 * i, i <= 110 ? speed_mph : 100.0 - (i - 110),
                  with_events ? (i == 0 ? ",address" : i == 80 ? ",top" : i == 110 ? ",impact" : ",") : "");
    text += row;
  }
  return text;
}

TEST(KinematicsCsv, DegreesAndRadiansGiveTheSameSiValues) {
  const auto deg = readKinematicsCsv(parseCsv(syntheticCsv(true, false, false), "deg.csv"));
  const auto rad = readKinematicsCsv(parseCsv(syntheticCsv(false, false, false), "rad.csv"));
  ASSERT_NE(deg.channel("torso_rotation"), nullptr);
  ASSERT_NE(deg.channel("pelvis_x"), nullptr);
  EXPECT_TRUE(deg.channel("pelvis_x")->is_length);
  const auto& a = deg.channel("torso_rotation")->value;
  const auto& b = rad.channel("torso_rotation")->value;
  ASSERT_EQ(a.size(), 121u);
  EXPECT_NEAR(a[80], units::degToRad(-90.0), 1e-12);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-8);
  // Clubhead speed in mph is read as m/s: 100 mph = 44.704 m/s.
  EXPECT_NEAR(deg.clubhead_speed_mps[110], 44.704, 1e-9);
  EXPECT_TRUE(deg.channel("torso_rotation")->sd.empty());
}

TEST(KinematicsCsv, SdColumnsAreReadInSi) {
  const auto k = readKinematicsCsv(parseCsv(syntheticCsv(true, true, false), "sd.csv"));
  const auto& sd = k.channel("torso_rotation")->sd;
  ASSERT_EQ(sd.size(), k.time_s.size());
  EXPECT_NEAR(sd[40], units::degToRad(5.0), 1e-12);
}

// A lumbar model's table: torso_rotation is the torso on the lumbar
// segment; read as the trunk on the pelvis it adds lumbar_rotation_rad.
// Without a torso column the lumbar column is listed as not read.
TEST(KinematicsCsv, ALumbarModelsTorsoIsReadAsTheTrunkOnThePelvis) {
  std::string csv = "time_s,torso_rotation_rad,lumbar_rotation_rad,x_factor_rad\n";
  for (int i = 0; i < 12; ++i)
    csv += std::to_string(0.1 * i) + "," + std::to_string(-0.05 * i) + "," + std::to_string(-0.01 * i) + "," +
           std::to_string(-0.07 * i) + "\n";
  const auto k = readKinematicsCsv(parseCsv(csv, "lumbar.csv"));
  EXPECT_NEAR(k.channel("torso_rotation")->value[10], -0.6, 1e-12);
  EXPECT_NEAR(k.channel("x_factor")->value[10], -0.7, 1e-12);   // untouched
  EXPECT_EQ(k.channel("lumbar_rotation"), nullptr);
  EXPECT_TRUE(k.ignored_columns.empty());
  std::string alone = "time_s,lumbar_rotation_rad,x_factor_rad\n";
  for (int i = 0; i < 12; ++i) alone += std::to_string(0.1 * i) + ",0.1,-0.2\n";
  const auto a = readKinematicsCsv(parseCsv(alone, "alone.csv"));
  ASSERT_EQ(a.ignored_columns.size(), 1u);
  EXPECT_EQ(a.ignored_columns[0], "lumbar_rotation_rad");
  // An empty lumbar cell where the torso has a value: the sum is unknown.
  std::string gap = "time_s,torso_rotation_rad,lumbar_rotation_rad\n";
  for (int i = 0; i < 12; ++i) gap += std::to_string(0.1 * i) + ",-0.1," + (i == 3 ? "" : "-0.01") + "\n";
  try {
    readKinematicsCsv(parseCsv(gap, "gap.csv"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gap.csv:5: column 'lumbar_rotation_rad'"), std::string::npos) << e.what();
  }
}

TEST(KinematicsCsv, EventsFromTheFileTheCommandLineOrTheClubheadSpeed) {
  const auto with = readKinematicsCsv(parseCsv(syntheticCsv(true, false, true), "ev.csv"));
  const SwingEventTimes file = swingEvents(with, std::nullopt);
  EXPECT_EQ(file.how, "event column");
  EXPECT_DOUBLE_EQ(file.top_s, 0.8);
  EXPECT_DOUBLE_EQ(file.impact_s, 1.1);
  const SwingEventTimes given = swingEvents(with, std::array<double, 3>{0.05, 0.7, 1.0});
  EXPECT_EQ(given.how, "given");
  EXPECT_DOUBLE_EQ(given.top_s, 0.7);
  // Detected from the speed alone: the peak (1.10 s) and the slowest point
  // in the 0.6 s before it (the top, 0.80 s, where the speed is 0).
  const auto without = readKinematicsCsv(parseCsv(syntheticCsv(true, false, false), "speed.csv"));
  const SwingEventTimes speed = swingEvents(without, std::nullopt);
  EXPECT_EQ(speed.how, "clubhead speed");
  EXPECT_NEAR(speed.top_s, 0.8, 1e-9);
  EXPECT_NEAR(speed.impact_s, 1.1, 1e-9);
  EXPECT_DOUBLE_EQ(speed.address_s, 0.0);
  // Out of order: named.
  try {
    swingEvents(with, std::array<double, 3>{0.0, 1.0, 0.9});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("in this order"), std::string::npos) << e.what();
  }
}

TEST(KinematicsCsv, NoEventsAndNoClubIsAnErrorThatSaysWhatToGive) {
  const auto k = readKinematicsCsv(parseCsv("time_s,torso_rotation_deg\n" + [] {
    std::string s;
    for (int i = 0; i < 20; ++i) s += std::to_string(0.01 * i) + "," + std::to_string(-i) + "\n";
    return s;
  }(), "bare.csv"));
  try {
    swingEvents(k, std::nullopt);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--events"), std::string::npos) << e.what();
  }
}

// Each bad input names the file, the line, the column and what is expected.
void expectError(const std::string& text, const std::string& what) {
  try {
    readKinematicsCsv(parseCsv(text, "bad.csv"));
    FAIL() << "accepted: " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(KinematicsCsv, BadCellsNameFileLineColumnAndRange) {
  std::string good = syntheticCsv(true, false, false);
  // Line 6 (the 5th sample): 900 deg is beyond one turn.
  std::string out_of_range = good;
  std::size_t at = 0;
  for (int l = 0; l < 5; ++l) at = out_of_range.find('\n', at) + 1;
  const std::size_t comma = out_of_range.find(',', at);
  out_of_range.replace(comma + 1, out_of_range.find(',', comma + 1) - comma - 1, "900");
  expectError(out_of_range, "bad.csv:6: column 'torso_rotation_deg': 900 is outside [-360, 360] deg");
  std::string text_cell = good;
  text_cell.replace(comma + 1, text_cell.find(',', comma + 1) - comma - 1, "abc");
  expectError(text_cell, "bad.csv:6");
  expectError("time_s,torso_rotation_deg\n0,1\n0,2\n0.1,3\n0.2,4\n0.3,5\n0.4,6\n0.5,7\n0.6,8\n0.7,9\n0.8,10\n",
              "bad.csv:3: column 'time_s'");
  std::string twice = "time_s,torso_rotation_deg,torso_rotation_rad\n";
  for (int i = 0; i < 10; ++i) twice += std::to_string(0.1 * i) + ",1,0.0175\n";
  expectError(twice, "given twice");
  expectError("time_s,torso_rotation_sd_deg\n0,1\n0.1,1\n0.2,1\n0.3,1\n0.4,1\n0.5,1\n0.6,1\n0.7,1\n0.8,1\n0.9,1\n",
              "without its values column");
  expectError("time_s,nothing_deg\n0,1\n0.1,1\n0.2,1\n0.3,1\n0.4,1\n0.5,1\n0.6,1\n0.7,1\n0.8,1\n0.9,1\n",
              "no kinematic column");
  std::string negative_sd = syntheticCsv(true, true, false);
  const std::size_t sd_at = negative_sd.find(",5,");
  negative_sd.replace(sd_at, 3, ",-5,");
  expectError(negative_sd, "column 'torso_rotation_sd_deg': -5 is outside [0, 180] deg");
}

std::string motText(bool degrees) {
  std::string t = "golf swing\nversion=1\nnRows=30\nnColumns=5\ninDegrees=" + std::string(degrees ? "yes" : "no") +
                  "\nendheader\ntime\tpelvis_rotation\tarm_flex_l\tpelvis_tx\tknee_angle_r\n";
  for (int i = 0; i < 30; ++i) {
    const double a = degrees ? 10.0 : units::degToRad(10.0);
    char row[160];
    std::snprintf(row, sizeof row, "%.3f\t%.9g\t%.9g\t%.4f\t%.3f\n", 0.01 * i, a * i / 29.0, 2 * a, 0.002 * i, 5.0);
    t += row;
  }
  return t;
}

TEST(KinematicsMot, HeaderDegreesAndTheMappingToOurJoints) {
  for (bool degrees : {true, false}) {
    const auto k = parseKinematicsMot(motText(degrees), "swing.mot");
    EXPECT_EQ(k.format, "mot");
    ASSERT_NE(k.channel("pelvis_rotation"), nullptr);
    EXPECT_NEAR(k.channel("pelvis_rotation")->value.back(), units::degToRad(10.0), 1e-9);
    // OpenSim's arm_flex is + in flexion; ours is + in extension.
    ASSERT_NE(k.channel("lead_shoulder_flex_ext"), nullptr);
    EXPECT_NEAR(k.channel("lead_shoulder_flex_ext")->value[3], -units::degToRad(20.0), 1e-9);
    // Translations are metres whatever inDegrees says.
    EXPECT_NEAR(k.channel("pelvis_x")->value[10], 0.02, 1e-12);
    ASSERT_EQ(k.ignored_columns.size(), 1u);
    EXPECT_EQ(k.ignored_columns[0], "knee_angle_r");
  }
}

TEST(KinematicsMot, BadFilesAreNamed) {
  auto expectMot = [](const std::string& text, const std::string& what) {
    try {
      parseKinematicsMot(text, "bad.mot");
      FAIL() << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expectMot("version=1\ntime\tpelvis_rotation\n0\t1\n", "no 'endheader'");
  std::string bad = motText(true);
  bad.replace(bad.find("\n0.050\t") + 7, 3, "x.y");
  expectMot(bad, "bad.mot:13: column 'pelvis_rotation'");
  expectMot("inDegrees=maybe\nendheader\ntime\tpelvis_rotation\n", "inDegrees='maybe'");
  expectMot("endheader\nframe\tpelvis_rotation\n1\t2\n", "no 'time' column");
}

TEST(Normalisation, EventsLandOnTheirPercentagesAndLinesStayLines) {
  const SwingEventTimes e{0.1, 0.9, 1.2, "given"};
  EXPECT_DOUBLE_EQ(timeAtPercent(e, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(timeAtPercent(e, kTopPercent), 0.9);
  EXPECT_DOUBLE_EQ(timeAtPercent(e, 100.0), 1.2);
  EXPECT_NEAR(timeAtPercent(e, kTopPercent / 2), 0.5, 1e-12);
  const auto k = readKinematicsCsv(parseCsv(syntheticCsv(true, true, false), "n.csv"));
  const NormalisedSwing n = normaliseSwing(k, SwingEventTimes{0.0, 0.8, 1.1, "given"});
  ASSERT_EQ(n.percent.size(), std::size_t(kSwingGridPoints));
  const auto& v = n.channel("torso_rotation")->value;
  // Piecewise-linear data, piecewise-linear warp: exact at every grid point.
  EXPECT_NEAR(v[75], units::degToRad(-90.0), 1e-9);
  EXPECT_NEAR(v[100], units::degToRad(30.0), 1e-9);
  EXPECT_NEAR(v[30], units::degToRad(-90.0 * 30.0 / 75.0), 1e-9);
  EXPECT_NEAR(n.channel("torso_rotation")->sd[50], units::degToRad(5.0), 1e-12);
  EXPECT_NEAR(n.impact_clubhead_speed_mps, 44.704, 1e-9);
}

}  // namespace
}  // namespace golfdrive::scenarios
