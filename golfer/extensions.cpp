// The catalog of golfer-model extensions (extensions.h): each parameter's
// name, unit, default, range and source, and access by name. The values'
// reasoning is in docs/golfer.md, "Extensions".
#include "golfer/extensions.h"

#include <cmath>
#include <cstdio>
#include <functional>

#include "core/input_error.h"

namespace golfdrive::golfer {
namespace {

struct ParameterDef {
  ExtensionParameter info;
  std::function<double&(GolferExtensions&)> ref;
};

struct ExtensionDef {
  std::string name;
  std::string description;
  std::function<bool&(GolferExtensions&)> enabled;
  std::vector<ParameterDef> parameters;
  std::vector<std::string> coordinate_columns;
};

const std::vector<ExtensionDef>& definitions() {
  static const std::vector<ExtensionDef> defs{
      {"lumbar",
       "a lower-back axial rotation joint at L5/S1 between the pelvis and a lumbar segment (the "
       "lower trunk above L5/S1), in series with torso_rotation about the same tilted torso "
       "long axis; linear passive stiffness and damping, and a generator pair on the torso "
       "generators' timings",
       [](GolferExtensions& e) -> bool& { return e.lumbar.enabled; },
       {{{"stiffness_Nm_per_rad", "N·m/rad", 200.0, 5.0, 1e5,
          "default: turns the lumbar joint 13 deg at the top of the Table 4.4 backswing, near "
          "the lumbar spine's axial range (about 2 deg per level each way, ~10 deg over L1-S1, "
          "White & Panjabi 1990); 5 is below the Table 3.2 trunk curve's 18.5 N·m/rad slope at "
          "neutral; 1e5 locks the joint (the plain model)"},
         [](GolferExtensions& e) -> double& { return e.lumbar.stiffness_Nm_per_rad; }},
        {{"damping_Nms_per_rad", "N·m·s/rad", 0.1, 0.0, 50.0,
          "default: c1 of Eq. 3.5 (Yamaguchi), every other joint's damping"},
         [](GolferExtensions& e) -> double& { return e.lumbar.damping_Nms_per_rad; }},
        {{"max_torque_Nm", "N·m", 100.0, 0.0, 400.0,
          "default: half of Table 3.1's torso torque (200 N·m), the trunk's axial strength "
          "shared by the two series joints; at most twice the torso's"},
         [](GolferExtensions& e) -> double& { return e.lumbar.max_torque_Nm; }}},
       {"lumbar_rotation_rad"}},
      {"pelvis_range",
       "the pelvis_rotation passive curve (Eq. 3.5, Table 3.2) with its breakpoints theta1, "
       "theta2 scaled (a freer or stiffer hip turn) and its exponential amplitudes k1, k3 scaled",
       [](GolferExtensions& e) -> bool& { return e.pelvis_range.enabled; },
       {{{"breakpoint_scale", "1", 2.0, 0.25, 4.0,
          "Table 3.2's +-0.09 rad (a trunk curve shared by pelvis and torso) times the scale; "
          "default 2: +-0.18 rad"},
         [](GolferExtensions& e) -> double& { return e.pelvis_range.breakpoint_scale; }},
        {{"stiffness_scale", "1", 1.0, 0.1, 10.0, "Table 3.2's k1, k3 times the scale"},
         [](GolferExtensions& e) -> double& { return e.pelvis_range.stiffness_scale; }}},
       {}},
      {"shoulder_girdle",
       "a protraction (+, anterior along the torso's +z) slider at each shoulder centre with a "
       "linear spring and damper about the address position (the scapular translation of thesis "
       "Sec. 6.2.2)",
       [](GolferExtensions& e) -> bool& { return e.shoulder_girdle.enabled; },
       {{{"stiffness_N_per_m", "N/m", 10000.0, 1000.0, 1e6,
          "default: the arms' pull on the shoulders in the downswing (~0.4 kN in this model) "
          "protracts the lead girdle ~4 cm, inside its ~5 cm anterior range (clavicle ~0.15 m "
          "long, ~20 deg protraction); 1e6 locks it"},
         [](GolferExtensions& e) -> double& { return e.shoulder_girdle.stiffness_N_per_m; }},
        {{"damping_Ns_per_m", "N·s/m", 100.0, 0.0, 2000.0,
          "default: about 0.2 of critical for the arm's ~5 kg on the default spring"},
         [](GolferExtensions& e) -> double& { return e.shoulder_girdle.damping_Ns_per_m; }}},
       {"lead_shoulder_protraction_m", "trail_shoulder_protraction_m"}},
  };
  return defs;
}

const ExtensionDef& definition(const std::string& name) {
  return findNamed(definitions(), name, "golfer extension");
}

const ParameterDef& parameterDef(const ExtensionDef& d, const std::string& name) {
  std::vector<std::string> known;
  for (const auto& p : d.parameters) {
    if (p.info.name == name) return p;
    known.push_back(p.info.name);
  }
  throw InputError("unknown parameter '" + name + "' of golfer extension " + d.name +
                   " (known: " + knownNames(known) + ")");
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

void checkValue(const ExtensionDef& d, const ExtensionParameter& p, double v) {
  if (!(std::isfinite(v) && v >= p.min && v <= p.max))
    throw InputError("golfer extension " + d.name + ": " + p.name + " = " + number(v) +
                     " is out of range [" + number(p.min) + ", " + number(p.max) + "] " + p.unit);
}

}  // namespace

std::vector<ExtensionInfo> extensionCatalog() {
  std::vector<ExtensionInfo> out;
  for (const ExtensionDef& d : definitions()) {
    ExtensionInfo e{d.name, d.description, {}, d.coordinate_columns};
    for (const auto& p : d.parameters) e.parameters.push_back(p.info);
    out.push_back(e);
  }
  return out;
}

void enableExtension(GolferExtensions& e, const std::string& name, bool on) {
  definition(name).enabled(e) = on;
}

bool extensionEnabled(const GolferExtensions& e, const std::string& name) {
  GolferExtensions copy = e;  // the accessors are written once, for a mutable struct
  return definition(name).enabled(copy);
}

void setExtensionParameter(GolferExtensions& e, const std::string& extension,
                           const std::string& parameter, double value) {
  const ExtensionDef& d = definition(extension);
  const ParameterDef& p = parameterDef(d, parameter);
  checkValue(d, p.info, value);
  p.ref(e) = value;
}

double extensionParameter(const GolferExtensions& e, const std::string& extension,
                          const std::string& parameter) {
  const ExtensionDef& d = definition(extension);
  GolferExtensions copy = e;
  return parameterDef(d, parameter).ref(copy);
}

void validateExtensions(const GolferExtensions& e) {
  GolferExtensions m = e;  // read through the accessors
  for (const ExtensionDef& d : definitions()) {
    if (!d.enabled(m)) continue;
    for (const auto& p : d.parameters) checkValue(d, p.info, p.ref(m));
  }
}

std::vector<std::string> extensionColumns(const GolferExtensions& e) {
  std::vector<std::string> c;
  GolferExtensions m = e;
  for (const ExtensionDef& d : definitions())
    if (d.enabled(m)) c.insert(c.end(), d.coordinate_columns.begin(), d.coordinate_columns.end());
  return c;
}

}  // namespace golfdrive::golfer
