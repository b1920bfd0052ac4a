// The joint convention table (golfer.h, docs/golfer.md), the Table 3.2
// passive parameters and the Table 3.3 address values.
//
// Segment frames at zero pose: every segment's axes are parallel to its
// parent's, and with all 13 coordinates zero (and no torso tilt) parallel
// to Ground: +x toward the target, +y up, +z from the golfer toward the ball.
// The arms then hang at the sides, elbows straight, forearms neutral
// (thumbs forward, palms toward the body), wrists neutral.
//
// Signs (the set that satisfies Fig. 4.8's caption, Table 3.2's breakpoints
// theta1 < 0 < theta2 and Table 3.3's address values together; see
// golfer-notes): rotations + toward the target about +Y; flexion - and
// extension +; adduction - and abduction + (mirrored left/right);
// pronation + (mirrored); radial deviation (cocking) +.
// Downswing directions: pelvis and torso turn toward the target; the lead
// shoulder extends and abducts, the trail shoulder extends and adducts; the
// trail elbow extends; the lead forearm supinates; both wrists uncock
// (ulnar deviation); the pelvis MFG pushes toward the target.
#include "golfer/golfer.h"

namespace golfdrive::golfer {

const std::array<JointInfo, kNumCoords>& jointTable() {
  static const std::array<JointInfo, kNumCoords> table{{
      {"pelvis_x", "ground", "pelvis", "prismatic along Ground +X at height h*H",
       "pelvis centroid above the origin", "toward the target", -0.30, 0.30, "m", 1},
      {"pelvis_rotation", "pelvis slider", "pelvis", "+y (parallel to Ground +Y) through the centroid",
       "pelvis square to the target line", "toward the target (open)", -1.57, 1.57, "rad", 1},
      {"torso_rotation", "pelvis", "torso",
       "+y of the torso after fixed tilts (35 deg toward the ball, 10 deg away from the "
       "target) at the torso base", "chest square to the pelvis", "toward the target", -1.2, 1.2, "rad", 1},
      {"lead_shoulder_flex_ext", "torso", "lead upper arm",
       "+x of the torso at the lead shoulder centre (first axis of a universal)",
       "arm at the side", "extension (flexion -)", -3.0, 1.0, "rad", 1},
      {"lead_shoulder_add_abd", "lead shoulder", "lead upper arm",
       "+z of the arm after flexion (second axis)", "arm perpendicular to the chest when flexed",
       "abduction (adduction -)", -2.2, 2.0, "rad", 1},
      {"lead_forearm_pro_sup", "lead upper arm", "lead forearm",
       "-y of the upper arm (its long axis) at the elbow; lead elbow straight",
       "neutral: thumb forward", "pronation (supination -)", -1.6, 1.6, "rad", -1},
      {"lead_wrist_deviation", "lead forearm", "lead hand", "-x of the forearm at the wrist",
       "hand in line with the forearm", "radial deviation (ulnar -)", -0.8, 0.7, "rad", -1},
      {"trail_shoulder_flex_ext", "torso", "trail upper arm",
       "+x of the torso at the trail shoulder centre", "arm at the side",
       "extension (flexion -)", -3.0, 1.0, "rad", 1},
      {"trail_shoulder_add_abd", "trail shoulder", "trail upper arm",
       "-z of the arm after flexion (mirrored)", "arm perpendicular to the chest when flexed",
       "abduction (adduction -)", -2.2, 2.0, "rad", -1},
      {"trail_elbow_flex_ext", "trail upper arm", "trail forearm", "+x of the upper arm at the elbow",
       "full extension", "extension (flexion -)", -2.6, 0.05, "rad", 1},
      {"trail_forearm_pro_sup", "trail elbow", "trail forearm",
       "+y of the forearm after elbow flexion (mirrored)", "neutral: thumb forward",
       "pronation (supination -)", -1.6, 1.6, "rad", 0},
      {"trail_wrist_deviation", "trail forearm", "trail hand", "-x of the forearm at the wrist",
       "hand in line with the forearm", "radial deviation (ulnar -)", -0.8, 0.7, "rad", -1},
      {"trail_wrist_flex_ext", "trail wrist", "trail hand",
       "-z of the hand after deviation (second axis)", "hand in line with the forearm",
       "extension (flexion -)", -1.4, 1.3, "rad", 0},
  }};
  return table;
}

std::array<PassiveCurve, kNumCoords> MuscleParams::defaultPassive() {
  // Table 3.2: theta1, theta2 (rad), k1 (N·m), k2, k3 (N·m), k4.
  const PassiveCurve trunk{-0.09, 0.09, 5.56, 1.97, 5.57, 2.01};
  const PassiveCurve shoulder_flex{-1.14, 1.27, 7.03, 2.31, 4.30, 1.65};
  const PassiveCurve shoulder_add{-1.35, 1.23, 3.22, 2.13, 4.38, 1.62};
  const PassiveCurve elbow{-2.01, 0.03, 0.39, 7.85, 3.55, 20.6};
  const PassiveCurve forearm{-1.24, 1.34, 3.21, 2.62, 2.22, 1.75};
  const PassiveCurve wrist_dev{-0.51, 0.42, 0.55, 5.81, 0.92, 10.4};
  const PassiveCurve wrist_flex{-1.12, 1.14, 1.01, 2.03, 1.74, 2.01};
  std::array<PassiveCurve, kNumCoords> p{};
  p[kPelvisRotation] = trunk;
  p[kTorsoRotation] = trunk;
  p[kLeadShoulderFlexExt] = p[kTrailShoulderFlexExt] = shoulder_flex;
  p[kLeadShoulderAddAbd] = p[kTrailShoulderAddAbd] = shoulder_add;
  p[kTrailElbowFlexExt] = elbow;
  p[kLeadForearmProSup] = p[kTrailForearmProSup] = forearm;
  p[kLeadWristUlnRad] = p[kTrailWristUlnRad] = wrist_dev;
  p[kTrailWristFlexExt] = wrist_flex;
  return p;
}

AddressPose table33Guess() {
  // Table 3.3, typical solution for a 46 in driver and a 4 in tee.
  AddressPose a;
  a.q[kPelvisRotation] = 0.09;
  a.q[kTorsoRotation] = 0.09;
  a.q[kLeadShoulderFlexExt] = -0.55;
  a.q[kTrailShoulderFlexExt] = -0.57;
  a.q[kLeadShoulderAddAbd] = -0.43;
  a.q[kTrailShoulderAddAbd] = -0.33;
  a.q[kTrailElbowFlexExt] = -0.37;
  a.q[kLeadForearmProSup] = 0.0;
  a.q[kTrailForearmProSup] = -1.11;
  a.q[kLeadWristUlnRad] = -0.26;
  a.q[kTrailWristUlnRad] = -0.19;
  a.q[kTrailWristFlexExt] = -0.09;
  a.lead_shoulder_offset_InTorso_m = {0.0, 0.010, 0.020};
  a.trail_shoulder_offset_InTorso_m = {0.020, -0.030, -0.020};
  a.pelvis_height_fraction = 0.5;
  return a;
}

}  // namespace golfdrive::golfer
