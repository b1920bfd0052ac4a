#pragma once
/// @file
/// The address pose (thesis Sec. 3.1.4, Eq. 3.6): what it must achieve,
/// the solved pose (Ipopt) and the golfer's parameters it is solved for.
/// All vectors in Ground unless a name says otherwise.

#include <array>
#include <string>
#include <utility>

#include "core/vec3.h"
#include "golfer/anatomy.h"
#include "golfer/extensions.h"
#include "golfer/joints.h"
#include "golfer/muscles.h"

namespace golfdrive::shaft {
class ClubModel;
}  // namespace golfdrive::shaft

namespace golfdrive::golfer {

/// What the address pose must achieve (Eq. 3.6) and where the ball is.
struct AddressOptions {
  double tee_height_m = 0.0508;      ///< ball bottom above the ground (2 in)
  double ball_x_m = 0.10;            ///< ball centre X (origin under the pelvis)
  double ball_radius_m = 0.021335;   ///< conventions.md
  double elbow_target_rad = -0.349;  ///< trail elbow ≈ 20 deg flexion
  double max_shoulder_adjust_m = 0.030;
  double pelvis_height_min = 0.40, pelvis_height_max = 0.55;  ///< h, fraction of height
  /// Weights of Eq. 3.6's soft terms and of the two terms that pick one
  /// pose from the family of exact solutions (golfer/address.cpp). Eq. 3.6
  /// holds the club "at approximately its lie"; Table 3.3's posture (arms
  /// hanging below the shoulders, h = 0.5) puts this model's lead hand
  /// 0.82 m above the ground, which holds a 46 in driver at about 47 deg,
  /// so the lie term is weak and Table 3.3's angles hold the posture.
  /// With lie_weight 1 the golfer instead rises to h = 0.55 with the arms
  /// raised 0.9 rad, and no schedule returns the face to the ball at
  /// speed (docs/golfer.md, "Address pose").
  double lie_weight = 0.01;        ///< rad^-2, on (lie - head lie)^2
  double grip_line_weight = 0.03;  ///< on each hand's grip line along the shaft
  double table33_weight = 1.0;     ///< rad^-2, on each angle's distance from Table 3.3
  double tolerance = 1e-10;          ///< Ipopt tol
  int max_iterations = 300;
};

/// A rigid transform as plain numbers: R row-major, then p.
struct PlainTransform {
  std::array<double, 9> R{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 p;
};

/// A solved address pose: the 20 address variables of Table 3.3 (12 angles,
/// h, two shoulder offsets, with the club and hand-on-grip frames it implies).
struct AddressPose {
  std::array<double, kNumCoords> q{};  ///< q[kPelvisX] = 0 by definition
  double pelvis_height_fraction = 0.5;
  Vec3 lead_shoulder_offset_InTorso_m, trail_shoulder_offset_InTorso_m;  ///< shoulder offsets, torso frame
  PlainTransform X_LeadHand_K;   ///< club grip frame K in the lead hand
  PlainTransform X_TrailHand_T;  ///< trail grip frame in the trail hand
  // Results of the solve.
  Vec3 p_GFaceCentre_m, p_GButt_m, p_GBallCentre_m;  ///< in Ground
  double lie_rad = 0, shaft_lean_rad = 0;     ///< shaft above XZ; lean + toward target
  double cost = 0, closure_error_m = 0, solve_time_s = 0;
  int iterations = 0;
  bool converged = false;
  std::string status;
};

/// Table 3.3's typical solution (46 in club, 4 in tee), used as the guess.
AddressPose table33Guess();

struct GolferParams {
  Anthropometry body;
  MuscleParams muscles;
  /// Range of motion (min, max) per coordinate, what the feasibility
  /// monitor tests (thesis Sec. 3.5.3 item 1): a golfer's own flexibility.
  std::array<std::pair<double, double>, kNumCoords> range_of_motion = rangeOfMotion();
  /// Model extensions (golfer/extensions.h), all off by default.
  GolferExtensions extensions;
};

/// Solves Eq. 3.6 subject to loop closure and joint ranges with Ipopt.
/// Thread-safe (solves are serialised: Ipopt's MUMPS keeps global state).
/// Throws InputError for an unphysical golfer or options; a solve that does
/// not converge returns converged = false with Ipopt's status.
AddressPose solveAddress(const GolferParams& g, const shaft::ClubModel& club,
                         const AddressOptions& options, const AddressPose& guess = table33Guess());

}  // namespace golfdrive::golfer
