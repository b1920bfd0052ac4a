// The clubface geometry (impact.h, "Face surface"): a torus whose roll
// circle (radius R_R, centre −R_R·n) is revolved about the axis through
// a = −R_B·n parallel to t_up. Its tube-centre circle has radius
// ρ = R_B − R_R about a in the n–t_toe plane; every surface normal passes
// through that circle, which gives the contact point in closed form
// (Danaei et al. 2020 use this torus; Petersen & McPhee 2009 the same
// closest-point contact on an ellipsoid).
#include "impact/face.h"

#include <cmath>

namespace golfdrive::impact::detail {

Rotation faceFrameInH(double loft_rad, double face_angle_rad) {
  const double cl = std::cos(loft_rad), sl = std::sin(loft_rad);
  const double cf = std::cos(face_angle_rad), sf = std::sin(face_angle_rad);
  Rotation R;
  R.x = {cl * cf, sl, cl * sf};    // n (impact.h)
  R.z = {-sf, 0.0, cf};            // t_toe, horizontal at address
  R.y = cross(R.z, R.x);           // t_up = t_toe × n
  return R;
}

namespace {

// Local frame at the surface point over tube-centre direction (cos φ, sin φ)
// in the (n, t_toe) plane and normal n_P.
FacePoint pointFrom(double cos_phi, double sin_phi, const Vec3& k_InF, const Vec3& n_InF,
                    double roll_radius_m) {
  FacePoint f;
  f.n_InF = n_InF;
  f.p_FP_InF = k_InF + n_InF * roll_radius_m;
  f.t_toe_InF = {-sin_phi, 0.0, cos_phi};    // along increasing φ
  f.t_up_InF = cross(f.t_toe_InF, n_InF);    // as t_up = t_toe × n at the centre
  return f;
}

}  // namespace

FacePoint contactFromBallCentre(const Clubhead& head, const Vec3& c) {
  const double R_B = head.bulge_radius_m, R_R = head.roll_radius_m;
  const double rho = R_B - R_R;
  // Ball centre relative to the revolution axis, in the (n, t_toe) plane.
  const double qn = c.x + R_B, qw = c.z;
  const double q = std::sqrt(qn * qn + qw * qw);  // no overflow at these scales
  const double cos_phi = qn / q, sin_phi = qw / q;
  const Vec3 k{-R_B + rho * cos_phi, 0.0, rho * sin_phi};  // nearest tube-centre point
  const Vec3 n = normalizedOrZero(c - k);
  return pointFrom(cos_phi, sin_phi, k, n, R_R);
}

FacePoint facePointAt(const Clubhead& head, double toe_m, double up_m) {
  const double R_B = head.bulge_radius_m, R_R = head.roll_radius_m;
  const double sin_t = up_m / R_R, cos_t = std::sqrt(1.0 - sin_t * sin_t);
  const double s = R_B - R_R + R_R * cos_t;  // distance from the revolution axis
  const double sin_phi = toe_m / s, cos_phi = std::sqrt(1.0 - sin_phi * sin_phi);
  const Vec3 k{-R_B + (R_B - R_R) * cos_phi, 0.0, (R_B - R_R) * sin_phi};
  const Vec3 n{cos_t * cos_phi, sin_t, cos_t * sin_phi};
  return pointFrom(cos_phi, sin_phi, k, n, R_R);
}

GroundContact groundContact(const Clubhead& head, const Rotation& R_GH, const Vec3& p_GFaceCentre,
                            const Vec3& p_GBallCentre, double ball_radius_m) {
  const Rotation R_HF = faceFrameInH(head.loft_rad, head.face_angle_rad);
  Rotation R_GF;
  R_GF.x = R_GH.apply(R_HF.x);
  R_GF.y = R_GH.apply(R_HF.y);
  R_GF.z = R_GH.apply(R_HF.z);
  const Vec3 c_InF = R_GF.applyTranspose(p_GBallCentre - p_GFaceCentre);
  const FacePoint fp = contactFromBallCentre(head, c_InF);
  GroundContact g;
  FaceContact& c = g.contact;
  c.toe_m = fp.p_FP_InF.z;
  c.up_m = fp.p_FP_InF.y;
  c.p_GContact = p_GFaceCentre + R_GF.apply(fp.p_FP_InF);
  c.n_InG = R_GF.apply(fp.n_InF);
  // Signed: negative when the ball centre is inside the face surface.
  c.gap_m = dot(c_InF - fp.p_FP_InF, fp.n_InF) - ball_radius_m;
  c.on_face = insideOutline(head, c.toe_m, c.up_m);
  g.t_up_InG = R_GF.apply(fp.t_up_InF);
  g.t_toe_InG = R_GF.apply(fp.t_toe_InF);
  return g;
}

bool insideOutline(const Clubhead& head, double toe_m, double up_m) {
  const double a = toe_m / head.face_half_width_m, b = up_m / head.face_half_height_m;
  return a * a + b * b <= 1.0;
}

}  // namespace golfdrive::impact::detail

namespace golfdrive::impact {

FaceContact faceContact(const Clubhead& head, const Rotation& R_GH, const Vec3& p_GFaceCentre,
                        const Vec3& p_GBallCentre, double ball_radius_m) {
  return detail::groundContact(head, R_GH, p_GFaceCentre, p_GBallCentre, ball_radius_m).contact;
}

Vec3 faceCentreNormal(const Clubhead& head, const Rotation& R_GH) {
  return R_GH.apply(detail::faceFrameInH(head.loft_rad, head.face_angle_rad).x);
}

}  // namespace golfdrive::impact
