// The drive's plots from a real (short) swing and a real flight: every
// plot is written and shows something; absent columns skip their plot.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/input_error.h"
#include "core/units.h"
#include "golfer/golfer.h"
#include "scenarios/drive/drive.h"
#include "scenarios/io/drive_plots.h"
#include "shaft/shaft.h"
#include "../common/png_read.h"

namespace golfdrive::scenarios {
namespace {

namespace fs = std::filesystem;

const golfer::SwingResult& swing() {
  static const golfer::SwingResult r = [] {
    const auto club = shaft::makeClubModel("rigid", {});
    const golfer::GolferParams params;
    const golfer::AddressPose pose = golfer::solveAddress(params, *club, golfer::AddressOptions{});
    golfer::SwingSettings s;
    s.duration_s = 0.3;  // the start of the backswing is enough to draw
    golfer::SwingResult swing = golfer::simulateSwing(params, *club, pose, golfer::ActivationSchedule{}, s);
    swingTableInGolfUnits(swing);  // the table a drive's plots are drawn from
    return swing;
  }();
  return r;
}

std::vector<ballflight::TrajectorySample> flight() {
  ballflight::FlightParams p;
  p.integrator.sample_interval_s = 0.05;
  LaunchConditions launch;
  launch.ball_speed_mps = units::mphToMps(150);
  launch.launch_angle_rad = units::degToRad(11);
  launch.backspin_radps = units::rpmToRadps(2800);
  launch.sidespin_radps = units::rpmToRadps(400);
  return ballflight::fly(p, ballflight::standAloneStart(launch, p.ball)).trajectory;
}

std::string scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("golfdrive_plots_test_" + name);
  fs::remove_all(dir);
  return dir.string();
}

bool listed(const std::vector<std::string>& v, const std::string& file) {
  return std::any_of(v.begin(), v.end(), [&](const std::string& s) { return s.find(file) != std::string::npos; });
}

TEST(DrivePlots, WritesEveryPlotAndEachShowsData) {
  const std::string dir = scratch("all");
  const DrivePlotFiles f = writeDrivePlots(dir, swing().columns, swing().rows, flight(), 0.25);
  for (const char* name : {"joint_angles_trunk.png", "joint_angles_lead_arm.png", "joint_angles_trail_arm.png",
                           "pelvis_shift.png", "clubhead_speed.png", "ball_trajectory_side.png",
                           "ball_trajectory_top.png"}) {
    ASSERT_TRUE(listed(f.written, name)) << name;
    const RgbImage im = readPngForTest(dir + "/" + name);
    // Axes, labels and at least one curve: far from a uniform image.
    EXPECT_GT(luminanceVariance(im), 100.0) << name;
  }
  // The rigid club has no shaft deflection columns: those plots are skipped, saying why.
  EXPECT_TRUE(listed(f.skipped, "shaft_deflection.png"));
  EXPECT_TRUE(listed(f.skipped, "shaft_twist.png"));
  EXPECT_FALSE(fs::exists(dir + "/shaft_deflection.png"));
}

TEST(DrivePlots, ShaftColumnsWhenPresentAndMissingColumnsSkipped) {
  // Add shaft columns (a 5 mm, 2 mm, 0.5 deg bend) and drop clubhead speed.
  std::vector<std::string> cols = swing().columns;
  std::vector<std::vector<double>> rows = swing().rows;
  const auto speed = std::find(cols.begin(), cols.end(), "clubhead_speed_mph") - cols.begin();
  ASSERT_LT(size_t(speed), cols.size());
  cols.erase(cols.begin() + speed);
  for (auto& r : rows) r.erase(r.begin() + speed);
  cols.insert(cols.end(), {"shaft_lead_mm", "shaft_toe_down_mm", "shaft_twist_deg"});
  for (auto& r : rows) r.insert(r.end(), {5.0 * r[0], 2.0 * r[0], 0.5 * r[0]});
  const std::string dir = scratch("shaft");
  const DrivePlotFiles f = writeDrivePlots(dir, cols, rows, {});
  EXPECT_TRUE(listed(f.written, "shaft_deflection.png"));
  EXPECT_TRUE(listed(f.written, "shaft_twist.png"));
  EXPECT_TRUE(listed(f.skipped, "clubhead_speed.png"));
  EXPECT_TRUE(listed(f.skipped, "ball_trajectory_side.png"));  // no flight
  // No time column: no swing plot at all, each listed.
  const DrivePlotFiles none = writeDrivePlots(scratch("notime"), {"x_m"}, {{1.0}}, flight());
  EXPECT_TRUE(listed(none.skipped, "joint_angles_trunk.png"));
  EXPECT_TRUE(listed(none.written, "ball_trajectory_top.png"));
  // A row with the wrong number of values is bad input, named.
  try {
    writeDrivePlots(scratch("bad"), {"time_s", "x_m"}, {{0.0, 1.0}, {0.1}}, {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("row 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace golfdrive::scenarios
