// The catalog of golfer-model extensions diagnose-swing fits. Each entry
// names what it changes in golfer::GolferParams and its parameters' bounds;
// every parameter's baseline leaves the golfer as it is. The first four
// rescale parts of the thesis's model (Table 3.1's strengths, Table 3.2's
// passive curves); the structural ones are golfer/extensions.h's, set
// through its by-name API (enableExtension, setExtensionParameter) within
// its catalog's ranges.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "core/input_error.h"
#include "golfer/extensions.h"
#include "scenarios/swing_diagnose/swing_diagnose.h"

namespace golfdrive::scenarios {
namespace {

// Eq. 3.5's passive torque k1 e^{-k2(θ-θ1)} - k3 e^{-k4(θ2-θ)} scaled as a
// whole: a stiffer or looser joint with the same shape. Table 3.2 gives the
// trunk one curve for the pelvis and the torso; a golfer's trunk is far
// from average (seated axial rotation ranges 30-60 deg each way, Lindsay &
// Horton 2002), so 0.25-4 times its torque.
void scalePassive(golfer::PassiveCurve& c, double scale) {
  c.k1_Nm *= scale;
  c.k3_Nm *= scale;
}

// Switches the golfer extension `name` on with `values` (its catalog's
// parameter names), each kept inside the catalog's range: a fitted value
// converted from a log or a compliance may land an ulp outside it.
void setExtension(golfer::GolferParams& g, const std::string& name,
                  std::initializer_list<std::pair<const char*, double>> values) {
  golfer::enableExtension(g.extensions, name);
  static const std::vector<golfer::ExtensionInfo> infos = golfer::extensionCatalog();
  const golfer::ExtensionInfo& info = findNamed(infos, name, "golfer extension");
  for (const auto& [parameter, value] : values) {
    double v = value;
    for (const auto& p : info.parameters)
      if (p.name == parameter) v = std::clamp(value, p.min, p.max);
    golfer::setExtensionParameter(g.extensions, name, parameter, v);
  }
}

// The golfer catalog's lumbar stiffness range (5 - 1e5 N·m/rad; 1e5 is a
// locked joint, the plain model) in log10: the effect of the joint spans
// that range's 4.3 decades (13 deg of lumbar turn at the top at 200
// N·m/rad, 35 deg at 20).
constexpr double kLumbarLockedLog10Stiffness = 5.0;
constexpr double kLumbarSoftestLog10Stiffness = 0.69897000433601886;   // log10(5)

const std::vector<SwingCandidate>& catalog() {
  static const std::vector<SwingCandidate> list = {
      {"torso_passive",
       "torso rotation's passive torque (Table 3.2's trunk curve) scaled: a stiffer or looser thorax on the pelvis",
       {{"torso_passive_scale", 1.0, 0.25, 4.0, 1e-3}},
       [](const double* v, golfer::GolferParams& g) {
         scalePassive(g.muscles.passive[golfer::kTorsoRotation], v[0]);
       },
       {}, {}},
      {"pelvis_passive",
       "pelvis rotation's passive torque (Table 3.2's trunk curve) scaled: stiffer or looser hips",
       {{"pelvis_passive_scale", 1.0, 0.25, 4.0, 1e-3}},
       [](const double* v, golfer::GolferParams& g) {
         scalePassive(g.muscles.passive[golfer::kPelvisRotation], v[0]);
       },
       {}, {}},
      {"torso_strength",
       "torso rotation generator's isometric torque (Table 3.1: 200 N·m) scaled",
       {{"torso_torque_scale", 1.0, 0.5, 1.6, 1e-3}},
       [](const double* v, golfer::GolferParams& g) { g.muscles.torso_torque_Nm *= v[0]; },
       {}, {}},
      {"wrist_strength",
       "wrist generators' isometric torque (Table 3.1: 90 N·m) scaled",
       {{"wrist_torque_scale", 1.0, 0.5, 1.6, 1e-3}},
       [](const double* v, golfer::GolferParams& g) { g.muscles.wrist_torque_Nm *= v[0]; },
       {}, {}},
      // A locked lumbar joint is the plain model whatever its generator, so
      // the fit starts at the golfer catalog's defaults (200 N·m/rad, 100
      // N·m), where both parameters act: at the locked baseline the
      // torque's effect vanishes and the stiffness's falls as 1/k.
      {"lumbar",
       "a lumbar (L5/S1) axial rotation joint in series with the torso rotation, with its linear passive "
       "stiffness and its own generator pair on the torso generators' timings (golfer extension lumbar)",
       {{"lumbar_log10_stiffness_Nm_per_rad", kLumbarLockedLog10Stiffness, kLumbarSoftestLog10Stiffness,
         kLumbarLockedLog10Stiffness, 1e-2},
        {"lumbar_max_torque_Nm", 100.0, 0.0, 400.0, 1.0}},
       [](const double* v, golfer::GolferParams& g) {
         setExtension(g, "lumbar", {{"stiffness_Nm_per_rad", std::pow(10.0, v[0])}, {"max_torque_Nm", v[1]}});
       },
       {},
       {2.3010299956639813, 100.0}},   // log10(200)
      {"pelvis_range",
       "the pelvis rotation's passive curve (Eq. 3.5, Table 3.2) with its breakpoints and its amplitudes "
       "scaled: a freer or tighter hip turn (golfer extension pelvis_range)",
       {{"pelvis_breakpoint_scale", 1.0, 0.25, 4.0, 1e-2}, {"pelvis_stiffness_scale", 1.0, 0.1, 10.0, 1e-3}},
       [](const double* v, golfer::GolferParams& g) {
         setExtension(g, "pelvis_range", {{"breakpoint_scale", v[0]}, {"stiffness_scale", v[1]}});
       },
       {"pelvis_passive"}, {}},
      // Compliance, 1/k: the girdles' protraction under the arms' pull is
      // linear in it from the locked joint (1e6 N/m, 1 mm/kN) on; the
      // damping stays at the catalog's 100 N·s/m.
      {"shoulder_girdle",
       "a protraction slider at each shoulder centre with a linear spring about the address position "
       "(golfer extension shoulder_girdle)",
       {{"shoulder_girdle_compliance_mm_per_kN", 1.0, 1.0, 1000.0, 0.5}},
       [](const double* v, golfer::GolferParams& g) {
         setExtension(g, "shoulder_girdle", {{"stiffness_N_per_m", 1e6 / v[0]}});
       },
       {}, {}},
  };
  return list;
}

}  // namespace

const std::vector<SwingCandidate>& swingCandidateCatalog() { return catalog(); }

const SwingCandidate& swingCandidateNamed(const std::string& name) {
  return findNamed(catalog(), name, "swing candidate");
}

}  // namespace golfdrive::scenarios
