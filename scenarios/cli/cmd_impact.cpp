// golfdrive impact: one clubhead–ball impact from delivery numbers.
#include <iostream>
#include <memory>

#include "core/input_error.h"
#include "core/units.h"
#include "impact/impact.h"
#include "scenarios/cli/commands.h"
#include "scenarios/io/results_io.h"
#include "scenarios/config/clubhead_config.h"
#include "scenarios/tasks/impact_task.h"

namespace golfdrive::cli {
namespace {

struct ImpactOptions {
  double speed_mph = 0.0;
  double attack_deg = 0.0, path_deg = 0.0, face_deg = 0.0;
  double loft_deg = 0.0;  // used only when given; else the club's static loft
  double toe_mm = 0.0, up_mm = 0.0;
  std::string club_file;
  std::string model = impact::kDefaultImpactModel;
  bool json = false;
};

void runImpact(const ImpactOptions& o, bool loft_given) {
  impact::Ball ball;  // conventions.md ball unless the club file has a `ball` section
  const impact::Clubhead head =
      o.club_file.empty() ? impact::defaultDriverHead() : scenarios::loadClubheadFile(o.club_file, &ball);
  impact::Delivery d;
  d.clubhead_speed_mps = units::mphToMps(o.speed_mph);
  d.attack_angle_rad = units::degToRad(o.attack_deg);
  d.path_rad = units::degToRad(o.path_deg);
  d.face_angle_rad = units::degToRad(o.face_deg);
  // Default: dynamic loft = static loft (the head delivered as at address).
  d.dynamic_loft_rad = loft_given ? units::degToRad(o.loft_deg) : head.loft_rad;
  d.toe_m = units::mmToM(o.toe_mm);
  d.up_m = units::mmToM(o.up_mm);
  impact::ImpactResult r;
  try {
    r = impact::impactFromDelivery(d, head, ball, impact::impactModel(o.model));
  } catch (const InputError& e) {
    // The impact module speaks of the delivery; here it came from options.
    throw InputError(std::string("options --speed-mph, --attack-deg, --path-deg, --face-deg, --loft-deg, "
                                 "--toe-mm, --up-mm: ") + e.what());
  }
  if (o.json)
    std::cout << scenarios::jsonText(scenarios::impactJson(d, r, o.model)) << "\n";
  else
    scenarios::printImpactSummary(std::cout, d, r, o.model);
}

void addImpactCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ImpactOptions>();
  auto* cmd = app.add_subcommand(
      "impact", "one clubhead-ball impact (impulse-momentum, thesis Section 3.3) from delivery numbers");
  cmd->add_option("--speed-mph", o->speed_mph, "clubhead speed at the face centre (mph)")
      ->required()
      ->check(CLI::Range(1.0, 250.0));
  cmd->add_option("--attack-deg", o->attack_deg, "attack angle (deg, + up)")
      ->check(CLI::Range(-30.0, 30.0))->capture_default_str();
  cmd->add_option("--path-deg", o->path_deg, "club path (deg, + right = in-to-out)")
      ->check(CLI::Range(-30.0, 30.0))->capture_default_str();
  cmd->add_option("--face-deg", o->face_deg, "face angle (deg, + right = open)")
      ->check(CLI::Range(-30.0, 30.0))->capture_default_str();
  auto* loft = cmd->add_option("--loft-deg", o->loft_deg, "dynamic loft (deg; default: the club's static loft)")
                   ->check(CLI::Range(-10.0, 70.0));
  // No range on the strike location: the face outline decides, and an
  // off-face strike is reported as such (InputError, exit 2).
  cmd->add_option("--toe-mm", o->toe_mm, "strike location from the face centre (mm, + toward the toe)")
      ->capture_default_str();
  cmd->add_option("--up-mm", o->up_mm, "strike location from the face centre (mm, + toward the crown)")
      ->capture_default_str();
  cmd->add_option("--club", o->club_file,
                  "clubhead description, optionally with a ball section (YAML; default: the "
                  "values of scenarios/clubs/driver_head.yaml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--model", o->model, "impact model")
      ->check(CLI::IsMember(impact::impactModelNames()))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print one JSON object instead of a summary");
  cmd->callback([o, loft, &exit_code] {
    runImpact(*o, loft->count() > 0);
    exit_code = 0;
  });
}

}  // namespace

GOLFDRIVE_REGISTER_COMMAND(40, addImpactCommand);

}  // namespace golfdrive::cli
