#pragma once
/// @file
/// Reporting a clubhead–ball impact: its JSON keys (units in their names,
/// conventions.md) and a readable summary. Used by `golfdrive impact`.

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

#include "impact/impact.h"

namespace golfdrive::scenarios {

/// The launch keys of results_io (ball_speed_mph, launch_angle_deg,
/// launch_direction_deg, backspin_rpm, sidespin_rpm, spin_axis_deg) plus
/// smash_factor, total_spin_rpm, the delivery (clubhead_speed_mph,
/// attack_angle_deg, club_path_deg, face_angle_deg, dynamic_loft_deg,
/// toe_mm, up_mm), on_face, sliding, cor, impact_model,
/// head_speed_after_mph, head_spin_after_rpm, impulse_Ns, version.
nlohmann::json impactJson(const impact::Delivery& delivery, const impact::ImpactResult& result,
                          const std::string& model_name);

void printImpactSummary(std::ostream& out, const impact::Delivery& delivery,
                        const impact::ImpactResult& result, const std::string& model_name);

}  // namespace golfdrive::scenarios
