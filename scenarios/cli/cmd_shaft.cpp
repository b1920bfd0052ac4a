// golfdrive shaft: what a clubmaker measures on a club file (mass, balance
// point, swingweight, MOI about the butt, analyser cpm) and the shaft's
// frequencies, FE reference against the modal element; the prescribed-grip
// replay; shaft tuning from measured swings (thesis Sec. 4.2, Table 4.3)
// and synthetic measured swings to try it on.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/input_error.h"
#include "core/units.h"
#include "core/version.h"
#include "scenarios/io/results_io.h"
#include "scenarios/tasks/shaft_task.h"
#include "scenarios/cli/commands.h"
#include "scenarios/config/club_config.h"
#include "shaft/shaft.h"

namespace golfdrive::cli {
namespace {

void printInfo(const std::string& path) {
  const scenarios::ClubConfig c = scenarios::loadClubFile(path);
  const shaft::ClubDescription& d = c.description;
  const shaft::ClubProperties p = shaft::clubProperties(d);
  const shaft::FlexibleClub club(d);
  const shaft::BeamModes fe =
      shaft::feModes(club.installedProfile(), club.tipBody(), club.clamp(), 80);
  const shaft::BeamModes modal =
      shaft::modalModes(club.modal(), club.installedProfile(), club.tipBody(), club.clamp());
  std::printf("club            %s (%s)\n", c.name.c_str(), c.model.c_str());
  std::printf("length_in       %.2f\n", units::mToIn(d.length_m));
  std::printf("total_mass_g    %.1f  (head %.1f, shaft %.1f, grip %.1f, butt counterweight %.1f)\n",
              units::kgToG(p.total_mass_kg), units::kgToG(d.head.mass_kg), units::kgToG(p.shaft_mass_kg),
              units::kgToG(d.grip_mass_kg), units::kgToG(d.butt_counterweight_kg));
  std::printf("shaft_installed_in %.2f\n", units::mToIn(p.installed_shaft_length_m));
  std::printf("balance_point_in %.2f  from the butt\n", units::mToIn(p.balance_point_from_butt_m));
  std::printf("swingweight     %s  (%.1f in-oz, %.2f points from A0)\n",
              shaft::swingweightLabel(p.swingweight_points).c_str(), p.swingweight_inoz, p.swingweight_points);
  std::printf("moi_butt_kgm2   %.4f\n", p.moi_about_butt_kgm2);
  std::printf("analyser_cpm    %.1f  (5 in clamp)\n", p.analyser_cpm);
  std::printf("modes at the trail-hand clamp (Hz)   FE      modal\n");
  std::printf("  bending lead 1              %8.2f %8.2f\n", fe.lead_lag_hz[0], modal.lead_lag_hz[0]);
  std::printf("  bending lead 2              %8.2f %8.2f\n", fe.lead_lag_hz[1], modal.lead_lag_hz[1]);
  std::printf("  bending toe 1               %8.2f %8.2f\n", fe.toe_hz[0], modal.toe_hz[0]);
  std::printf("  bending toe 2               %8.2f %8.2f\n", fe.toe_hz[1], modal.toe_hz[1]);
  std::printf("  torsion 1                   %8.2f %8.2f\n", fe.torsion_hz, modal.torsion_hz);
}

struct ReplayOptions {
  std::string club, grip, out;
  double accuracy = 1e-6;
  double pause_s = 1.0;
};

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

// The thesis's shaft validation set-up: the measured grip motion drives the
// club alone; the deflection time series goes to DIR/deflection.csv.
void runReplay(const ReplayOptions& o) {
  const scenarios::ClubConfig c = scenarios::loadClubFile(o.club);
  const shaft::GripMotion motion = scenarios::loadGripMotionCsv(o.grip);
  shaft::PrescribedGripOptions po;
  po.accuracy = o.accuracy;
  po.pause_s = o.pause_s;
  const auto t0 = std::chrono::steady_clock::now();
  const shaft::PrescribedGripResult r = shaft::simulatePrescribedGrip(c.description, c.model, motion, po);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  scenarios::createOutputDirectory(o.out);
  scenarios::writeFileAtomically(o.out + "/deflection.csv", scenarios::deflectionCsv(r));
  nlohmann::json j;
  j["version"] = versionString();
  j["club_file"] = {{"path", o.club}, {"sha256", sha256Hex(fileText(o.club))}, {"model", c.model}};
  j["grip_file"] = {{"path", o.grip}, {"sha256", sha256Hex(fileText(o.grip))}};
  j["seed"] = nullptr;
  j["integrator"] = {{"name", "RungeKuttaMerson"}, {"accuracy", o.accuracy}, {"steps", r.steps}};
  j["pause_s"] = o.pause_s;
  j["wall_s"] = wall_s;
  j["max_bending_slope_rad"] = r.max_bending_slope_rad;
  j["within_valid_range"] = r.within_valid_range;
  if (!r.deflection.empty()) {
    const auto& d = r.deflection.back();
    j["final"] = {{"time_s", r.time_s.back()}, {"toe_down_mm", units::mToMm(d.toe_down_m)},
                  {"lead_mm", units::mToMm(d.lead_m)}, {"twist_deg", units::radToDeg(d.twist_rad)}};
  }
  scenarios::writeFileAtomically(o.out + "/replay.json", scenarios::jsonText(j, 2) + "\n");
  std::printf("%zu samples, %d steps, %.3f s wall -> %s/deflection.csv\n", r.time_s.size(), r.steps, wall_s,
              o.out.c_str());
  if (!r.within_valid_range)
    std::printf("warning: the tip slope reached %.3f rad, beyond the modal element's valid range (%.2f rad)\n",
                r.max_bending_slope_rad, shaft::kModalSlopeLimit_rad);
}

struct TuneOptions {
  std::string club, swings, out;
  double test_fraction = 0.2;
  std::uint64_t seed = 1;
  int max_iterations = 25, threads = 1;
  double accuracy = 1e-5, pause_s = 0.2;
};

nlohmann::json errorJson(const shaft::DeflectionError& e) {
  using units::mToMm, units::radToDeg;
  nlohmann::json j = {{"toe_down_mm", mToMm(e.toe_down_m)}, {"toe_down_sd_mm", mToMm(e.toe_down_sd_m)},
                      {"lead_mm", mToMm(e.lead_m)}, {"lead_sd_mm", mToMm(e.lead_sd_m)}};
  j["twist_deg"] = e.twist_swings ? nlohmann::json(radToDeg(e.twist_rad)) : nlohmann::json(nullptr);
  j["twist_sd_deg"] = e.twist_swings ? nlohmann::json(radToDeg(e.twist_sd_rad)) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json cubicJson(const shaft::Cubic& c) { return {c.c0, c.c1, c.c2, c.c3}; }

void printErrorRow(const char* label, const shaft::DeflectionError& e) {
  char twist[48] = "      -";
  using units::mToMm, units::radToDeg;
  if (e.twist_swings)
    std::snprintf(twist, sizeof twist, "%6.2f ± %-5.2f", radToDeg(e.twist_rad), radToDeg(e.twist_sd_rad));
  std::printf("  %-18s %7.2f ± %-6.2f %7.2f ± %-6.2f %s\n", label, mToMm(e.toe_down_m), mToMm(e.toe_down_sd_m),
              mToMm(e.lead_m), mToMm(e.lead_sd_m), twist);
}

// Fits EI(x), GJ and damping of the start club to the measured swings
// (shaft::tuneShaft), writes DIR/tuned_club.yaml and DIR/tuning.json and
// prints the impact MAE as thesis Table 4.3.
void runTune(const TuneOptions& o) {
  const scenarios::ClubConfig start = scenarios::loadClubFile(o.club);
  std::vector<std::string> files;
  const std::vector<shaft::MeasuredSwing> swings = scenarios::loadMeasuredSwings(o.swings, &files);
  shaft::ShaftTuningOptions to;
  to.train_fraction = 1.0 - o.test_fraction;
  to.seed = o.seed;
  to.max_iterations = o.max_iterations;
  to.threads = o.threads;
  to.simulation.accuracy = o.accuracy;
  to.simulation.pause_s = o.pause_s;
  const auto t0 = std::chrono::steady_clock::now();
  const shaft::ShaftTuningResult r = shaft::tuneShaft(start.description, swings, to);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  scenarios::ClubConfig tuned = start;
  tuned.description = r.fitted;
  tuned.model = "flexible";
  tuned.name = (start.name.empty() ? std::string("club") : start.name) + ", shaft tuned";
  scenarios::createOutputDirectory(o.out);
  scenarios::writeFileAtomically(o.out + "/tuned_club.yaml", scenarios::clubYaml(tuned));

  nlohmann::json j;
  j["version"] = versionString();
  j["club_file"] = {{"path", o.club}, {"sha256", sha256Hex(fileText(o.club))}};
  nlohmann::json sw = nlohmann::json::array();
  for (size_t i = 0; i < files.size(); ++i) {
    const bool is_test = std::find(r.test.begin(), r.test.end(), i) != r.test.end();
    sw.push_back({{"path", files[i]}, {"sha256", sha256Hex(fileText(files[i]))},
                  {"impact_time_s", swings[i].impact_time_s}, {"set", is_test ? "test" : "train"}});
  }
  j["swings"] = sw;
  j["seed"] = o.seed;
  j["test_fraction"] = o.test_fraction;
  j["integrator"] = {{"name", "RungeKuttaMerson"}, {"accuracy", o.accuracy}, {"pause_s", o.pause_s}};
  const shaft::ShaftProfile& fp = r.fitted.shaft_profile;
  nlohmann::json nodes = nlohmann::json::array();
  for (size_t k = 0; k < r.node_x_m.size(); ++k)
    nodes.push_back({{"x_m", r.node_x_m[k]},
                     {"start_ei_nm2", start.description.shaft_profile.bending_stiffness_Nm2.at(r.node_x_m[k])},
                     {"fitted_ei_nm2", r.ei_nodes_Nm2[k]}});
  j["fitted"] = {{"ei_nm2", cubicJson(fp.bending_stiffness_Nm2)},
                 {"gj_nm2", cubicJson(fp.torsional_stiffness_Nm2)},
                 {"gj_scale", r.gj_scale},
                 {"bending_damping_ratio", r.fitted.bending_damping_ratio},
                 {"ei_nodes", nodes},
                 {"note", "cubics in x = metres from the (trimmed) butt"}};
  j["start"] = {{"ei_nm2", cubicJson(start.description.shaft_profile.bending_stiffness_Nm2)},
                {"gj_nm2", cubicJson(start.description.shaft_profile.torsional_stiffness_Nm2)},
                {"bending_damping_ratio", start.description.bending_damping_ratio}};
  j["mae_at_impact"] = {{"train", errorJson(r.train_mae)}, {"test", errorJson(r.test_mae)},
                        {"start_train", errorJson(r.start_train_mae)}, {"start_test", errorJson(r.start_test_mae)}};
  j["iterations"] = r.iterations;
  j["converged"] = r.converged;
  j["evaluations"] = r.simulations;
  j["wall_s"] = wall_s;
  scenarios::writeFileAtomically(o.out + "/tuning.json", scenarios::jsonText(j, 2) + "\n");

  std::printf("shaft tuning: %zu train / %zu test swings, %d iterations, %d simulations, %.1f s wall%s\n",
              r.train.size(), r.test.size(), r.iterations, r.simulations, wall_s,
              r.converged ? "" : " (iteration limit)");
  std::printf("MAE at impact (± SD)  toe-down [mm]    lead/lag [mm]    twist [deg]\n");
  printErrorRow("tuned, test", r.test_mae);
  printErrorRow("tuned, train", r.train_mae);
  printErrorRow("start club, test", r.start_test_mae);
  printErrorRow("start club, train", r.start_train_mae);
  std::printf("EI (N·m²) at");
  for (size_t k = 0; k < r.node_x_m.size(); ++k)
    std::printf("  %.3f m: %.1f -> %.1f", r.node_x_m[k],
                start.description.shaft_profile.bending_stiffness_Nm2.at(r.node_x_m[k]), r.ei_nodes_Nm2[k]);
  std::printf("\nGJ scale %.3f, bending damping ratio %.4f -> %s/tuned_club.yaml, tuning.json\n", r.gj_scale,
              r.fitted.bending_damping_ratio, o.out.c_str());
}

struct SynthOptions {
  std::string club, out;
  int count = 5;
  std::uint64_t seed = 1;
  double pause_s = 0.2;
  bool no_twist = false;
};

// Synthetic measured swings of a known club, for trying `shaft tune`.
void runSynth(const SynthOptions& o) {
  const scenarios::ClubConfig c = scenarios::loadClubFile(o.club);
  const auto shapes = scenarios::randomSwingShapes(o.count, o.seed);
  std::vector<shaft::MeasuredSwing> swings(shapes.size());
  shaft::PrescribedGripOptions po;
  po.pause_s = o.pause_s;
  for (size_t k = 0; k < shapes.size(); ++k) {
    swings[k] = scenarios::syntheticMeasuredSwing(c.description, shapes[k], po);
    swings[k].has_twist = !o.no_twist;
  }
  scenarios::writeMeasuredSwings(o.out, swings);
  for (size_t k = 0; k < shapes.size(); ++k)
    std::printf("swing_%02zu.csv  downswing %.3f s, backswing scale %.3f, plane tilt %.3f rad, %zu samples\n",
                k + 1, shapes[k].downswing_s, shapes[k].backswing_scale, shapes[k].tilt_rad,
                swings[k].time_s.size());
  std::printf("-> %s/swings.csv\n", o.out.c_str());
}

void addTuneCommands(CLI::App* cmd, int& exit_code) {
  auto to = std::make_shared<TuneOptions>();
  auto* tune = cmd->add_subcommand("tune", "fit the shaft's EI(x), GJ and damping to measured swings "
                                           "(thesis Sec. 4.2, Table 4.3)");
  tune->add_option("--club", to->club, "start club file (YAML)")->required()->check(CLI::ExistingFile);
  tune->add_option("--swings", to->swings, "folder with swings.csv (file, impact_time_s) and one CSV per swing")
      ->required()
      ->check(CLI::ExistingDirectory);
  tune->add_option("--out", to->out, "output folder (tuned_club.yaml, tuning.json)")->required();
  tune->add_option("--test-fraction", to->test_fraction, "share of swings held out for testing")
      ->check(CLI::Range(0.05, 0.95))
      ->capture_default_str();
  tune->add_option("--seed", to->seed, "train/test split")->capture_default_str();
  tune->add_option("--max-iterations", to->max_iterations, "Levenberg-Marquardt iterations")
      ->check(CLI::Range(1, 500))
      ->capture_default_str();
  tune->add_option("--threads", to->threads, "swings simulated in parallel")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  tune->add_option("--accuracy", to->accuracy, "integrator accuracy of the fit")
      ->check(CLI::Range(1e-9, 1e-3))
      ->capture_default_str();
  tune->add_option("--pause-s", to->pause_s, "static hold before each swing (s)")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  tune->callback([to, &exit_code] {
    runTune(*to);
    exit_code = 0;
  });
  auto so = std::make_shared<SynthOptions>();
  auto* synth = cmd->add_subcommand("synth", "synthetic measured swings of a known club (input for shaft tune)");
  synth->add_option("--club", so->club, "the club that makes the swings (YAML)")->required()->check(CLI::ExistingFile);
  synth->add_option("--count", so->count, "number of swings")->check(CLI::Range(2, 500))->capture_default_str();
  synth->add_option("--seed", so->seed, "swing shapes")->capture_default_str();
  synth->add_option("--out", so->out, "output folder (swings.csv, swing_NN.csv)")->required();
  synth->add_option("--pause-s", so->pause_s, "static hold before each swing (s)")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  synth->add_flag("--no-twist", so->no_twist, "leave the twist_deg column out");
  synth->callback([so, &exit_code] {
    runSynth(*so);
    exit_code = 0;
  });
}

void addShaftCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("shaft", "club files: properties, frequencies (thesis Sections 3.2, 4.2)");
  cmd->require_subcommand(1);
  auto path = std::make_shared<std::string>();
  auto* info = cmd->add_subcommand("info", "mass, balance point, swingweight, cpm, FE and modal frequencies");
  info->add_option("club", *path, "club file (YAML, scenarios/clubs/*.yaml)")->required()->check(CLI::ExistingFile);
  info->callback([path, &exit_code] {
    printInfo(*path);
    exit_code = 0;
  });
  auto ro = std::make_shared<ReplayOptions>();
  auto* replay = cmd->add_subcommand("replay", "prescribed-grip mode: drive the grip by a measured motion "
                                               "(CSV), write the deflection time series");
  replay->add_option("club", ro->club, "club file (YAML)")->required()->check(CLI::ExistingFile);
  replay->add_option("--grip", ro->grip, "grip motion CSV: time_s, x_m, y_m, z_m, euler_y_deg, euler_x_deg, "
                                         "euler_z_deg (body-fixed Y-X-Z)")
      ->required()
      ->check(CLI::ExistingFile);
  replay->add_option("--out", ro->out, "output folder (deflection.csv, replay.json)")->required();
  replay->add_option("--accuracy", ro->accuracy, "integrator accuracy")
      ->check(CLI::Range(1e-10, 1e-2))
      ->capture_default_str();
  replay->add_option("--pause-s", ro->pause_s, "static hold of the first sample before the motion (s)")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  replay->callback([ro, &exit_code] {
    runReplay(*ro);
    exit_code = 0;
  });
  addTuneCommands(cmd, exit_code);
}

}  // namespace

GOLFDRIVE_REGISTER_COMMAND(60, addShaftCommand);

}  // namespace golfdrive::cli
