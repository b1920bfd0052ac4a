// The catalog of golfer-model extensions diagnose-swing fits. Each entry
// names what it changes in golfer::GolferParams and its parameters' bounds;
// every parameter's baseline leaves the golfer as it is. Today's entries
// rescale parts of the thesis's model (Table 3.1's strengths, Table 3.2's
// passive curves); a structural extension (a lumbar joint splitting the
// torso rotation, a pelvis range, a shoulder girdle) joins as one more
// entry setting the GolferParams fields it adds.
#include "core/input_error.h"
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

const std::vector<SwingCandidate>& catalog() {
  static const std::vector<SwingCandidate> list = {
      {"torso_passive",
       "torso rotation's passive torque (Table 3.2's trunk curve) scaled: a stiffer or looser thorax on the pelvis",
       {{"torso_passive_scale", 1.0, 0.25, 4.0, 1e-3}},
       [](const double* v, golfer::GolferParams& g) {
         scalePassive(g.muscles.passive[golfer::kTorsoRotation], v[0]);
       },
       {}},
      {"pelvis_passive",
       "pelvis rotation's passive torque (Table 3.2's trunk curve) scaled: stiffer or looser hips",
       {{"pelvis_passive_scale", 1.0, 0.25, 4.0, 1e-3}},
       [](const double* v, golfer::GolferParams& g) {
         scalePassive(g.muscles.passive[golfer::kPelvisRotation], v[0]);
       },
       {}},
      {"torso_strength",
       "torso rotation generator's isometric torque (Table 3.1: 200 N·m) scaled",
       {{"torso_torque_scale", 1.0, 0.5, 1.6, 1e-3}},
       [](const double* v, golfer::GolferParams& g) { g.muscles.torso_torque_Nm *= v[0]; },
       {}},
      {"wrist_strength",
       "wrist generators' isometric torque (Table 3.1: 90 N·m) scaled",
       {{"wrist_torque_scale", 1.0, 0.5, 1.6, 1e-3}},
       [](const double* v, golfer::GolferParams& g) { g.muscles.wrist_torque_Nm *= v[0]; },
       {}},
  };
  return list;
}

}  // namespace

const std::vector<SwingCandidate>& swingCandidateCatalog() { return catalog(); }

const SwingCandidate& swingCandidateNamed(const std::string& name) {
  return findNamed(catalog(), name, "swing candidate");
}

}  // namespace golfdrive::scenarios
