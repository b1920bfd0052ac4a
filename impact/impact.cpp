// impact() and the delivery-number form (impact.h).
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/input_error.h"
#include "impact/face.h"
#include "impact/impact.h"

namespace golfdrive::impact {
namespace {

// R_GF for a face normal with azimuth `face_angle` (+ right) and elevation
// `dynamic_loft`, toe line horizontal: the construction of faceFrameInH in
// Ground instead of H.
Rotation deliveredFaceFrame(double dynamic_loft_rad, double face_angle_rad) {
  return detail::faceFrameInH(dynamic_loft_rad, face_angle_rad);
}

// A·Bᵀ for rotations given by their columns: the columns of R_GH = R_GF R_FH.
Rotation timesTranspose(const Rotation& A, const Rotation& B) {
  Rotation C;
  C.x = A.apply({B.x.x, B.y.x, B.z.x});
  C.y = A.apply({B.x.y, B.y.y, B.z.y});
  C.z = A.apply({B.x.z, B.y.z, B.z.z});
  return C;
}

// A number for a message: up to 4 significant digits, no trailing zeros.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void checkDelivery(const Delivery& d) {
  const double lim = units::degToRad(89.0);
  auto angle = [lim](const char* name, double v) {
    if (!(std::abs(v) <= lim))
      throw InputError(std::string("delivery ") + name + " = " + num(units::radToDeg(v)) +
                       " deg is outside [-89, 89] deg");
  };
  if (!(d.clubhead_speed_mps > 0.0 && d.clubhead_speed_mps <= 150.0))
    throw InputError("delivery clubhead speed = " + num(d.clubhead_speed_mps) +
                     " m/s is outside (0, 150] m/s");
  angle("attack angle", d.attack_angle_rad);
  angle("path", d.path_rad);
  angle("face angle", d.face_angle_rad);
  angle("dynamic loft", d.dynamic_loft_rad);
  if (!isFinite(d.w_GH_InG) || norm(d.w_GH_InG) > 500.0)
    throw InputError("delivery head angular velocity must be finite and below 500 rad/s");
}

}  // namespace

ImpactResult impact(const ImpactInput& input, const ImpactModel& model) {
  if (model.solve == nullptr)
    throw std::logic_error("impact model '" + model.name + "' has no solver");
  validateClubhead(input.head);
  validateBall(input.ball);
  return model.solve(input, model);
}

void stateFromDelivery(const Delivery& d, const Clubhead& head, const Ball& ball,
                       HeadState& state, Vec3& p_GBallCentre) {
  checkDelivery(d);
  validateClubhead(head);
  if (!(std::isfinite(d.toe_m) && std::isfinite(d.up_m)) ||
      !detail::insideOutline(head, d.toe_m, d.up_m))
    throw InputError("strike location toe " + num(units::mToMm(d.toe_m)) + " mm, up " +
                     num(units::mToMm(d.up_m)) +
                     " mm is off the face (outline: ellipse of semi-axes " +
                     num(units::mToMm(head.face_half_width_m)) + " mm heel-toe and " +
                     num(units::mToMm(head.face_half_height_m)) + " mm sole-crown)");
  const Rotation R_GF = deliveredFaceFrame(d.dynamic_loft_rad, d.face_angle_rad);
  const Rotation R_HF = detail::faceFrameInH(head.loft_rad, head.face_angle_rad);
  state.R_GH = timesTranspose(R_GF, R_HF);
  const Vec3 p_GFc{};  // face centre at the origin
  state.p_GCg = p_GFc + state.R_GH.apply(head.p_HCg_InH);
  // clubhead_speed is the face centre's speed (conventions.md).
  const double ca = std::cos(d.attack_angle_rad);
  const Vec3 v_GFc = Vec3{ca * std::cos(d.path_rad), std::sin(d.attack_angle_rad),
                          ca * std::sin(d.path_rad)} * d.clubhead_speed_mps;
  state.w_GH_InG = d.w_GH_InG;
  state.v_GCg_InG = v_GFc + cross(d.w_GH_InG, state.p_GCg - p_GFc);
  const detail::FacePoint fp = detail::facePointAt(head, d.toe_m, d.up_m);
  p_GBallCentre = p_GFc + R_GF.apply(fp.p_FP_InF + fp.n_InF * ball.radius_m());
}

Delivery deliveryOfFace(const Vec3& v, const Vec3& n) {
  Delivery d;
  d.clubhead_speed_mps = norm(v);
  d.attack_angle_rad = std::atan2(v.y, std::hypot(v.x, v.z));
  d.path_rad = std::atan2(v.z, v.x);
  d.face_angle_rad = std::atan2(n.z, n.x);
  d.dynamic_loft_rad = std::atan2(n.y, std::hypot(n.x, n.z));
  return d;
}

ImpactResult impactFromDelivery(const Delivery& d, const Clubhead& head, const Ball& ball,
                                const ImpactModel& model) {
  ImpactInput in;
  in.head = head;
  in.ball = ball;
  stateFromDelivery(d, head, ball, in.head_state, in.p_GBallCentre);
  return impact(in, model);
}

}  // namespace golfdrive::impact
