#pragma once
/// @file
/// Clubhead–ball impact (thesis Section 3.3): the clubhead description
/// shared by the impact, shaft and full-drive code, and the
/// impulse–momentum impact model of Petersen & McPhee (2009) with the
/// adjustments of Danaei et al. (2020), registered by name.
///
/// Clubhead frame H (used by every module that touches the head):
/// origin at the geometric face centre. At square address -- sole resting
/// on the ground at the lie angle, face square to the target -- H's axes
/// are parallel to the global frame of conventions.md: +x toward the target,
/// +y up, +z toward the toe (for a right-handed golfer, away from the
/// golfer). So the CG lies at negative x (behind the face). The outward
/// face normal at the centre, for static loft L and address face angle fa
/// (+ open, pointing right), is n_H = (cos L cos fa, sin L, cos L sin fa).
/// The shaft axis, from the tip up toward the grip, is
/// (0, sin lie, −cos lie) rotated with the face angle: it leans toward the
/// golfer (−z) at the lie angle above the ground.
///
/// Face frame F (fixed in H): origin at the face centre, x_F = n_H,
/// z_F = t_toe = (−sin fa, 0, cos fa) (horizontal at address, toward the
/// toe), y_F = t_up = z_F × x_F (up the lofted face, toward the crown).
/// The strike location (toe, up) is the contact point's coordinates along
/// t_toe and t_up (conventions.md "impact location on the face").
///
/// Face surface: a torus with bulge radius R_B (heel–toe) and roll radius
/// R_R (sole–crown) through the face centre, both centres of curvature
/// behind the face: the roll circle (radius R_R, centre −R_R·n_H, in the
/// x_F–y_F plane) revolved about the axis through −R_B·n_H parallel to
/// t_up. Along the two centre lines the curvature radii are exactly R_B and
/// R_R (Danaei et al. 2020 replaced Petersen & McPhee's ellipsoid by this
/// torus for that reason).

#include <string>
#include <vector>

#include "core/ball.h"
#include "core/launch.h"
#include "core/units.h"
#include "core/vec3.h"

namespace golfdrive::impact {

/// Symmetric inertia tensor about the CG, expressed in H, kg·m².
struct InertiaTensor {
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, xz = 0.0, yz = 0.0;
};

/// A clubhead: mass properties, face geometry and face–ball contact
/// properties, all SI and in frame H. The default member values are a
/// representative modern 460 cm³ driver head; sources beside each value.
struct Clubhead {
  /// Modern driver heads are 195–205 g (data.md "Equipment"); Danaei et al.
  /// (2020) measured 204 g on a manufacturer's head.
  double mass_kg = units::gToKg(202.0);
  /// CG from the face centre: 40 mm behind, 3 mm toward the crown, 1 mm
  /// toward the toe (Danaei et al. measured (−42.3, 2.9, 1.0) mm; typical
  /// depth 35–45 mm).
  Vec3 p_HCg_InH{units::mmToM(-40.0), units::mmToM(3.0), units::mmToM(1.0)};
  /// Inertia about the CG (g·cm² × 1e-7 = kg·m²). Heel–toe MOI (about y)
  /// 5000 g·cm² (typical 4500–5500; rules limit 5900); about x 2900 and
  /// about z 4100 after Danaei et al.'s measured 2843 / 4085 (their axes are
  /// H's: x toward the target, y up, z toward the toe); their products of
  /// inertia (−733, 530, 0.5) belong to one asymmetric head and are left
  /// out of this generic symmetric one.
  InertiaTensor inertia_about_cg_InH{2900e-7, 5000e-7, 4100e-7, 0.0, 0.0, 0.0};
  double loft_rad = units::degToRad(10.5);   ///< static loft
  double lie_rad = units::degToRad(58.0);    ///< typical driver lie (data.md)
  double face_angle_rad = 0.0;               ///< at address, + open
  /// Where the shaft axis leaves the hosel: 18 mm behind the face (face
  /// progression), 25 mm above and 56 mm heel-ward of the face centre;
  /// representative of 460 cm³ heads (no single published source).
  Vec3 p_HShaftTip_InH{units::mmToM(-18.0), units::mmToM(25.0), units::mmToM(-56.0)};
  double bulge_radius_m = units::mmToM(305.0);  ///< Danaei et al. (2020); typical ≈ 300 mm
  double roll_radius_m = units::mmToM(280.0);   ///< typical 250–300 mm (data.md)
  /// Face outline: an ellipse in (toe, up) with these semi-axes; a 460 cm³
  /// face is about 100 mm heel–toe and 56 mm high.
  double face_half_width_m = units::mmToM(50.0);
  double face_half_height_m = units::mmToM(28.0);
  /// COR at the face centre: the rules' limit 0.830, which modern drivers
  /// reach (Danaei et al. used 0.83).
  double cor_at_centre = 0.83;
  /// Optional COR fall-off with the strike location:
  /// e = cor_at_centre − k_toe·toe² − k_up·up² (toe, up in m). Danaei et al.
  /// used one COR for every strike, so the defaults are 0.
  double cor_falloff_toe_per_m2 = 0.0;
  double cor_falloff_up_per_m2 = 0.0;
  /// Ball–face Coulomb friction, only used when no-slip would need more
  /// tangential impulse than the friction cone allows. 0.4 is a typical
  /// measured value for a ball cover on a steel/titanium face (oblique-impact
  /// tests give about 0.3–0.5); Danaei et al.'s published parameter table
  /// lists none, their model assuming no slip at separation.
  double friction_coefficient = 0.4;
};

/// The default driver head (= Clubhead{}).
Clubhead defaultDriverHead();

/// The ball (core/ball.h): the impact and the flight share one definition.
using golfdrive::Ball;

/// A parameter that is not physical: the struct field and what is wrong
/// (with the accepted range). `field` is empty when all is well.
struct ParameterProblem {
  std::string field;
  std::string message;
};
/// The first problem of a head: mass outside (0, 1] kg, an inertia tensor
/// that is not positive definite or whose principal moments violate the
/// triangle inequality, face radii or outline out of range (the outline must
/// fit on the torus), a COR outside [0, 1] somewhere on the face, friction
/// outside [0, 2], angles out of range, non-finite values.
ParameterProblem findClubheadProblem(const Clubhead& head);
/// A ball's problems are golfdrive::findBallProblem() (core/ball.h).
/// Throw InputError "clubhead <field>: <message>" (or "ball ...").
void validateClubhead(const Clubhead& head);
void validateBall(const Ball& ball);

/// Rotation matrix R_GH stored as H's axes expressed in G (its columns).
struct Rotation {
  Vec3 x{1.0, 0.0, 0.0}, y{0.0, 1.0, 0.0}, z{0.0, 0.0, 1.0};
  Vec3 apply(const Vec3& v_InH) const { return x * v_InH.x + y * v_InH.y + z * v_InH.z; }
  Vec3 applyTranspose(const Vec3& v_InG) const { return {dot(x, v_InG), dot(y, v_InG), dot(z, v_InG)}; }
};

/// The clubhead's state at the instant of first contact, in Ground.
struct HeadState {
  Rotation R_GH;       ///< orientation
  Vec3 p_GCg;          ///< CG position, m
  Vec3 v_GCg_InG;      ///< CG velocity, m/s
  Vec3 w_GH_InG;       ///< angular velocity, rad/s
};

/// Danaei et al.'s (2020) adjustments. The ball-centre offset moves the
/// ball's centre of mass relative to the contact point along the face's
/// local up and toe directions (standing for ball deformation); the added
/// mass is the shaft's share of the impact, added to the head's mass.
struct ImpactAdjustments {
  double ball_centre_offset_up_m = 0.0;   ///< + toward the crown
  double ball_centre_offset_toe_m = 0.0;  ///< + toward the toe
  double added_head_mass_kg = 0.0;
};

struct ImpactInput;
struct ImpactResult;
struct ImpactModel;
/// An impact model's solver: a pure function, safe from many threads. It
/// receives valid parameters (impact() has checked them).
using ImpactSolver = ImpactResult (*)(const ImpactInput& input, const ImpactModel& model);

/// A named impact model: its solver and its adjustments.
struct ImpactModel {
  std::string name;
  ImpactSolver solve = nullptr;
  ImpactAdjustments adjustments;
};

/// Registered model names; the first is the default.
const std::vector<std::string>& impactModelNames();
/// The model registered under `name`; InputError naming the known ones.
ImpactModel impactModel(const std::string& name);
/// Danaei et al.'s adjusted model (thesis Section 3.3): ball centre 0.5 mm
/// toward the sole and 0.07 mm toward the heel, 2.5 g added head mass.
inline constexpr const char* kDefaultImpactModel = "petersen_mcphee_adjusted";

/// Everything an impact needs: what the full drive's impact event hands over.
struct ImpactInput {
  Clubhead head;
  Ball ball;            ///< at rest before impact
  HeadState head_state;
  Vec3 p_GBallCentre;   ///< ball centre, m
  /// The ball centre must lie within this distance of one ball radius from
  /// the face (first contact); more is an InputError.
  double max_contact_gap_m = 1e-3;
};

/// What an impact produced, SI, in Ground unless named otherwise.
struct ImpactResult {
  bool on_face = false;          ///< false: contact outside the face outline, nothing else set
  bool sliding = false;          ///< true: no-slip failed the friction cone; Coulomb sliding
  double toe_m = 0.0, up_m = 0.0;  ///< strike location on the face (frame F)
  Vec3 p_GContact;               ///< contact point on the face
  Vec3 n_contact_InG;            ///< outward face normal there (toward the ball)
  Vec3 p_GBallCm;                ///< ball's centre of mass used (centre + Danaei offset)
  double contact_gap_m = 0.0;    ///< |ball centre − contact| − radius
  double cor = 0.0;              ///< COR used at this strike location
  double effective_head_mass_kg = 0.0;  ///< head mass + added mass
  Vec3 impulse_on_ball_InG;      ///< J, N·s (the head receives −J)
  Vec3 ball_velocity_InG;        ///< m/s after impact
  Vec3 ball_spin_InG;            ///< rad/s after impact
  LaunchConditions launch;       ///< conventions.md launch conditions
  Vec3 head_v_GCg_after_InG;     ///< head CG velocity after impact
  Vec3 head_w_GH_after_InG;      ///< head angular velocity after impact
};

/// Solves one impact with `model`. Throws InputError for an invalid head
/// or ball, a ball centre not at first contact, or a face not approaching
/// the ball. An off-face strike returns on_face = false and no impulse.
ImpactResult impact(const ImpactInput& input, const ImpactModel& model);

/// Where a ball centre sits against the face, geometry only (no impact):
/// the face point whose normal passes through the ball centre, and the
/// signed gap between ball and face along that normal (positive: apart;
/// negative: the ball centre is inside the face surface by less than a
/// radius). The full drive's impact event watches `gap_m`.
struct FaceContact {
  double gap_m = 0.0;
  double toe_m = 0.0, up_m = 0.0;  ///< strike location (frame F)
  bool on_face = false;            ///< inside the face outline
  Vec3 p_GContact;                 ///< contact point in Ground
  Vec3 n_InG;                      ///< outward face normal there
};
/// `p_GFaceCentre`: frame H's origin in Ground; `R_GH` its orientation.
FaceContact faceContact(const Clubhead& head, const Rotation& R_GH, const Vec3& p_GFaceCentre,
                        const Vec3& p_GBallCentre, double ball_radius_m);
/// The outward face normal at the face centre, in Ground.
Vec3 faceCentreNormal(const Clubhead& head, const Rotation& R_GH);

/// Clubhead delivery at first contact (conventions.md "Clubhead delivery").
struct Delivery {
  double clubhead_speed_mps = 0.0;   ///< speed of the face-centre point
  double attack_angle_rad = 0.0;     ///< + up
  double path_rad = 0.0;             ///< + right (in-to-out)
  double face_angle_rad = 0.0;       ///< face normal's azimuth, + right (open)
  double dynamic_loft_rad = 0.0;     ///< face normal's elevation
  double toe_m = 0.0;                ///< strike location, + toward the toe
  double up_m = 0.0;                 ///< + toward the crown
  Vec3 w_GH_InG;                     ///< head angular velocity (default none)
};

/// The delivery of a face centre moving at `v_GFaceCentre_mps` with outward
/// normal `n_face_InG` (conventions.md): speed, attack and path from the
/// velocity, face angle and dynamic loft from the normal. The strike
/// location and head spin stay zero. The inverse of stateFromDelivery()'s
/// face frame and face-centre velocity.
Delivery deliveryOfFace(const Vec3& v_GFaceCentre_mps, const Vec3& n_face_InG);

/// The head state and ball position that realise `delivery`: the face
/// frame is turned so that its normal has the delivered face angle and
/// dynamic loft with the toe line kept horizontal; the face centre sits at
/// the global origin; the ball touches the face at the strike location.
void stateFromDelivery(const Delivery& delivery, const Clubhead& head, const Ball& ball,
                       HeadState& head_state, Vec3& p_GBallCentre);

/// impact() from delivery numbers. Throws InputError for an off-face strike
/// location, besides impact()'s errors.
ImpactResult impactFromDelivery(const Delivery& delivery, const Clubhead& head,
                                const Ball& ball, const ImpactModel& model);

}  // namespace golfdrive::impact
