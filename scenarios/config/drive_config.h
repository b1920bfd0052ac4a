#pragma once
/// @file
/// The sections of a `task: simulate` scenario (golf units at the edge):
///
///   golfer: FILE | { golfer keys }       golfer_config.h (scenarios/golfers/); its
///                                        own address/club/swing sections apply first
///   club: FILE | { club keys }           club_config.h (scenarios/clubs/); replaces
///                                        the golfer file's club
///   schedule: FILE | { 25 keys }         golfer_config.h (scenarios/schedules/)
///   schedule_provenance: text            where the schedule came from
///   tee: length_in (0.6-4.5; 0.5 in of it in the ground), ball_x_offset_mm,
///        ball_z_offset_mm (the ball moved from where the address pose's face
///        centre touches it; + downrange, + away from the golfer)
///   impact: model                        impact::impactModelNames()
///   swing: duration_s, integrator, accuracy, loop_tolerance_m,
///          sample_interval_ms, stop_at_impact (false: run on through the
///          follow-through with the ball's impulse on the head)
///   outputs: swing_csv, flight_csv, replay, plots (booleans)
///   ball, weather, flight                flight_config.h
/// FILE paths are relative to the scenario file's folder.

#include <string>

#include "scenarios/drive/drive.h"
#include "scenarios/config/yaml_reader.h"

namespace golfdrive::scenarios {

/// Reads the simulate sections of `root`; `base_dir` resolves FILE paths.
/// The flight sections are read by the caller into `flight` first.
DriveSetup readDriveSetup(const YamlMap& root, const std::string& base_dir,
                          const ballflight::FlightParams& flight);

}  // namespace golfdrive::scenarios
