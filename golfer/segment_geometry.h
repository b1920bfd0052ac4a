#pragma once
// Internal to golfer/: the body as capsules (line segment + radius) for the
// segment-intersection check of thesis Sec. 3.5.3 item 2, the clubhead's
// outline points for the ground check (item 3), and the closest-distance
// routines both use. Built once per FeasibilityMonitor; evaluated per step.
#include <string>
#include <vector>

#include "golfer/system_impl.h"

namespace golfdrive::golfer {

/// The frames capsule end points are fixed in (one body transform each per step).
enum GeomFrame : int {
  kFrameGround = 0, kFramePelvis, kFrameTorso, kFrameLeadUpperArm, kFrameLeadForearm,
  kFrameLeadHand, kFrameTrailUpperArm, kFrameTrailForearm, kFrameTrailHand, kFrameClubGrip,
  kFrameClubHead, kNumGeomFrames
};

/// A capsule end: (1 - w) * (point p1 fixed in frame1) + w * (point p2 fixed in frame2).
/// w = 0 for every end except the knees, which lie on the line from the hip
/// (moving with the pelvis) to the ankle (fixed on the ground).
struct CapsuleEnd {
  int frame1 = kFrameGround;
  SimTK::Vec3 p1{0};
  int frame2 = kFrameGround;
  SimTK::Vec3 p2{0};
  double w = 0.0;
};

struct Capsule {
  int part;  ///< index into SegmentGeometry::part_names
  CapsuleEnd a, b;
  double radius_m;
};

/// Two capsules whose clearance feeds one monitored part pair.
struct CapsulePair {
  int c1, c2, pair;
};

struct SegmentGeometry {
  std::vector<std::string> part_names;
  std::vector<Capsule> capsules;
  std::vector<std::string> pair_names;     ///< "lead_forearm/torso", ...
  std::vector<CapsulePair> capsule_pairs;  ///< sorted by pair
  std::vector<SimTK::Vec3> p_HeadBody_points;  ///< clubhead outline, head-body frame
};

SegmentGeometry segmentGeometry(const GolferSystem::Impl& g, const FeasibilityOptions& o);
/// The body behind each GeomFrame (Ground for kFrameGround).
std::array<const SimTK::MobilizedBody*, kNumGeomFrames> geomBodies(const GolferSystem::Impl& g);

/// Least distance between the segments [p0, p1] and [q0, q1] (Ericson,
/// Real-Time Collision Detection, 2005, Sec. 5.1.9), degenerate segments allowed.
double segmentDistance(const SimTK::Vec3& p0, const SimTK::Vec3& p1, const SimTK::Vec3& q0,
                       const SimTK::Vec3& q1);

}  // namespace golfdrive::golfer
