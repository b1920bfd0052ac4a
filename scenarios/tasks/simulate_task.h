#pragma once
/// @file
/// The files and summary of a simulate run (`golfdrive run`):
///   results.json  conventions.md keys (clubhead_speed_mph ... carry_yd,
///                 offline_yd, apex_yd; null where a missed ball has none),
///                 strike ("face", "off_face", "missed"), impact,
///                 feasibility, address, schedule and run figures
///   swing.csv     the swing's samples: joints, generator torques, grip and
///                 face kinematics, energies, shaft deflections
///   flight.csv    the ball's trajectory (when struck)
///   replay.gdr    the replay (replay.h), plots/ the PNG plots (drive_plots.h)

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

#include "scenarios/drive/drive.h"
#include "scenarios/config/scenario.h"

namespace golfdrive::scenarios {

/// Runs the scenario's drive and writes its files into `out_dir`.
DriveResult runDriveScenario(const Scenario& s, const std::string& out_dir);

/// The delivery, launch and flight keys of conventions.md (clubhead_speed_mph
/// ... apex_yd), null where the drive has none (no strike, nothing flown).
nlohmann::json driveKeyNumbers(const DriveResult& r);
nlohmann::json driveResultsJson(const Scenario& s, const DriveAtAddress& rig, const DriveResult& r);
void printDriveSummary(std::ostream& out, const DriveResult& r);
/// The swing's columns and rows as CSV (9 significant digits).
std::string swingCsv(const golfer::SwingResult& r);

}  // namespace golfdrive::scenarios
