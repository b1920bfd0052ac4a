#pragma once
/// @file
/// YAML for the golfer (scenarios/golfers/*.yaml) and the activation
/// schedule (scenarios/schedules/*.yaml). Golf units at the edge, SI inside.
///
/// Golfer file (every key optional; defaults are the golfer module's):
///   height_cm, mass_kg, head_neck_on_torso, torso_forward_tilt_deg,
///   torso_side_tilt_deg, pelvis_stiffness_N_per_m, pelvis_damping_Ns_per_m,
///   pelvis_force_N
///   address: ball_x_mm, elbow_target_deg,
///            max_shoulder_adjust_mm, pelvis_height_min, pelvis_height_max
///            (the tee is the scenario's: drive_config.h `tee`)
///   club:    model (rigid), length_in, shaft_mass_g, grip_mass_g,
///            hand_spacing_mm
///   swing:   duration_s, integrator, accuracy, loop_tolerance_m,
///            sample_interval_ms (0 = every integrator step)
/// Schedule file: the 25 variables of Table 3.4 (see ActivationSchedule),
///   times `<joint>_<bs|ds>_<on|off>_s`, shoulder torque ratios
///   `<lead|trail>_ratio_<bs|ds>`; all required.

#include <string>

#include "golfer/golfer.h"
#include "scenarios/config/yaml_reader.h"
#include "shaft/shaft.h"

namespace golfdrive::scenarios {

struct GolferConfig {
  golfer::GolferParams golfer;
  golfer::AddressOptions address;
  std::string club_model = "rigid";
  shaft::ClubDescription club;
  golfer::SwingSettings swing;
};

GolferConfig readGolferConfig(const YamlMap& root);
GolferConfig loadGolferFile(const std::string& path);

golfer::ActivationSchedule readSchedule(const YamlMap& root);
golfer::ActivationSchedule loadScheduleFile(const std::string& path);

}  // namespace golfdrive::scenarios
