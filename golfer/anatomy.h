#pragma once
/// @file
/// The golfer's body (thesis Sec. 3.1.1): height and mass, and the eight
/// rigid segments' lengths, masses and inertias from de Leva (1996).

#include <vector>

#include "core/vec3.h"

namespace golfdrive::golfer {

/// Body size and the fixed torso tilts. Defaults: thesis Sec. 3.1.1.
struct Anthropometry {
  double height_m = 1.74;
  double mass_kg = 73.0;
  /// de Leva's head+neck rides rigidly on the torso (the model has no neck).
  bool head_neck_on_torso = true;
  double torso_forward_tilt_rad = 0.6108652381980153;  ///< 35 deg toward the ball
  double torso_side_tilt_rad = 0.17453292519943295;    ///< 10 deg away from target
};

/// One segment's inertial description, in its own frame (origin at its
/// proximal joint, +y along the segment from distal to proximal end).
struct SegmentInfo {
  std::string name;
  double mass_kg = 0.0;
  double length_m = 0.0;
  Vec3 p_com_m;            ///< centre of mass in the segment frame
  Vec3 inertia_about_com_kgm2;  ///< principal moments (x: sagittal, y: long, z: transverse)
};

/// The 8 segments (pelvis, torso, lead/trail upper arm, forearm, hand),
/// plus the head+neck when it rides on the torso, scaled de Leva (1996).
std::vector<SegmentInfo> segments(const Anthropometry& a);
/// de Leva mass fraction that segments() models (0.6028 with head+neck).
double modelledMassFraction(const Anthropometry& a);

}  // namespace golfdrive::golfer
