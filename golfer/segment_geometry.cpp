// The golfer's segments as capsules for the intersection check of thesis
// Sec. 3.5.3 item 2 (docs/golfer.md "Feasibility" lists the choices).
//
// Radii: de Leva's segment mass over its length is the cross-section of an
// equivalent cylinder at a tissue density of 1050 kg/m^3 (whole-body density
// of a lean adult, Dempster 1955: segments 1000-1110 kg/m^3). The limbs are
// circular; the pelvis and the torso are stadiums as wide as the hips
// (0.191 H, Drillis & Contini in Winter 2009 Fig. 4.1) with the same area,
// i.e. two capsules side by side (the pelvis: one capsule across the hips).
// Every radius is then scaled by FeasibilityOptions::segment_radius_scale
// (0.8): limbs taper toward their joints and soft tissue yields, so an arm
// resting on the chest is not an intersection.
//
// Legs are not modelled: a keep-out region of two straight legs per side,
// thigh and shank capsules (de Leva 1996 thigh 14.16 %, 422.2 mm; shank
// 4.33 %, 434.0 mm), from the hip joint centre (moving with the pelvis,
// 0.10 H apart, e.g. Bell et al. 1990 give about 17 cm in adult men) to the
// ankle fixed on the ground at the lateral malleolus height 0.039 H
// (Drillis & Contini) under the shoulders (a driver stance: feet shoulder
// width, biacromial 0.259 H); the knee lies on that line at the thigh's
// length fraction.
#include "golfer/segment_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "impact/impact.h"

namespace golfdrive::golfer {
namespace {

using SimTK::Vec3;

constexpr double kTissueDensity_kgpm3 = 1050.0;
constexpr double kDeLevaStature_m = 1.741;
constexpr double kHipWidthPerHeight = 0.191;         // Drillis & Contini
constexpr double kHipJointSeparationPerHeight = 0.10;
constexpr double kStanceWidthPerHeight = 0.259;      // ankles under the shoulders
constexpr double kAnkleHeightPerHeight = 0.039;      // lateral malleolus
// de Leva (1996) Table 4, males: thigh and shank mass fractions and lengths.
constexpr double kThighMassFraction = 0.1416, kThighLength_m = 0.4222;
constexpr double kShankMassFraction = 0.0433, kShankLength_m = 0.4340;

double circleRadius(double mass_kg, double length_m) {
  return std::sqrt(mass_kg / (kTissueDensity_kgpm3 * length_m) / SimTK::Pi);
}

// Half-width of the end circles' spacing and their radius for a stadium of
// total width W and area A: A = 2r(W - 2r) + pi r^2.
std::pair<double, double> stadium(double width_m, double area_m2) {
  const double a = SimTK::Pi - 4.0, b = 2.0 * width_m, c = -area_m2;
  const double disc = b * b - 4.0 * a * c;
  double r = disc > 0 ? (-b + std::sqrt(disc)) / (2.0 * a) : 0.5 * width_m;
  r = std::min(r, 0.5 * width_m);  // area above a circle of diameter W: a circle
  return {0.5 * width_m - r, r};
}

const SegmentInfo& find(const std::vector<SegmentInfo>& seg, const std::string& name) {
  for (const auto& s : seg)
    if (s.name == name) return s;
  throw std::logic_error("segment " + name);
}

struct Builder {
  SegmentGeometry geo;
  int part(const std::string& name) {
    for (int i = 0; i < int(geo.part_names.size()); ++i)
      if (geo.part_names[i] == name) return i;
    geo.part_names.push_back(name);
    return int(geo.part_names.size()) - 1;
  }
  void capsule(const std::string& name, int frame, const Vec3& a, const Vec3& b, double r) {
    geo.capsules.push_back({part(name), {frame, a, frame, a, 0.0}, {frame, b, frame, b, 0.0}, r});
  }
  void capsule(const std::string& name, const CapsuleEnd& a, const CapsuleEnd& b, double r) {
    geo.capsules.push_back({part(name), a, b, r});
  }
  void pair(const std::string& n1, const std::string& n2) {
    const int p1 = part(n1), p2 = part(n2);
    const int index = int(geo.pair_names.size());
    geo.pair_names.push_back(n1 + "/" + n2);
    for (int i = 0; i < int(geo.capsules.size()); ++i)
      for (int j = 0; j < int(geo.capsules.size()); ++j)
        if (geo.capsules[i].part == p1 && geo.capsules[j].part == p2)
          geo.capsule_pairs.push_back({i, j, index});
  }
};

void addTrunk(Builder& b, const GolferSystem::Impl& g, double scale) {
  const Anthropometry& a = g.params.body;
  const std::vector<SegmentInfo> seg = segments(a);
  const double H = a.height_m;
  const SegmentInfo& pelvis = find(seg, "pelvis");
  const SegmentInfo& torso = find(seg, "torso");
  const auto [pa, pr] = stadium(kHipWidthPerHeight * H,
                                pelvis.mass_kg / (kTissueDensity_kgpm3 * pelvis.length_m));
  b.capsule("pelvis", kFramePelvis, Vec3(-pa, 0, 0), Vec3(pa, 0, 0), scale * pr);
  const auto [ta, tr] = stadium(kHipWidthPerHeight * H,
                                torso.mass_kg / (kTissueDensity_kgpm3 * torso.length_m));
  const double L_t = torso.length_m;
  for (double side : {-1.0, 1.0})
    b.capsule("torso", kFrameTorso, Vec3(side * ta, 0, 0), Vec3(side * ta, L_t, 0), scale * tr);
  // Head and neck ride on the torso (no neck joint), from the suprasternal
  // notch to the vertex, as one circular capsule whose ends stay inside.
  const double L_h = 0.2429 * H / kDeLevaStature_m;  // de Leva VERT-CERV
  const double m_h = 0.0694 * a.mass_kg;
  const double rh = circleRadius(m_h, L_h);
  b.capsule("head", kFrameTorso, Vec3(0, L_t + rh, 0), Vec3(0, L_t + L_h - rh, 0), scale * rh);
}

void addArms(Builder& b, const GolferSystem::Impl& g, double scale) {
  const std::vector<SegmentInfo> seg = segments(g.params.body);
  struct Side {
    const char* name;
    int ua, fa, hand;
  };
  for (const Side& s : {Side{"lead", kFrameLeadUpperArm, kFrameLeadForearm, kFrameLeadHand},
                        Side{"trail", kFrameTrailUpperArm, kFrameTrailForearm, kFrameTrailHand}}) {
    const std::string n(s.name);
    for (const auto& [part, frame] : {std::pair<std::string, int>{"upper_arm", s.ua},
                                      {"forearm", s.fa}, {"hand", s.hand}}) {
      const SegmentInfo& si = find(seg, n + "_" + part);
      // Proximal joint at the frame origin, distal end at -L on y.
      b.capsule(n + "_" + part, frame, Vec3(0), Vec3(0, -si.length_m, 0),
                scale * circleRadius(si.mass_kg, si.length_m));
    }
  }
}

void addLegs(Builder& b, const GolferSystem::Impl& g, double scale) {
  const Anthropometry& a = g.params.body;
  const double H = a.height_m, k = H / kDeLevaStature_m;
  const double L_pel = find(segments(a), "pelvis").length_m;
  const double L_thigh = kThighLength_m * k, L_shank = kShankLength_m * k;
  const double f = L_thigh / (L_thigh + L_shank);
  const double r_thigh = scale * circleRadius(kThighMassFraction * a.mass_kg, L_thigh);
  const double r_shank = scale * circleRadius(kShankMassFraction * a.mass_kg, L_shank);
  for (double side : {1.0, -1.0}) {  // lead (+X, toward the target) first
    const std::string n = side > 0 ? "lead" : "trail";
    const Vec3 hip_P(side * 0.5 * kHipJointSeparationPerHeight * H, -0.5 * L_pel, 0);
    const Vec3 ankle_G(side * 0.5 * kStanceWidthPerHeight * H, kAnkleHeightPerHeight * H, 0);
    const CapsuleEnd hip{kFramePelvis, hip_P, kFramePelvis, hip_P, 0.0};
    const CapsuleEnd knee{kFramePelvis, hip_P, kFrameGround, ankle_G, f};
    const CapsuleEnd ankle{kFrameGround, ankle_G, kFrameGround, ankle_G, 0.0};
    b.capsule(n + "_thigh", hip, knee, r_thigh);
    b.capsule(n + "_shank", knee, ankle, r_shank);
  }
}

void addShaft(Builder& b, const GolferSystem::Impl& g, const FeasibilityOptions& o) {
  // From the trail grip point (the part above is inside the hands) to where
  // the shaft axis leaves the hosel; straight (for a bending shaft: its chord).
  const SimTK::Vec3 p_tip_H = toSimTK(impact::defaultDriverHead().p_HShaftTip_InH);
  b.capsule("shaft", {kFrameClubGrip, g.club.X_GripBody_TrailGrip.p(), kFrameClubGrip,
                      g.club.X_GripBody_TrailGrip.p(), 0.0},
            {kFrameClubHead, g.club.X_HeadBody_H * p_tip_H, kFrameClubHead,
             g.club.X_HeadBody_H * p_tip_H, 0.0},
            o.shaft_radius_m);
}

// Points on the clubhead's outline in H (x toward the target, y up, z toward
// the toe at square address): the face centre, the face's low edge and its
// heel and toe ends (on the lofted face plane), and the sole, which lies half
// a face height below the face centre (RigidClub soles the head there),
// at mid-depth and at the back.
std::vector<Vec3> headPoints_H(const FeasibilityOptions& o) {
  const double tan_loft = std::tan(impact::defaultDriverHead().loft_rad);
  const double w = o.face_half_width_m, h = o.face_half_height_m, d = o.head_depth_m;
  const auto face = [&](double y, double z) { return Vec3(-y * tan_loft, y, z); };
  return {face(0, 0),          face(-h, 0),           face(-0.6 * h, 0.8 * w),
          face(-0.6 * h, -0.8 * w), Vec3(-0.5 * d, -h, 0), Vec3(-0.5 * d, -h, 0.6 * w),
          Vec3(-0.5 * d, -h, -0.6 * w), Vec3(-d, -0.5 * h, 0)};
}

}  // namespace

SegmentGeometry segmentGeometry(const GolferSystem::Impl& g, const FeasibilityOptions& o) {
  Builder b;
  const double s = o.segment_radius_scale;
  addTrunk(b, g, s);
  addArms(b, g, s);
  addLegs(b, g, s);
  addShaft(b, g, o);
  // Monitored pairs: every pair of parts that are neither joined in the
  // chain (pelvis-torso-head, torso-upper arms, each arm's own segments, the
  // legs with the pelvis, the club with the hands) nor in the grip group:
  // both hands hold the grip 60 mm apart, the trail palm over the lead
  // thumb, so the hands and the forearms' wrist ends touch by design
  // (measured at address: trail forearm into the lead hand by 26 mm) and
  // roll over each other through impact. An arm's own segments and the
  // grip group are bounded by the joint ranges instead; the shaft leaves
  // the trail hand within a hand's length of the forearms.
  const char* sides[] = {"lead", "trail"};
  for (const char* arm : {"forearm", "hand"})
    for (const char* s1 : sides) {
      const std::string seg = std::string(s1) + "_" + arm;
      for (const char* body : {"torso", "head", "pelvis"}) b.pair(seg, body);
      for (const char* s2 : sides)
        for (const char* leg : {"_thigh", "_shank"}) b.pair(seg, std::string(s2) + leg);
    }
  for (const char* s1 : sides) {
    const std::string ua = std::string(s1) + "_upper_arm";
    b.pair(ua, "head");
    b.pair(ua, "pelvis");
  }
  b.pair("lead_upper_arm", "trail_upper_arm");
  b.pair("lead_upper_arm", "trail_forearm");
  b.pair("lead_upper_arm", "trail_hand");
  b.pair("trail_upper_arm", "lead_forearm");
  b.pair("trail_upper_arm", "lead_hand");
  for (const char* body : {"torso", "head", "pelvis", "lead_upper_arm", "trail_upper_arm",
                           "lead_thigh", "lead_shank", "trail_thigh", "trail_shank"})
    b.pair("shaft", body);
  b.geo.p_HeadBody_points.clear();
  for (const Vec3& p : headPoints_H(o)) b.geo.p_HeadBody_points.push_back(g.club.X_HeadBody_H * p);
  return b.geo;
}

std::array<const SimTK::MobilizedBody*, kNumGeomFrames> geomBodies(const GolferSystem::Impl& g) {
  return {&g.matter.getGround(), &g.bodies[kPelvis], &g.bodies[kTorso],
          &g.bodies[kLeadUpperArm], &g.bodies[kLeadForearm], &g.bodies[kLeadHand],
          &g.bodies[kTrailUpperArm], &g.bodies[kTrailForearm], &g.bodies[kTrailHand],
          &g.club.grip, &g.club.head};
}

double segmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = SimTK::dot(d1, d1), e = SimTK::dot(d2, d2), f = SimTK::dot(d2, r);
  constexpr double eps = 1e-18;
  double s = 0.0, t = 0.0;
  if (a <= eps && e <= eps) return (p0 - q0).norm();
  if (a <= eps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = SimTK::dot(d1, r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = SimTK::dot(d1, d2), denom = a * e - b * b;
      s = denom > eps * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

}  // namespace golfdrive::golfer
