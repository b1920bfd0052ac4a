// Values that were silently wrong or wrongly refused: a level launch with
// backspin, the spin and wind limits as a whole, degenerate statistics,
// launch-monitor cells in a Windows code page or absurdly large.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../common/input_error_of.h"
#include "ballflight/ballflight.h"
#include "core/units.h"
#include "optim/optim.h"
#include "scenarios/config/flight_config.h"
#include "scenarios/config/yaml_reader.h"
#include "scenarios/io/shot_csv.h"

namespace golfdrive {
namespace {

using testing_util::inputErrorOf;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

double carryYd(double launch_deg, double backspin_rpm) {
  const ballflight::FlightParams p;
  const LaunchConditions l = scenarios::launchFromGolfUnits(150, launch_deg, 0, backspin_rpm, 0);
  const auto r = ballflight::fly(p, ballflight::standAloneStart(l, p.ball));
  EXPECT_TRUE(r.landed);
  return units::mToYd(r.carry_m);
}

// 150 mph with 3000 rpm: lift exceeds the ball's weight, so a level launch
// climbs and carries nearly as far as a 0.1 deg one (148.9 yd); it was 0 yd because
// "already landed" looked at the vertical speed alone.
TEST(HostileValues, ALevelLaunchWithBackspinFlies) {
  const double level = carryYd(0.0, 3000), slightly_up = carryYd(0.1, 3000);
  EXPECT_GT(level, 100.0);
  // Carry rises by about 27 yd per degree at this low launch, so 0.1 deg
  // more is about 3 yd more: the level launch joins the curve continuously.
  EXPECT_LT(level, slightly_up);
  EXPECT_GT(level, slightly_up - 5.0);
  // Without spin there is no lift: a level launch from the ground is down.
  EXPECT_DOUBLE_EQ(carryYd(0.0, 0.0), 0.0);
}

TEST(HostileValues, TotalSpinIsRangeCheckedAsAWhole) {
  const std::string e = inputErrorOf([] { scenarios::launchFromGolfUnits(150, 12, 0, 12000, 12000); });
  EXPECT_TRUE(has(e, "backspin_rpm and sidespin_rpm") && has(e, "16970")) << e;
}

TEST(HostileValues, WindSpeedIsRangeCheckedAsAWhole) {
  const auto root = scenarios::YamlMap::loadString("weather:\n  wind_mps: [40, 40, 0]\n", "w.yaml");
  const std::string e = inputErrorOf([&] { scenarios::readFlightParams(root); });
  EXPECT_TRUE(has(e, "w.yaml:2: key 'weather.wind_mps'") && has(e, "56.5685")) << e;
}

// The mean of 30 equal values can miss them by an ulp; r of that rounding
// noise against anything is some number in [-1, 1] and read "significant".
TEST(HostileValues, ConstantSamplesCorrelateWithNothing) {
  std::vector<double> constant(30, 0.1), x(30), y(30);
  for (int i = 0; i < 30; ++i) x[i] = i, y[i] = std::sin(i);
  EXPECT_EQ(optim::correlation(constant, x), 0.0);
  EXPECT_EQ(optim::correlation(x, constant), 0.0);
  // Values near the largest double: r is scale-free, the sums must not overflow.
  std::vector<double> huge(30);
  for (int i = 0; i < 30; ++i) huge[i] = (i % 2 ? 1e308 : -1e308) * (1.0 - 0.01 * i);
  const double r = optim::correlation(huge, y);
  EXPECT_TRUE(std::isfinite(r));
  std::vector<double> small(huge);
  for (double& v : small) v *= 1e-300;  // the same sample in other units
  EXPECT_NEAR(r, optim::correlation(small, y), 1e-12);
  EXPECT_NE(r, 0.0);
}

TEST(HostileValues, PairedDifferencesWithoutSpreadAreNoEvidence) {
  const std::vector<double> a(30, 2.0), b(30, 1.0);
  EXPECT_EQ(optim::pairedZ(a, b), 0.0);  // was +infinity: "significant"
}

scenarios::CsvTable table(const std::string& rows) {
  return scenarios::parseCsv(
      "ball_speed_mph,launch_angle_deg,launch_direction_deg,backspin_rpm,sidespin_rpm,carry_yd\n" + rows,
      "shots.csv");
}

TEST(HostileCsv, AWindowsCodePageExportNamesItsRow) {
  const std::string e = inputErrorOf([] { table("150,12,0,2500,0,250\n150,12,0,2500,0,250 caf\xe9\n"); });
  EXPECT_TRUE(has(e, "shots.csv:3:") && has(e, "not UTF-8") && has(e, "Latin-1")) << e;
}

TEST(HostileCsv, AnOutcomeOutOfAnyGolfRangeNamesRowAndColumn) {
  const std::string e = inputErrorOf([] { scenarios::readMeasuredShots(table("150,12,0,2500,0,1e308\n")); });
  EXPECT_TRUE(has(e, "shots.csv:2:") && has(e, "carry_yd") && has(e, "1e+308")) << e;
}

TEST(HostileCsv, AHugeCellIsEchoedShortened) {
  const std::string cell(1 << 20, '7');
  const std::string e = inputErrorOf([&] { scenarios::readMeasuredShots(table("150,12,0,2500,0," + cell + "x\n")); });
  EXPECT_LT(e.size(), 400u);
  EXPECT_TRUE(has(e, "shots.csv:2:")) << e.substr(0, 300);
}

}  // namespace
}  // namespace golfdrive

#include "scenarios/diagnose/diagnose.h"

namespace golfdrive {
namespace {

// A diagnosis of a large export runs for minutes: it reports each
// cross-validated model as it finishes (the command prints a line every
// 2 s from these calls), the last call of a round with done == total.
TEST(HostileDiagnose, ReportsProgressModelByModel) {
  std::string csv = "ball_speed_mph,launch_angle_deg,launch_direction_deg,backspin_rpm,sidespin_rpm,carry_yd\n";
  for (int i = 0; i < 40; ++i)
    csv += std::to_string(140 + i) + "," + std::to_string(10 + i % 5) + ",0," + std::to_string(2200 + 20 * i) +
           ",0," + std::to_string(230 + 2 * i) + "\n";
  scenarios::DiagnoseOptions options;
  int calls = 0, last_done = 0, last_total = 0;
  options.progress = [&](int done, int total) {
    ++calls;
    EXPECT_EQ(done, last_done % std::max(last_total, 1) + 1);  // counts up within each round
    last_done = done;
    last_total = total;
  };
  const auto report = scenarios::diagnose(scenarios::parseCsv(csv, "shots.csv"), options);
  EXPECT_EQ(std::size_t(calls), report.candidates.size() + report.second_round.size());
  EXPECT_EQ(last_done, last_total);
}

}  // namespace
}  // namespace golfdrive
