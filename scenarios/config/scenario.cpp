#include "scenarios/config/scenario.h"

#include <filesystem>

#include "core/input_error.h"
#include "core/text_file.h"
#include "core/version.h"
#include "scenarios/config/drive_config.h"
#include "scenarios/config/flight_config.h"
#include "scenarios/config/yaml_reader.h"

namespace golfdrive::scenarios {

// Generated at build time from scenarios/nominal_drive.yaml (cmake/Embed.cmake).
extern const char* const kEmbeddedNominalScenario;
extern const char* const kEmbeddedNominalScenarioName;

const std::vector<std::string>& scenarioTaskNames() {
  static const std::vector<std::string> names = {"flight", "simulate", "optimize", "sweep", "noise"};
  return names;
}

namespace {
Scenario parse(const std::string& text, const std::string& source_name,
               const std::string& base_dir) {
  const YamlMap root = YamlMap::loadString(text, source_name);
  Scenario s;
  s.source_name = source_name;
  s.sha256 = sha256Hex(text);
  s.name = root.text("name", "");
  s.description = root.text("description", "");
  s.task = root.choice("task", scenarioTaskNames(), "flight");
  if (s.task == "sweep") {
    // A sweep reads and checks its own keys, its base and its variants.
    s.sweep = std::make_shared<const SweepScenario>(readSweepScenario(root, s.sha256, base_dir));
    return s;
  }
  s.seed = root.integer("seed", {0, 2147483647.0}, 1);
  s.flight = readFlightParams(root, &s.weather);
  if (s.task == "flight") s.launch = readLaunch(root.map("launch"));
  if (s.task == "simulate" || s.task == "optimize" || s.task == "noise")
    s.drive = readDriveSetup(root, base_dir, s.flight);
  if (s.task == "optimize") {
    s.optimize = readOptimizeOptions(root.map("optimize"), s.optimize_space);
    s.optimize.seed = static_cast<unsigned long long>(s.seed);
    // Common random numbers: the robust cost's draws come from the
    // scenario's seed, whatever seed the search is later given.
    s.optimize.robustness.seed = static_cast<std::uint64_t>(s.seed);
  }
  if (s.task == "noise") {
    // noise.seed defaults to the top-level seed; results headers record
    // the study's.
    s.noise.seed = static_cast<std::uint64_t>(s.seed);
    if (const auto n = root.optionalMap("noise")) s.noise = readNoiseOptions(*n, s.noise);
    s.seed = static_cast<int>(s.noise.seed);
  }
  root.finish();
  return s;
}
}  // namespace

Scenario parseScenario(const std::string& text, const std::string& source_name) {
  return parse(text, source_name, "");
}

Scenario parseScenario(const std::string& text, const std::string& source_name,
                       const std::string& base_dir) {
  return parse(text, source_name, base_dir);
}

Scenario loadScenarioFile(const std::string& path) {
  // From standard input ("-"), files it names are relative to the working directory.
  return parse(readInputFile(path, path + ": cannot open scenario file"), inputName(path),
               path == kStandardStream ? std::string() : std::filesystem::path(path).parent_path().string());
}

void applyFlightOverrides(const FlightOverrides& o, Scenario& s) {
  s.flight_overrides = o;
  if (o.empty() || s.task == "sweep") return;
  applyFlightOverrides(o, s.weather, s.flight);
  applyFlightOverrides(o, s.weather, s.drive.flight);
}

std::string problemIdentity(const Scenario& s) {
  const std::string file = "scenario sha256 " + s.sha256;
  if (s.flight_overrides.empty()) return file;
  return file + "; " + flightOverridesIdentity(s.flight_overrides);
}

SwingOptimizationSetup optimizationSetup(const Scenario& s) {
  SwingOptimizationSetup setup = optimizationSetupFrom(s.drive);
  if (s.task == "optimize") {
    const double t_sim_s = setup.space.t_sim_s;  // the swing's duration (Table 3.4's t_sim)
    setup.space = s.optimize_space;
    setup.space.t_sim_s = t_sim_s;
  }
  return setup;
}

Scenario requireTask(Scenario s, const std::string& task) {
  if (s.task != task) throw InputError(s.source_name + ": key 'task': expected " + task + ", got '" + s.task + "'");
  return s;
}

Scenario parseNoiseScenario(const std::string& text, const std::string& source_name,
                            const std::string& base_dir) {
  return requireTask(parse(text, source_name, base_dir), "noise");
}

Scenario loadNoiseFile(const std::string& path) { return requireTask(loadScenarioFile(path), "noise"); }

SweepScenario parseSweepScenario(const std::string& text, const std::string& source_name,
                                 const std::string& base_dir) {
  return *requireTask(parse(text, source_name, base_dir), "sweep").sweep;
}

SweepScenario loadSweepFile(const std::string& path) {
  return parseSweepScenario(readInputFile(path, "sweep scenario: cannot open '" + path + "'"), path,
                            std::filesystem::path(path).parent_path().string());
}

Scenario embeddedDefaultScenario() {
  return parseScenario(kEmbeddedNominalScenario, kEmbeddedNominalScenarioName);
}

}  // namespace golfdrive::scenarios
