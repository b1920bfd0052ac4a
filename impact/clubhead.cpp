// The default driver head and the physical checks of a head and a ball
// (impact.h). The default values and their sources are the member
// initialisers of Clubhead and Ball in impact.h (one place).
#include <cmath>
#include <sstream>

#include "core/input_error.h"
#include "core/units.h"
#include "impact/impact.h"
#include "impact/mat33.h"

namespace golfdrive::impact {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

bool within(double v, double lo, double hi) { return v >= lo && v <= hi; }  // false for NaN

// A field's accepted range. Checked as a table so that the passing path
// (every impact() call) builds no strings.
struct RangeCheck {
  const char* field;
  double value, lo, hi;
  const char* unit;
};

template <size_t N>
const RangeCheck* firstOutOfRange(const RangeCheck (&checks)[N]) {
  for (const RangeCheck& c : checks)
    if (!within(c.value, c.lo, c.hi)) return &c;
  return nullptr;
}

ParameterProblem describe(const RangeCheck& c) {
  const std::string unit = *c.unit ? std::string(" ") + c.unit : "";
  return {c.field, "= " + num(c.value) + unit + " is outside [" + num(c.lo) + ", " + num(c.hi) +
                       "]" + unit};
}

// All principal minors of a symmetric matrix ≥ −tol·scale^k (positive
// semidefinite up to round-off); no eigenvalues needed on the hot path.
bool semidefinite(const detail::Mat33& a, double scale, double tol) {
  const double s1 = tol * scale, s2 = tol * scale * scale, s3 = tol * scale * scale * scale;
  const auto& m = a.m;
  return m[0][0] >= -s1 && m[1][1] >= -s1 && m[2][2] >= -s1 &&
         m[0][0] * m[1][1] - m[0][1] * m[0][1] >= -s2 &&
         m[0][0] * m[2][2] - m[0][2] * m[0][2] >= -s2 &&
         m[1][1] * m[2][2] - m[1][2] * m[1][2] >= -s2 && a.determinant() >= -s3;
}

// Principal moments must be positive and each no larger than the sum of the
// other two (a real mass distribution: I1 + I2 − I3 = 2∫x3² dm ≥ 0), i.e.
// I positive definite and the second-moment matrix tr(I)/2·1 − I positive
// semidefinite.
ParameterProblem inertiaProblem(const InertiaTensor& I) {
  const double v[6] = {I.xx, I.yy, I.zz, I.xy, I.xz, I.yz};
  for (double x : v)
    if (!std::isfinite(x)) return {"inertia_about_cg_InH", "has a non-finite entry"};
  detail::Mat33 a;
  a.m[0][0] = I.xx; a.m[1][1] = I.yy; a.m[2][2] = I.zz;
  a.m[0][1] = a.m[1][0] = I.xy;
  a.m[0][2] = a.m[2][0] = I.xz;
  a.m[1][2] = a.m[2][1] = I.yz;
  const double trace = I.xx + I.yy + I.zz;
  // Sylvester: leading minors > 0. 1e-12 kg·m² = 1e-5 g·cm²: far below
  // any real head, above round-off.
  const bool positive = I.xx > 1e-12 && I.xx * I.yy - I.xy * I.xy > 1e-24 && a.determinant() > 1e-36;
  const detail::Mat33 second_moments = detail::Mat33::identity(0.5 * trace) + a * -1.0;
  const bool triangle = semidefinite(second_moments, trace, 1e-12);
  if (positive && triangle) return {};
  double l0, l1, l2;
  detail::symmetricEigenvalues(a, l0, l1, l2);
  const std::string moments = "principal moments " + num(l0 * 1e7) + ", " + num(l1 * 1e7) +
                              ", " + num(l2 * 1e7) + " g·cm²";
  if (!positive) return {"inertia_about_cg_InH", "is not positive definite (" + moments + ")"};
  return {"inertia_about_cg_InH",
          "violates the triangle inequality: the largest principal moment exceeds the sum "
          "of the other two (" + moments + ")"};
}

ParameterProblem faceFitProblem(const Clubhead& h) {
  // The outline must lie on one sheet of the torus: at the top and bottom
  // of the face the distance from the revolution axis must still exceed the
  // half width (see the face parametrisation in face.cpp).
  const double sin_t = h.face_half_height_m / h.roll_radius_m;
  const double s = h.bulge_radius_m - h.roll_radius_m + h.roll_radius_m * std::sqrt(1.0 - sin_t * sin_t);
  if (!(s > h.face_half_width_m))
    return {"face_half_width_m", "does not fit on the torus face of these bulge and roll radii"};
  return {};
}

ParameterProblem corEdgeProblem(const Clubhead& h) {
  // The fall-off is largest at the ends of the outline's axes.
  const double w = h.face_half_width_m, t = h.face_half_height_m;
  const double drop_toe = h.cor_falloff_toe_per_m2 * w * w, drop_up = h.cor_falloff_up_per_m2 * t * t;
  const double lowest = h.cor_at_centre - std::max(drop_toe, drop_up);
  if (lowest < 0.0)
    return {drop_toe >= drop_up ? "cor_falloff_toe_per_m2" : "cor_falloff_up_per_m2",
            "makes the COR negative at the edge of the face (" + num(lowest) + ")"};
  return {};
}

}  // namespace

Clubhead defaultDriverHead() { return Clubhead{}; }

ParameterProblem findClubheadProblem(const Clubhead& h) {
  using units::degToRad;
  using units::mmToM;
  const RangeCheck ranges[] = {
      {"mass_kg", h.mass_kg, 1e-3, 1.0, "kg"},
      {"loft_rad", h.loft_rad, 0.0, degToRad(70.0), "rad"},
      {"lie_rad", h.lie_rad, degToRad(30.0), degToRad(90.0), "rad"},
      {"face_angle_rad", h.face_angle_rad, degToRad(-30.0), degToRad(30.0), "rad"},
      {"bulge_radius_m", h.bulge_radius_m, 0.05, 1e5, "m"},
      {"roll_radius_m", h.roll_radius_m, 0.05, 1e5, "m"},
      {"face_half_width_m", h.face_half_width_m, mmToM(5.0), mmToM(100.0), "m"},
      {"face_half_height_m", h.face_half_height_m, mmToM(5.0), mmToM(60.0), "m"},
      {"cor_at_centre", h.cor_at_centre, 0.0, 1.0, ""},
      {"cor_falloff_toe_per_m2", h.cor_falloff_toe_per_m2, 0.0, 1e4, "1/m²"},
      {"cor_falloff_up_per_m2", h.cor_falloff_up_per_m2, 0.0, 1e4, "1/m²"},
      {"friction_coefficient", h.friction_coefficient, 0.0, 2.0, ""},
  };
  if (const RangeCheck* c = firstOutOfRange(ranges)) return describe(*c);
  if (!isFinite(h.p_HCg_InH) || norm(h.p_HCg_InH) > 0.2)
    return {"p_HCg_InH", "must be finite and within 0.2 m of the face centre"};
  if (!isFinite(h.p_HShaftTip_InH) || norm(h.p_HShaftTip_InH) > 0.3)
    return {"p_HShaftTip_InH", "must be finite and within 0.3 m of the face centre"};
  if (auto p = inertiaProblem(h.inertia_about_cg_InH); !p.field.empty()) return p;
  if (auto p = faceFitProblem(h); !p.field.empty()) return p;
  return corEdgeProblem(h);
}

void validateClubhead(const Clubhead& head) {
  const auto p = findClubheadProblem(head);
  if (!p.field.empty()) throw InputError("clubhead " + p.field + " " + p.message);
}

void validateBall(const Ball& ball) {
  const auto p = findBallProblem(ball);
  if (!p.field.empty()) throw InputError("ball " + p.field + " " + p.message);
}

}  // namespace golfdrive::impact
