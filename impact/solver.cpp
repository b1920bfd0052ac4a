// The impulse–momentum impact of Petersen & McPhee (2009) on the torus face
// of Danaei et al. (2020) (thesis Section 3.3; equations as in Penner 2001).
//
// Ball (m, I_b, at rest) and head (M, I_c about its CG G, CG velocity V,
// angular velocity Ω). P is the face point whose normal n passes through
// the ball centre; r_c = P − G, r_b = P − c (c the ball's centre of mass).
// An impulse J on the ball and −J on the head, both at P:
//   m Δv_b = J,  I_b Δω_b = r_b × J,  M ΔV = −J,  I_c ΔΩ = −r_c × J,
// so the relative contact velocity u = (v_b + ω_b × r_b) − (V + Ω × r_c)
// changes by Δu = K J with
//   K = (1/m + 1/M)·1 + [r_b]×ᵀ I_b⁻¹ [r_b]× + [r_c]×ᵀ I_c⁻¹ [r_c]×.
// Closure: normal restitution and no slip at separation,
// u⁺ = −e (n·u⁻) n, J = K⁻¹ (u⁺ − u⁻). When that J leaves the friction
// cone (|J_t| > μ J_n) the ball slides throughout: J = J_n (n − μ ŝ) with ŝ
// the initial slip direction and J_n from the same normal restitution.
// Because both impulses act at the same point, linear and angular momentum
// of ball + head are conserved exactly.
#include <cmath>
#include <cstdio>
#include <string>

#include "core/input_error.h"
#include "impact/face.h"
#include "impact/mat33.h"
#include "impact/solver.h"

namespace golfdrive::impact::detail {
namespace {

// A number for a message: up to 4 significant digits.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

Mat33 rotationMatrix(const Rotation& R) { return fromColumns(R.x, R.y, R.z); }

Mat33 inertiaMatrix(const InertiaTensor& I) {
  Mat33 a;
  a.m[0][0] = I.xx; a.m[1][1] = I.yy; a.m[2][2] = I.zz;
  a.m[0][1] = a.m[1][0] = I.xy;
  a.m[0][2] = a.m[2][0] = I.xz;
  a.m[1][2] = a.m[2][1] = I.yz;
  return a;
}

void checkRotation(const Rotation& R) {
  // 1e-6: a rotation integrated by a multibody code stays orthonormal to
  // round-off; anything coarser is a wrong input, not drift.
  const double tol = 1e-6;
  const bool ok = std::abs(dot(R.x, R.x) - 1.0) < tol && std::abs(dot(R.y, R.y) - 1.0) < tol &&
                  std::abs(dot(R.z, R.z) - 1.0) < tol && std::abs(dot(R.x, R.y)) < tol &&
                  std::abs(dot(R.x, R.z)) < tol && std::abs(dot(R.y, R.z)) < tol &&
                  std::abs(dot(cross(R.x, R.y), R.z) - 1.0) < tol;
  if (!ok) throw InputError("head_state.R_GH is not a proper rotation (orthonormal, det +1)");
}

void checkFinite(const ImpactInput& in) {
  const auto& s = in.head_state;
  if (!isFinite(s.p_GCg) || !isFinite(s.v_GCg_InG) || !isFinite(s.w_GH_InG) ||
      !isFinite(in.p_GBallCentre))
    throw InputError("impact input: head state and ball position must be finite");
}

// The contact point and its frame in Ground; fills the geometric part of r.
struct Contact {
  Vec3 p_GP, n, t_up, t_toe;
};

Contact locateContact(const ImpactInput& in, ImpactResult& r) {
  const Vec3 p_GFc = in.head_state.p_GCg - in.head_state.R_GH.apply(in.head.p_HCg_InH);
  const GroundContact g =
      groundContact(in.head, in.head_state.R_GH, p_GFc, in.p_GBallCentre, in.ball.radius_m());
  const FaceContact& fc = g.contact;
  r.toe_m = fc.toe_m;
  r.up_m = fc.up_m;
  r.p_GContact = fc.p_GContact;
  r.n_contact_InG = fc.n_InG;
  r.contact_gap_m = fc.gap_m;
  r.on_face = fc.on_face;
  return {fc.p_GContact, fc.n_InG, g.t_up_InG, g.t_toe_InG};
}

// Coulomb sliding with the initial slip direction ŝ (tangential part of u⁻);
// with no initial slip, against the tangential impulse no-slip asked for.
Vec3 slidingImpulse(const Mat33& K, const Vec3& n, const Vec3& u_minus, const Vec3& J_noslip,
                    double e, double mu) {
  const double u_n = dot(n, u_minus);
  const Vec3 u_t = u_minus - n * u_n;
  Vec3 s = normalizedOrZero(u_t);
  if (norm(u_t) < 1e-12 * std::abs(u_n)) s = -normalizedOrZero(J_noslip - n * dot(n, J_noslip));
  const Vec3 d = n - s * mu;
  // K is positive definite, so n·K·n > 0; a large μ with strong coupling
  // can still make n·K·d ≤ 0, where constant-direction Coulomb sliding with
  // Newton restitution has no solution (a known limit of the closure).
  const double denominator = dot(n, K * d);
  if (!(denominator > 0.0))
    throw InputError("impact: no sliding solution for friction_coefficient " + num(mu) +
                     " at this strike (n·K·(n − μ ŝ) ≤ 0); use a lower friction coefficient");
  return d * (-(1.0 + e) * u_n / denominator);
}

// The contact-space inverse mass K of the header comment (Δu = K J).
Mat33 contactMatrix(double m, double I_b, double M, const Mat33& Ic_inv, const Vec3& r_b,
                    const Vec3& r_c) {
  const Mat33 Xb = crossMatrix(r_b), Xc = crossMatrix(r_c);
  return Mat33::identity(1.0 / m + 1.0 / M) + Xb.transpose() * Xb * (1.0 / I_b) +
         Xc.transpose() * Ic_inv * Xc;
}

// The closure: no slip with normal restitution, or sliding when that
// impulse leaves the friction cone.
Vec3 closureImpulse(const Mat33& K, const Vec3& n, const Vec3& u_minus, double e, double mu,
                    bool& sliding) {
  const double u_n = dot(n, u_minus);
  const Vec3 u_plus = n * (-e * u_n);
  const Vec3 J = K.inverse() * (u_plus - u_minus);
  const double J_n = dot(n, J);
  sliding = norm(J - n * J_n) > mu * J_n;
  return sliding ? slidingImpulse(K, n, u_minus, J, e, mu) : J;
}

double corAt(const Clubhead& head, double toe_m, double up_m) {
  return head.cor_at_centre - head.cor_falloff_toe_per_m2 * toe_m * toe_m -
         head.cor_falloff_up_per_m2 * up_m * up_m;
}

}  // namespace

ImpactResult solveImpulseMomentum(const ImpactInput& in, const ImpactModel& model) {
  checkFinite(in);
  checkRotation(in.head_state.R_GH);
  ImpactResult r;
  const Contact c = locateContact(in, r);
  if (!(std::abs(r.contact_gap_m) <= in.max_contact_gap_m))
    throw InputError("impact input: the ball centre is " + num(r.contact_gap_m * 1e3) +
                     " mm from first contact with the face (accepted: within " +
                     num(in.max_contact_gap_m * 1e3) + " mm)");
  if (!r.on_face) return r;  // reported, not computed as a hit

  const Clubhead& head = in.head;
  const HeadState& s = in.head_state;
  const ImpactAdjustments& adj = model.adjustments;
  const double m = in.ball.mass_kg, I_b = in.ball.inertiaOrSolidSphere_kgm2();
  const double M = head.mass_kg + adj.added_head_mass_kg;
  r.effective_head_mass_kg = M;

  // Danaei et al.'s ball-centre offset, along the local face directions.
  const Vec3 p_GBallCm =
      in.p_GBallCentre + c.t_up * adj.ball_centre_offset_up_m + c.t_toe * adj.ball_centre_offset_toe_m;
  r.p_GBallCm = p_GBallCm;
  const Vec3 r_b = c.p_GP - p_GBallCm;
  const Vec3 r_c = c.p_GP - s.p_GCg;

  const Mat33 R = rotationMatrix(s.R_GH);
  const Mat33 Ic_inv = R * inertiaMatrix(head.inertia_about_cg_InH).inverse() * R.transpose();
  const Mat33 K = contactMatrix(m, I_b, M, Ic_inv, r_b, r_c);

  // Relative velocity of the contact points before impact (ball at rest).
  const Vec3 u_minus = -(s.v_GCg_InG + cross(s.w_GH_InG, r_c));
  const double u_n = dot(c.n, u_minus);
  if (!(u_n < 0.0))
    throw InputError("impact input: the face is not moving toward the ball (normal approach "
                     "speed " + num(-u_n) + " m/s)");
  r.cor = corAt(head, r.toe_m, r.up_m);
  const Vec3 J = closureImpulse(K, c.n, u_minus, r.cor, head.friction_coefficient, r.sliding);

  r.impulse_on_ball_InG = J;
  r.ball_velocity_InG = J / m;
  r.ball_spin_InG = cross(r_b, J) / I_b;
  r.launch = launchConditionsFromVectors({r.ball_velocity_InG, r.ball_spin_InG});
  r.head_v_GCg_after_InG = s.v_GCg_InG - J / M;
  r.head_w_GH_after_InG = s.w_GH_InG - Ic_inv * cross(r_c, J);
  return r;
}

}  // namespace golfdrive::impact::detail
