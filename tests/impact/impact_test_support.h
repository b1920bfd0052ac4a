#pragma once
// Shared helpers of the impact tests: deliveries in golf units, and the
// momenta and kinetic energy of ball + head before and after an impact.
#include "core/units.h"
#include "impact/impact.h"

namespace golfdrive::impact::testing {

inline Delivery delivery(double speed_mph, double loft_deg, double attack_deg = 0.0,
                         double path_deg = 0.0, double face_deg = 0.0, double toe_mm = 0.0,
                         double up_mm = 0.0) {
  Delivery d;
  d.clubhead_speed_mps = units::mphToMps(speed_mph);
  d.dynamic_loft_rad = units::degToRad(loft_deg);
  d.attack_angle_rad = units::degToRad(attack_deg);
  d.path_rad = units::degToRad(path_deg);
  d.face_angle_rad = units::degToRad(face_deg);
  d.toe_m = units::mmToM(toe_mm);
  d.up_m = units::mmToM(up_mm);
  return d;
}

/// Inertia tensor of the head about its CG in Ground.
inline Vec3 headInertiaTimes(const Clubhead& h, const Rotation& R_GH, const Vec3& w_InG) {
  const Vec3 w = R_GH.applyTranspose(w_InG);
  const InertiaTensor& I = h.inertia_about_cg_InH;
  const Vec3 Iw{I.xx * w.x + I.xy * w.y + I.xz * w.z, I.xy * w.x + I.yy * w.y + I.yz * w.z,
                I.xz * w.x + I.yz * w.y + I.zz * w.z};
  return R_GH.apply(Iw);
}

struct Momenta {
  Vec3 linear, angular;  // angular about the global origin
  double energy_J;
};

/// Ball + head momenta and energy, from the ball's centre of mass p_GBallCm,
/// its velocity and spin, and the head's CG state (mass M incl. any added mass).
inline Momenta momenta(const Clubhead& h, double M, const Ball& b, const Vec3& p_GBallCm,
                       const Vec3& v_b, const Vec3& w_b, const HeadState& s, const Vec3& V,
                       const Vec3& W) {
  const Vec3 IW = headInertiaTimes(h, s.R_GH, W);
  Momenta p;
  p.linear = v_b * b.mass_kg + V * M;
  p.angular = cross(p_GBallCm, v_b * b.mass_kg) + w_b * b.inertiaOrSolidSphere_kgm2() + cross(s.p_GCg, V * M) + IW;
  p.energy_J = 0.5 * b.mass_kg * dot(v_b, v_b) + 0.5 * b.inertiaOrSolidSphere_kgm2() * dot(w_b, w_b) +
               0.5 * M * dot(V, V) + 0.5 * dot(W, IW);
  return p;
}

}  // namespace golfdrive::impact::testing
