#pragma once
/// @file
/// The golfer's 13 joint coordinates (thesis Sec. 3.1, Table 3.1): their
/// order in every q/u array, names, axes and sign conventions (also
/// docs/golfer.md), and the default ranges of motion.

#include <array>
#include <string>
#include <utility>

namespace golfdrive::golfer {

/// The 13 joint coordinates, in the order of every q/u array here.
enum Coord : int {
  kPelvisX = 0,            ///< pelvis translation along +X, m
  kPelvisRotation,         ///< about +Y through the pelvis centroid; + toward target
  kTorsoRotation,          ///< about the tilted torso long axis; + toward target
  kLeadShoulderFlexExt,    ///< + extension, - flexion
  kLeadShoulderAddAbd,     ///< + abduction, - adduction
  kLeadForearmProSup,      ///< + pronation, - supination
  kLeadWristUlnRad,        ///< + radial deviation (cocking), - ulnar
  kTrailShoulderFlexExt,
  kTrailShoulderAddAbd,
  kTrailElbowFlexExt,      ///< + extension (0 = straight), - flexion
  kTrailForearmProSup,     ///< passive
  kTrailWristUlnRad,
  kTrailWristFlexExt,      ///< passive; + extension, - flexion
  kNumCoords
};

/// One row of the joint convention table.
struct JointInfo {
  const char* name;        ///< also the CSV column stem
  const char* parent;      ///< parent segment
  const char* child;       ///< moving segment
  const char* axis;        ///< axis and point, in the parent frame at zero pose
  const char* zero_pose;   ///< what q = 0 looks like
  const char* positive;    ///< anatomical meaning of q > 0
  double min, max;         ///< range of motion (m or rad), used as address bounds
  const char* unit;        ///< "m" or "rad"
  /// Direction (+1/-1) the downswing generator drives q; the backswing
  /// generator drives the other way. 0: purely passive joint.
  int downswing_sign;
};

/// The joint convention table (consistent with Fig. 4.8's caption, Table
/// 3.2's breakpoints and Table 3.3's address values).
const std::array<JointInfo, kNumCoords>& jointTable();

/// The default joint range-of-motion limits (rad; m for the pelvis slider),
/// with sources in golfer/feasibility.cpp and docs.
std::array<std::pair<double, double>, kNumCoords> rangeOfMotion();

}  // namespace golfdrive::golfer
