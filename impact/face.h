#pragma once
// Internal to impact/: the clubface geometry of impact.h -- face frame F
// and the torus surface -- in closed form (no iteration, no allocation).
// Vectors "InF" have components (along n, along t_up, along t_toe).
#include "core/vec3.h"
#include "impact/impact.h"

namespace golfdrive::impact::detail {

/// R_HF: the face frame's axes x_F = n, y_F = t_up, z_F = t_toe in H.
Rotation faceFrameInH(double loft_rad, double face_angle_rad);

/// A point of the face with its local outward normal and tangents, in F.
struct FacePoint {
  Vec3 p_FP_InF;     ///< the point, from the face centre
  Vec3 n_InF;        ///< outward normal
  Vec3 t_up_InF;     ///< local up (roll) tangent
  Vec3 t_toe_InF;    ///< local toe (bulge) tangent
};

/// The face point whose normal passes through `p_FC_InF` (the ball
/// centre): the closest point of the torus to it.
FacePoint contactFromBallCentre(const Clubhead& head, const Vec3& p_FC_InF);

/// The face point at strike location (toe, up): its coordinates along
/// t_toe and t_up are exactly toe and up. Requires |up| < roll radius.
FacePoint facePointAt(const Clubhead& head, double toe_m, double up_m);

/// The contact of a ball centre with the face of a head posed in Ground:
/// the public FaceContact plus the local tangents the solver needs.
struct GroundContact {
  FaceContact contact;
  Vec3 t_up_InG, t_toe_InG;
};
GroundContact groundContact(const Clubhead& head, const Rotation& R_GH, const Vec3& p_GFaceCentre,
                            const Vec3& p_GBallCentre, double ball_radius_m);

/// (toe/half width)² + (up/half height)² ≤ 1.
bool insideOutline(const Clubhead& head, double toe_m, double up_m);

}  // namespace golfdrive::impact::detail
