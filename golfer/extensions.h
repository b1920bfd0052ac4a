#pragma once
/// @file
/// Named, parameterised extensions of the golfer model, each off by
/// default (then the model is exactly the thesis's of Sec. 3.1):
///   lumbar           a lower-back rotation joint in series with the torso
///                    rotation, with its own passive torque and generator
///                    (the rigid torso is the cause the thesis names for the
///                    missing X-factor, Sec. 4.3 and 6.2.2);
///   pelvis_range     a different pelvis rotation range of motion (the
///                    Table 3.2 passive curve's breakpoints and stiffness);
///   shoulder_girdle  a compliant protraction slider at each shoulder centre
///                    (the scapular motion of Sec. 6.2.2).
/// The catalog (extensionCatalog) lists every extension's parameters with
/// units, defaults, valid ranges and sources, and parameters can be read and
/// set by name, so that a fitter treats them as a generic parameter vector.
/// Values, sources and measured effects: docs/golfer.md, "Extensions".

#include <string>
#include <vector>

namespace golfdrive::golfer {

/// A lumbar axial rotation joint at L5/S1 between the pelvis and a lumbar
/// segment (the part of the lower trunk above it), about the same tilted
/// torso long axis; the torso_rotation coordinate then turns the torso on
/// the lumbar segment: the trunk's turn on the pelvis is split in two.
struct LumbarExtension {
  bool enabled = false;
  /// Linear passive stiffness about the neutral (address) angle, N·m/rad.
  double stiffness_Nm_per_rad = 200.0;
  double damping_Nms_per_rad = 0.1;
  /// The lumbar generator's downswing isometric torque; its backswing
  /// generator is MuscleParams::backswing_torque_fraction of it. Both follow
  /// the torso generators' timings and ω_max (no new timing variables).
  double max_torque_Nm = 100.0;
};

/// The pelvis_rotation passive curve (Eq. 3.5, Table 3.2) rescaled: its
/// breakpoints θ1, θ2 by breakpoint_scale (> 1: a freer hip turn), its
/// exponential amplitudes k1, k3 by stiffness_scale.
struct PelvisRangeExtension {
  bool enabled = false;
  double breakpoint_scale = 2.0;
  double stiffness_scale = 1.0;
};

/// A slider at each shoulder centre along the torso's +z (anterior, toward
/// the ball at address): the shoulder girdle's protraction (+) and
/// retraction (-), a linear spring-damper about the address position.
struct ShoulderGirdleExtension {
  bool enabled = false;
  double stiffness_N_per_m = 10000.0;
  double damping_Ns_per_m = 100.0;
};

/// Every extension of the golfer model; all off by default.
struct GolferExtensions {
  LumbarExtension lumbar;
  PelvisRangeExtension pelvis_range;
  ShoulderGirdleExtension shoulder_girdle;
  bool any() const { return lumbar.enabled || pelvis_range.enabled || shoulder_girdle.enabled; }
};

/// One parameter of an extension: its name (with its unit in it), unit,
/// default, valid range [min, max] and the source of the values.
struct ExtensionParameter {
  std::string name;
  std::string unit;
  double default_value = 0, min = 0, max = 0;
  std::string source;
};

/// One extension of the catalog: its name, what it adds, its parameters and
/// the swing columns of the coordinates it adds (SwingResult::columns).
struct ExtensionInfo {
  std::string name;
  std::string description;
  std::vector<ExtensionParameter> parameters;
  std::vector<std::string> coordinate_columns;
};

/// The catalog: lumbar, pelvis_range, shoulder_girdle.
std::vector<ExtensionInfo> extensionCatalog();

/// Switches the extension `name` on or off; InputError for an unknown name.
void enableExtension(GolferExtensions& e, const std::string& name, bool on = true);
bool extensionEnabled(const GolferExtensions& e, const std::string& name);
/// Sets one parameter by name; InputError naming the extension, the
/// parameter and its range for an unknown name or a value out of range.
void setExtensionParameter(GolferExtensions& e, const std::string& extension,
                           const std::string& parameter, double value);
double extensionParameter(const GolferExtensions& e, const std::string& extension,
                          const std::string& parameter);

/// Throws InputError unless every enabled extension's parameters are in
/// their catalog ranges (the message names the parameter and the range).
void validateExtensions(const GolferExtensions& e);

/// The swing columns the enabled extensions add, in SwingResult order.
std::vector<std::string> extensionColumns(const GolferExtensions& e);

}  // namespace golfdrive::golfer
