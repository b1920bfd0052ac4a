#include "swing_generator.h"

#include <random>

#include "core/units.h"

namespace golfdrive::scenarios::testing {

const DriveSetup& nominalSetup() {
  static const DriveSetup setup = embeddedDefaultScenario().drive;
  return setup;
}

GeneratedSwing generateSwing(const golfer::GolferParams& golfer, double angle_noise_deg, double shift_noise_mm,
                             std::uint64_t seed, const std::function<double(double, const std::string&, double)>& edit) {
  DriveSetup setup = nominalSetup();
  setup.golfer = golfer;
  const DriveAtAddress rig = prepareDrive(setup);
  const DriveResult r = simulateDrive(setup, rig);
  GeneratedSwing g;
  g.top_s = r.swing.top_of_backswing_s;
  g.crossing_s = r.swing.crossing.time_s;
  g.clubhead_speed_mph = units::mpsToMph(r.swing.crossing.speed_mps);
  g.struck = r.flown;
  g.carry_yd = units::mToYd(r.flight.carry_m);
  std::vector<std::vector<double>> rows = r.swing.rows;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  for (std::size_t c = 1; c < r.swing.columns.size(); ++c) {
    const std::string& name = r.swing.columns[c];
    const bool angle = name.size() > 4 && name.compare(name.size() - 4, 4, "_rad") == 0;
    const bool shift = name == "pelvis_x_m";
    if (!angle && !shift) continue;
    const std::string stem = name.substr(0, name.size() - (angle ? 4 : 2));
    for (auto& row : rows) {
      double& v = row[c];
      if (edit) v = edit(row[0], stem, v);
      v += angle ? units::degToRad(angle_noise_deg) * unit(rng) : units::mmToM(shift_noise_mm) * unit(rng);
    }
  }
  g.kinematics = kinematicsFromColumns(r.swing.columns, rows, "generated swing");
  return g;
}

}  // namespace golfdrive::scenarios::testing
