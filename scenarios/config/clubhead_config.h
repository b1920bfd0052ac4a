#pragma once
/// @file
/// Reading a clubhead description (impact::Clubhead) and the impact's ball
/// from YAML, golf units in the key names, every key optional (an absent
/// key keeps the default driver head of impact.h). Frame H of impact.h:
/// origin at the face centre, x toward the target, y up, z toward the toe.
///
///   name: text (not used by the physics)
///   mass_g
///   cg_mm: [x, y, z]                       CG from the face centre, in H
///   inertia_gcm2: {xx, yy, zz, xy, xz, yz} about the CG, in H (products
///                                          optional, default 0)
///   loft_deg, lie_deg, face_angle_deg      at address (face + open)
///   shaft_tip_mm: [x, y, z]                where the shaft leaves the hosel
///   bulge_radius_mm, roll_radius_mm        torus face
///   face_width_mm, face_height_mm          elliptic face outline (full axes)
///   cor_at_centre
///   cor_falloff_toe_per_mm2, cor_falloff_up_per_mm2
///                                          e = cor_at_centre − k_toe·toe² − k_up·up²
///   friction_coefficient                   ball–face Coulomb friction
///
/// Ball: an optional `ball` section of a clubhead file, read by
/// ball_config.h as every ball.
///
/// Impact model (an `impact` section of a scenario): model (a registered
/// name, default petersen_mcphee_adjusted), and overrides of its
/// adjustments: ball_centre_offset_up_mm, ball_centre_offset_toe_mm,
/// added_head_mass_g.

#include <string>

#include "impact/impact.h"
#include "scenarios/config/yaml_reader.h"

namespace golfdrive::scenarios {

/// The clubhead described by the keys of `map`; a physically impossible
/// head (e.g. an inertia tensor violating the triangle inequality) throws
/// InputError naming the file, line and key.
impact::Clubhead readClubhead(const YamlMap& map);

/// readClubhead() of a whole file, rejecting unknown keys; its optional
/// `ball` section, when given, goes to `ball` (else `ball` is left as is).
impact::Clubhead loadClubheadFile(const std::string& path, impact::Ball* ball = nullptr);

/// The impact model named by `model` with its adjustments, overridden by
/// any adjustment key present.
impact::ImpactModel readImpactModel(const YamlMap& map);

}  // namespace golfdrive::scenarios
