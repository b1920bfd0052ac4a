#pragma once
/// @file
/// Reading a whole club (shaft::ClubDescription and the model to build it
/// with) from YAML, golf units in the key names (scenarios/clubs/*.yaml).
/// Every key is optional; an absent key keeps the default of shaft.h /
/// beam.h (driver_default.yaml spells them all out).
///
///   name: text                 (not used by the physics)
///   model: rigid | flexible
///   length_in                  club length (RigidClub's definition)
///   grip_mass_g, grip_length_in, butt_counterweight_g
///   lead_grip_from_butt_in, hand_spacing_in
///   shaft:
///     length_in                the raw (untrimmed) shaft the profiles cover
///     butt_trim_in             length cut from the butt end before assembly
///                              (the profiles shift with it; default 0)
///     mass_per_length_gpm: [c0, c1, c2, c3]   ρA(x) in g/m, x in m from the butt
///     ei_nm2: [c0, c1, c2, c3]                EI(x) in N·m²
///     gj_nm2: [c0, c1, c2, c3]                GJ(x) in N·m²
///     outer_diameter_mm: [c0, c1, c2, c3]     D(x) in mm
///     bending_damping_ratio, torsion_damping_ratio
///   Each profile is the cubic c0 + c1 x + c2 x² + c3 x³ (fewer coefficients
///   mean the higher ones are 0); it must stay positive along the shaft.
///   head_file: FILE            a clubhead file (clubhead_config.h), relative
///                              to this file's folder; or
///   head: { clubhead keys }    the clubhead inline (not both)
/// The rigid club's shaft mass is the profile's ∫ρA over the installed length.

#include <string>

#include "scenarios/config/yaml_reader.h"
#include "shaft/shaft.h"

namespace golfdrive::scenarios {

struct ClubConfig {
  std::string name;
  std::string model = "rigid";
  shaft::ClubDescription description;
};

/// The club length a file may give (the shaft module's limits), inches.
inline Range clubLengthRange_in() {
  return inchesRange(shaft::kMinClubLength_m, shaft::kMaxClubLength_m);
}

/// `base_dir` resolves a relative head_file.
ClubConfig readClubConfig(const YamlMap& root, const std::string& base_dir);
ClubConfig loadClubFile(const std::string& path);

}  // namespace golfdrive::scenarios
