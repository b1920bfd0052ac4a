#pragma once
/// @file
/// Scenario files (scenarios/*.yaml): what to simulate and how. Read once,
/// validated with line numbers, then immutable for the run.
///
///   name, description            free text
///   task: flight | simulate      (optimize, sweep follow)
///   seed: 1                      recorded in results
///   launch: {...}                task flight: the launch conditions
///   golfer, club, schedule, tee, task simulate: the drive (drive_config.h)
///   impact, swing, outputs
///   ball, weather, flight        see flight_config.h

#include <string>

#include "ballflight/ballflight.h"
#include "core/launch.h"
#include "scenarios/drive.h"

namespace golfdrive::scenarios {

struct Scenario {
  std::string source_name;   ///< file path, or "<embedded>/..." for the default
  std::string sha256;        ///< of the file's bytes
  std::string name;
  std::string description;
  std::string task;
  int seed = 1;
  LaunchConditions launch;          ///< task flight
  ballflight::FlightParams flight;
  DriveSetup drive;                 ///< task simulate (flight params included)
};

Scenario loadScenarioFile(const std::string& path);
Scenario parseScenario(const std::string& text, const std::string& source_name);

/// The default scenario compiled into the program (the README's first
/// command runs it): scenarios/nominal_drive.yaml.
Scenario embeddedDefaultScenario();

}  // namespace golfdrive::scenarios
