// golfdrive swing: solve the address pose, simulate the swing from it under
// an activation schedule, and write the swing time series (CSV) and a
// summary (JSON) to a directory.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/input_error.h"
#include "core/units.h"
#include "core/version.h"
#include "scenarios/cli/commands.h"
#include "scenarios/tasks/simulate_task.h"
#include "scenarios/config/golfer_config.h"
#include "scenarios/drive/drive.h"
#include "scenarios/io/results_io.h"

namespace golfdrive::cli {
namespace {

struct SwingOptions {
  std::string golfer_file, schedule_file, out_dir;
  double tee_length_in = units::mToIn(scenarios::TeeSetup{}.length_m);
};

std::string fileHash(const std::string& path) {
  if (path.empty()) return "";
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return sha256Hex(ss.str());
}

nlohmann::json poseJson(const golfer::AddressPose& p) {
  nlohmann::json j;
  for (int c = 0; c < golfer::kNumCoords; ++c) {
    const auto& info = golfer::jointTable()[c];
    j[std::string(info.name) + "_" + info.unit] = p.q[c];
  }
  j["pelvis_height_fraction"] = p.pelvis_height_fraction;
  const auto mm = [](const Vec3& v) {
    return nlohmann::json::array({units::mToMm(v.x), units::mToMm(v.y), units::mToMm(v.z)});
  };
  j["lead_shoulder_offset_mm"] = mm(p.lead_shoulder_offset_InTorso_m);
  j["trail_shoulder_offset_mm"] = mm(p.trail_shoulder_offset_InTorso_m);
  j["face_centre_mm"] = mm(p.p_GFaceCentre_m);
  j["ball_centre_mm"] = mm(p.p_GBallCentre_m);
  j["lie_deg"] = units::radToDeg(p.lie_rad);
  j["shaft_lean_deg"] = units::radToDeg(p.shaft_lean_rad);
  j["cost"] = p.cost;
  j["closure_error_m"] = p.closure_error_m;
  j["iterations"] = p.iterations;
  j["solve_time_s"] = p.solve_time_s;
  j["status"] = p.status;
  return j;
}

void runSwing(const SwingOptions& o) {
  scenarios::GolferConfig cfg =
      o.golfer_file.empty() ? scenarios::GolferConfig{} : scenarios::loadGolferFile(o.golfer_file);
  cfg.address.tee_height_m = scenarios::TeeSetup{units::inToM(o.tee_length_in)}.ballBottomHeight_m();
  const golfer::ActivationSchedule schedule = o.schedule_file.empty()
                                                  ? golfer::ActivationSchedule{}
                                                  : scenarios::loadScheduleFile(o.schedule_file);
  const auto club = shaft::makeClubModel(cfg.club_model, cfg.club);
  const golfer::AddressPose pose = golfer::solveAddress(cfg.golfer, *club, cfg.address);
  if (!pose.converged)
    throw InputError("the address pose did not converge (" + pose.status +
                     "); check the club length, tee height and golfer size");
  golfer::SwingResult r = golfer::simulateSwing(cfg.golfer, *club, pose, schedule, cfg.swing);
  scenarios::swingTableInGolfUnits(r);

  scenarios::createOutputDirectory(o.out_dir);
  scenarios::writeFileAtomically(o.out_dir + "/swing.csv", scenarios::swingCsv(r));
  nlohmann::json j;
  j["golfdrive_version"] = versionString();
  j["golfer_file"] = {{"file", o.golfer_file}, {"sha256", fileHash(o.golfer_file)}};
  j["schedule_file"] = {{"file", o.schedule_file}, {"sha256", fileHash(o.schedule_file)}};
  j["seed"] = 0;
  j["swing_integrator"] = {{"method", cfg.swing.integrator}, {"accuracy", cfg.swing.accuracy},
                           {"loop_tolerance_m", cfg.swing.constraint_tolerance}};
  j["tee_length_in"] = o.tee_length_in;
  j["address"] = poseJson(pose);
  nlohmann::json s;
  s["ball_plane_crossing_found"] = r.crossing.found;
  s["ball_plane_crossing_time_s"] = r.crossing.time_s;
  s["clubhead_speed_at_ball_plane_mph"] = units::mpsToMph(r.crossing.speed_mps);
  s["face_height_from_address_mm"] = units::mToMm(r.crossing.dy_m);
  s["face_offset_toward_ball_mm"] = units::mToMm(r.crossing.dz_m);
  s["top_of_backswing_s"] = r.top_of_backswing_s;
  s["peak_clubhead_speed_mph"] = units::mpsToMph(r.peak_clubhead_speed_mps);
  s["pelvis_shift_top_to_crossing_mm"] =
      units::mToMm(r.pelvis_x_at_crossing_m - r.pelvis_x_at_top_m);
  s["max_loop_error_m"] = r.max_loop_error_m;
  s["power_balance_relative_error"] = r.powerBalanceError();
  s["active_work_J"] = r.active_work_J;
  s["passive_work_J"] = r.passive_work_J;
  s["integrator_steps"] = r.steps;
  s["wall_s"] = r.wall_s;
  j["swing"] = s;
  scenarios::writeFileAtomically(o.out_dir + "/swing.json", scenarios::jsonText(j, 2) + "\n");
  std::printf(
      "golfdrive swing: address %s in %d iterations (%.3f s); swing %d steps in %.3f s\n"
      "  top of backswing %.3f s; clubhead at the ball plane %.3f s, %.1f mph, %.0f mm %s, "
      "%.0f mm %s the ball\n  peak %.1f mph; pelvis shift top->ball %.0f mm; wrote %s/swing.csv\n",
      pose.status.c_str(), pose.iterations, pose.solve_time_s, r.steps, r.wall_s,
      r.top_of_backswing_s, r.crossing.time_s, units::mpsToMph(r.crossing.speed_mps),
      std::abs(units::mToMm(r.crossing.dy_m)), r.crossing.dy_m >= 0 ? "high" : "low",
      std::abs(units::mToMm(r.crossing.dz_m)), r.crossing.dz_m <= 0 ? "inside" : "outside",
      units::mpsToMph(r.peak_clubhead_speed_mps),
      units::mToMm(r.pelvis_x_at_crossing_m - r.pelvis_x_at_top_m), o.out_dir.c_str());
}

void addSwingCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SwingOptions>();
  auto* cmd = app.add_subcommand("swing", "solve the address pose and simulate a swing");
  cmd->add_option("--golfer", o->golfer_file, "golfer YAML (scenarios/golfers/)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--schedule", o->schedule_file, "activation schedule YAML (scenarios/schedules/)")
      ->check(CLI::ExistingFile);
  const scenarios::Range tee = scenarios::inchesRange(scenarios::kMinTeeLength_m, scenarios::kMaxTeeLength_m);
  cmd->add_option("--tee-length-in", o->tee_length_in,
                  "the tee's length, 0.5 in of it in the ground (in; default 4)")
      ->check(CLI::Range(tee.min, tee.max));
  cmd->add_option("--out", o->out_dir, "output directory (swing.csv, swing.json)")->required();
  cmd->callback([o, &exit_code] {
    runSwing(*o);
    exit_code = 0;
  });
}

}  // namespace

GOLFDRIVE_REGISTER_COMMAND(20, addSwingCommand);

}  // namespace golfdrive::cli
