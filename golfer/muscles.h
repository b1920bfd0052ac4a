#pragma once
/// @file
/// The muscle torque generators (thesis Eq. 3.1-3.4), the passive joint
/// torques (Eq. 3.5), the pelvis muscle force generator (Sec. 3.1.3) and
/// the activation schedule (Table 3.4's timings) that drives them.

#include <array>
#include <string>
#include <vector>

#include "golfer/joints.h"

namespace golfdrive::golfer {

/// Eq. 3.5 shape: k1 e^{-k2(θ-θ1)} - k3 e^{-k4(θ2-θ)} - c1 θ'.
struct PassiveCurve {
  double theta1_rad = 0, theta2_rad = 0, k1_Nm = 0, k2 = 0, k3_Nm = 0, k4 = 0;
};

/// Muscle parameters: defaults are Tables 3.1 and 3.2 and Sec. 3.1.2-3.1.3.
struct MuscleParams {
  // Table 3.1 downswing isometric torques (N·m) and ω_max (rad/s).
  double pelvis_torque_Nm = 250, torso_torque_Nm = 200, shoulder_total_torque_Nm = 160,
         elbow_torque_Nm = 90, forearm_torque_Nm = 60, wrist_torque_Nm = 90;
  double trunk_omega_max_radps = 30, arm_omega_max_radps = 60;
  double gamma = 3.0, eccentric_ratio_Tr = 1.5, slope_ratio_S = 2.0;
  int smoothness_n = 3;
  double tau_act_s = 0.06, tau_deact_s = 0.06;
  // Backswing generators: 7 % of ω_max and 65 % of T_max (McNally & McPhee).
  double backswing_omega_fraction = 0.07, backswing_torque_fraction = 0.65;
  /// How Eq. 3.3-3.4 split the total shoulder torque T_s between the two
  /// shoulder generators, with T_flex = r T_add either way:
  ///  - kVector (default): T_add = T_s / sqrt(1 + r^2), so T_s is the magnitude
  ///    of the shoulder's torque vector (T_add^2 + T_flex^2 = T_s^2). The
  ///    printed sqrt(T_s^2 / (1 + r)^2) takes a square root of a square, which
  ///    suggests a denominator of (1 + r^2); and only this reading reaches the
  ///    thesis's optimum (Table 5.5, docs/optimize.md "The shoulder split").
  ///  - kSum: T_add = T_s / (1 + r), Eq. 3.3 exactly as printed
  ///    (T_add + T_flex = T_s); for r near 1 each generator gets about 30 %
  ///    less than with kVector.
  enum class ShoulderSplit { kSum, kVector };
  ShoulderSplit shoulder_split = ShoulderSplit::kVector;
  /// Table 3.2 per coordinate (index kPelvisX unused).
  std::array<PassiveCurve, kNumCoords> passive = defaultPassive();
  double damping_Nms_per_rad = 0.1;  ///< c1, Yamaguchi
  double pelvis_force_N = 600;       ///< MFG F_max (male hip thrust)
  /// Slider spring and damper, tuned so Table 4.4 shifts the pelvis 52 mm
  /// from the top of the backswing to the ball (thesis: 51.2 +- 35.4 mm).
  double pelvis_stiffness_N_per_m = 3000;
  double pelvis_damping_Ns_per_m = 800;

  static std::array<PassiveCurve, kNumCoords> defaultPassive();
};

/// Eq. 3.1 as a fraction of T_max: (1-e^{-t/τa})^n - (1-e^{-t'/τd})^n, each
/// term zero before its start.
double activation(double t, double t_on, double t_off, double tau_act, double tau_deact, int n);
/// Eq. 3.2 factor for shortening rate ω (rad/s); zero beyond ω_max (the
/// concentric branch would change sign there; a muscle cannot push).
double forceVelocityFactor(double omega, double omega_max, double gamma, double Tr, double S);
/// Eq. 3.5, N·m.
double passiveTorque(const PassiveCurve& c, double damping, double theta, double theta_dot);

/// The 25 optimisation variables of Table 3.4, in seconds; defaults are
/// Table 4.4. Couplings: pelvis, torso and shoulder backswing generators
/// start at t = 0; pelvis and torso backswing-off = downswing-on; the trail
/// shoulder and trail wrist follow the lead's timings.
struct ActivationSchedule {
  double pelvis_bs_off_s = 0.742, pelvis_ds_off_s = 1.129;
  double torso_bs_off_s = 0.745, torso_ds_off_s = 1.087;
  double shoulder_bs_off_s = 0.563, shoulder_ds_on_s = 0.862, shoulder_ds_off_s = 1.129;
  double elbow_bs_on_s = 0.094, elbow_bs_off_s = 0.317, elbow_ds_on_s = 0.992,
         elbow_ds_off_s = 1.069;
  double forearm_bs_on_s = 0.024, forearm_bs_off_s = 0.400, forearm_ds_on_s = 0.990,
         forearm_ds_off_s = 1.263;
  double wrist_bs_on_s = 0.083, wrist_bs_off_s = 0.399, wrist_ds_on_s = 1.001,
         wrist_ds_off_s = 1.254;
  double lead_ratio_bs = 0.927, lead_ratio_ds = 0.647;    ///< shoulder torque ratio r
  double trail_ratio_bs = 1.143, trail_ratio_ds = 0.965;
  double pelvis_mfg_on_s = 0.742, pelvis_mfg_off_s = 1.254;
};

/// The start of the downswing, s: the first downswing generator to switch
/// on (pelvis and torso backswing-off = downswing-on, Sec. 3.5.2 coupling
/// 2; the shoulder, elbow, forearm and wrist downswing-on; the pelvis MFG
/// on). Where the ball window and the impact search begin (Sec. 3.5.3
/// item 4) and where the swing's crossing tracker is armed.
double downswingStart_s(const ActivationSchedule& s);

/// Generator outputs on each coordinate (N·m; N for the pelvis slider).
struct GeneratorOutput {
  std::array<double, kNumCoords> active{};   ///< MTG (and MFG on kPelvisX)
  std::array<double, kNumCoords> passive{};  ///< Eq. 3.5 (spring-damper on kPelvisX)
};
/// Generator outputs at time t for joint angles q and rates u.
GeneratorOutput generatorOutputs(const MuscleParams& m, const ActivationSchedule& s, double t,
                                 const std::array<double, kNumCoords>& q,
                                 const std::array<double, kNumCoords>& u);

}  // namespace golfdrive::golfer
