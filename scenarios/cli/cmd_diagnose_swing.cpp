// golfdrive diagnose-swing: measured swing kinematics against the golfer
// model's swing, what is wrong per joint and phase, the named cause from
// the golfer-extension catalog and its gain (docs/swing_diagnose.md).
#include <filesystem>
#include <iostream>
#include <sstream>

#include "core/input_error.h"
#include "optim/optim.h"
#include "scenarios/cli/commands.h"
#include "scenarios/config/scenario.h"
#include "scenarios/io/progress_meter.h"
#include "scenarios/io/results_io.h"
#include "scenarios/swing_diagnose/swing_diagnose.h"

namespace golfdrive::cli {
namespace {

struct DiagnoseSwingCliOptions {
  std::string kinematics, scenario, json_out, report_dir, format;
  std::vector<double> events;
  bool no_timing_fit = false;
  scenarios::SwingDiagnoseOptions task;
};

void addDiagnoseSwingCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DiagnoseSwingCliOptions>();
  o->task.threads = optim::hardwareThreads();   // results do not depend on it
  auto* cmd = app.add_subcommand(
      "diagnose-swing",
      "compare measured swing kinematics with the golfer model's swing, name what the model gets wrong, fit the "
      "golfer-extension catalog");
  cmd->add_option("kinematics", o->kinematics, "kinematics CSV (a swing.csv of golfdrive run is one) or OpenSim .mot")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--scenario", o->scenario, "the model's simulate scenario (default: the embedded nominal drive)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--format", o->format, "csv or mot (default: by the file's extension)")
      ->check(CLI::IsMember({"csv", "mot"}));
  cmd->add_option("--json", o->json_out, "results JSON")->required();
  auto* report = cmd->add_option("--report", o->report_dir, "directory for report.txt and the PNG plots");
  cmd->add_option("--events", o->events, "address,top,impact times of the measured swing, s")->expected(3)->delimiter(',');
  cmd->add_flag("--no-timing-fit", o->no_timing_fit, "keep the scenario's timings (no best-timings fit)");
  cmd->add_option("--seed", o->task.seed, "seed of the held-out blocks' fold split")->capture_default_str();
  cmd->add_option("--alpha", o->task.family_alpha, "family-wise false-alarm level of the verdict")
      ->check(CLI::Range(1e-6, 0.49))
      ->capture_default_str();
  cmd->add_option("--candidates", o->task.candidates, "catalog entries to fit (default: all)")->delimiter(',');
  addThreadsOption(*cmd, o->task.threads);
  cmd->callback([o, report, &exit_code] {
    if (o->json_out.empty()) throw InputError("--json: an empty file name (give --json OUT.json)");
    if (report->count() > 0 && o->report_dir.empty())
      throw InputError("--report: an empty directory name (give --report DIR, or leave the option out)");
    const scenarios::Scenario s = scenarios::requireTask(
        o->scenario.empty() ? scenarios::embeddedDefaultScenario() : scenarios::loadScenarioFile(o->scenario),
        "simulate");
    const scenarios::SwingKinematics k = scenarios::readKinematicsFile(o->kinematics, o->format);
    if (!o->events.empty()) o->task.events = std::array<double, 3>{o->events[0], o->events[1], o->events[2]};
    o->task.fit_timings = !o->no_timing_fit;
    auto meter = std::make_shared<std::unique_ptr<scenarios::ProgressMeter>>();
    auto stage_name = std::make_shared<std::string>();
    o->task.progress = [meter, stage_name](const std::string& stage, int done, int total) {
      if (!*meter || *stage_name != stage) *meter = std::make_unique<scenarios::ProgressMeter>("diagnose-swing " + stage, "fits");
      *stage_name = stage;
      (*meter)->update(done, total);
      if (done >= total) meter->reset();
    };
    scenarios::SwingDiagnoseReport r = scenarios::diagnoseSwing(k, s.drive, o->task);
    r.scenario = s.source_name;
    scenarios::writeFileAtomically(o->json_out, scenarios::jsonText(scenarios::swingDiagnoseJson(r), 2) + "\n");
    std::ostringstream text;
    scenarios::printSwingDiagnoseReport(text, r);
    std::cout << text.str();
    if (!o->report_dir.empty()) {
      for (const auto& f : scenarios::writeSwingDiagnosePlots(r, o->report_dir)) std::cout << "plot: " << f << "\n";
      const std::string path = (std::filesystem::path(o->report_dir) / "report.txt").string();
      scenarios::writeFileAtomically(path, text.str());
      std::cout << "report: " << path << "\n";
    }
    exit_code = 0;
  });
}

}  // namespace

GOLFDRIVE_REGISTER_COMMAND(52, addDiagnoseSwingCommand);

}  // namespace golfdrive::cli
