// golfdrive window [SCENARIO.yaml]: where the scenario's swing carries the
// face centre through the ball window (thesis Sec. 3.5.3), and the tee
// offsets (tee.ball_x_offset_mm / ball_z_offset_mm) that put the ball
// there for a centre-face strike. The way to tee a ball up for a schedule
// found without one.
#include <cstdio>

#include "core/input_error.h"
#include "core/units.h"
#include "scenarios/cli/commands.h"
#include "scenarios/drive/drive.h"
#include "scenarios/config/scenario.h"

namespace golfdrive::cli {
namespace {

void printWindow(const std::string& path) {
  const scenarios::Scenario s = scenarios::requireTask(
      path.empty() ? scenarios::embeddedDefaultScenario() : scenarios::loadScenarioFile(path), "simulate");
  const scenarios::DriveAtAddress rig = scenarios::prepareDrive(s.drive);
  const auto points = scenarios::findWindowPoints(s.drive, rig);
  std::printf("golfdrive window: %s: %zu pass(es) of the face centre through the ball window\n",
              s.source_name.c_str(), points.size());
  for (const auto& w : points)
    std::printf("  t = %.4f s, clubhead %.1f mph, face centre (%.1f, %.1f, %.1f) mm: tee with "
                "ball_x_offset_mm: %.1f, ball_z_offset_mm: %.1f (ball %.1f mm off its tee height)\n",
                w.time_s, units::mpsToMph(norm(w.v_GFaceCentre_mps)),
                units::mToMm(w.p_GFaceCentre_m.x), units::mToMm(w.p_GFaceCentre_m.y),
                units::mToMm(w.p_GFaceCentre_m.z), units::mToMm(w.ball_x_offset_m),
                units::mToMm(w.ball_z_offset_m), units::mToMm(w.ball_height_error_m));
}

void addWindowCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "window", "where a simulate scenario's swing passes the ball window, and the tee offsets to put the ball there");
  auto path = std::make_shared<std::string>();
  cmd->add_option("scenario", *path, "simulate scenario (default: the embedded nominal drive)")
      ->check(CLI::ExistingFile);
  cmd->callback([path, &exit_code] {
    printWindow(*path);
    exit_code = 0;
  });
}

}  // namespace

GOLFDRIVE_REGISTER_COMMAND(15, addWindowCommand);

}  // namespace golfdrive::cli
