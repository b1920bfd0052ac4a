// Muscle torque generators (thesis Eq. 3.1-3.4), passive joint torques
// (Eq. 3.5) and the pelvis muscle force generator (Sec. 3.1.3), as pure
// functions of time, joint angles and rates. Activation is the closed-form
// Eq. 3.1 in time (no activation states): the thesis defines it so, and it
// is C2 at each switch for n = 3, which the integrator sees as smooth.
#include <algorithm>
#include <cmath>

#include "core/input_error.h"
#include "golfer/golfer_internal.h"

namespace golfdrive::golfer {

double activation(double t, double t_on, double t_off, double tau_act, double tau_deact, int n) {
  const auto ramp = [n](double dt, double tau) {
    if (dt <= 0.0) return 0.0;
    const double b = 1.0 - std::exp(-dt / tau);
    double p = 1.0;
    for (int i = 0; i < n; ++i) p *= b;  // integer power, cheaper than pow()
    return p;
  };
  return ramp(t - t_on, tau_act) - ramp(t - t_off, tau_deact);
}

double forceVelocityFactor(double omega, double omega_max, double gamma, double Tr, double S) {
  if (omega >= 0.0) {
    // Concentric branch; beyond omega_max a muscle produces no torque
    // (Eq. 3.2 as written would change sign there).
    if (omega >= omega_max) return 0.0;
    return (omega_max - omega) / (omega_max + gamma * omega);
  }
  // Eccentric branch: 1 at omega = 0, tends to Tr for fast lengthening.
  const double a = (1.0 - Tr) * omega_max;
  return (a + S * omega * Tr * (gamma + 1.0)) / (a + S * omega * (gamma + 1.0));
}

double passiveTorque(const PassiveCurve& c, double damping, double theta, double theta_dot) {
  return c.k1_Nm * std::exp(-c.k2 * (theta - c.theta1_rad)) -
         c.k3_Nm * std::exp(-c.k4 * (c.theta2_rad - theta)) - damping * theta_dot;
}

std::vector<Generator> generators(const MuscleParams& m, const ActivationSchedule& s) {
  std::vector<Generator> g;
  const double kb = m.backswing_torque_fraction;
  // Downswing directions come from the joint table (joints.cpp).
  const auto add = [&](Coord c, double T_ds, double T_bs, double w, double bs_on, double bs_off,
                       double ds_on, double ds_off) {
    g.push_back({c, double(jointTable()[c].downswing_sign), T_ds, T_bs, w,
                 m.backswing_omega_fraction * w, bs_on, bs_off, ds_on, ds_off});
  };
  add(kPelvisRotation, m.pelvis_torque_Nm, kb * m.pelvis_torque_Nm, m.trunk_omega_max_radps,
      0.0, s.pelvis_bs_off_s, s.pelvis_bs_off_s, s.pelvis_ds_off_s);
  add(kTorsoRotation, m.torso_torque_Nm, kb * m.torso_torque_Nm, m.trunk_omega_max_radps, 0.0,
      s.torso_bs_off_s, s.torso_bs_off_s, s.torso_ds_off_s);
  // Eq. 3.3-3.4: T_add = T_s/sqrt(1+r^2) (or T_s/(1+r), MuscleParams::
  // ShoulderSplit), T_flex = r T_add, separate r for the backswing and the
  // downswing; the trail shoulder follows the lead's timing.
  const auto addShare = [&m](double r) {
    return m.shoulder_split == MuscleParams::ShoulderSplit::kVector ? 1.0 / std::sqrt(1.0 + r * r)
                                                                    : 1.0 / (1.0 + r);
  };
  const auto shoulder = [&](Coord flex, Coord abd, double r_bs, double r_ds) {
    const double Ts = m.shoulder_total_torque_Nm;
    const double abd_ds = Ts * addShare(r_ds), abd_bs = kb * Ts * addShare(r_bs);
    add(flex, r_ds * abd_ds, r_bs * abd_bs, m.arm_omega_max_radps, 0.0, s.shoulder_bs_off_s,
        s.shoulder_ds_on_s, s.shoulder_ds_off_s);
    add(abd, abd_ds, abd_bs, m.arm_omega_max_radps, 0.0, s.shoulder_bs_off_s,
        s.shoulder_ds_on_s, s.shoulder_ds_off_s);
  };
  shoulder(kLeadShoulderFlexExt, kLeadShoulderAddAbd, s.lead_ratio_bs, s.lead_ratio_ds);
  shoulder(kTrailShoulderFlexExt, kTrailShoulderAddAbd, s.trail_ratio_bs, s.trail_ratio_ds);
  add(kTrailElbowFlexExt, m.elbow_torque_Nm, kb * m.elbow_torque_Nm, m.arm_omega_max_radps,
      s.elbow_bs_on_s, s.elbow_bs_off_s, s.elbow_ds_on_s, s.elbow_ds_off_s);
  add(kLeadForearmProSup, m.forearm_torque_Nm, kb * m.forearm_torque_Nm,
      m.arm_omega_max_radps, s.forearm_bs_on_s, s.forearm_bs_off_s, s.forearm_ds_on_s,
      s.forearm_ds_off_s);
  for (Coord c : {kLeadWristUlnRad, kTrailWristUlnRad})
    add(c, m.wrist_torque_Nm, kb * m.wrist_torque_Nm, m.arm_omega_max_radps, s.wrist_bs_on_s,
        s.wrist_bs_off_s, s.wrist_ds_on_s, s.wrist_ds_off_s);
  return g;
}

double generatorTorque(const MuscleParams& m, const Generator& g, double t, double u) {
  const auto one = [&](double sign, double T, double w, double on, double off) {
    const double a = activation(t, on, off, m.tau_act_s, m.tau_deact_s, m.smoothness_n);
    if (a == 0.0) return 0.0;
    const double omega = sign * u;  // shortening rate in the generator's direction
    return sign * T * a *
           forceVelocityFactor(omega, w, m.gamma, m.eccentric_ratio_Tr, m.slope_ratio_S);
  };
  return one(g.ds_sign, g.T_ds, g.omega_ds, g.ds_on, g.ds_off) +
         one(-g.ds_sign, g.T_bs, g.omega_bs, g.bs_on, g.bs_off);
}

void addOutputs(const MuscleParams& m, const ActivationSchedule& s,
                const std::vector<Generator>& gens, double t,
                const std::array<double, kNumCoords>& q, const std::array<double, kNumCoords>& u,
                GeneratorOutput& out) {
  out = GeneratorOutput{};
  for (const Generator& g : gens) out.active[g.coord] += generatorTorque(m, g, t, u[g.coord]);
  // Pelvis MFG: the Eq. 3.1 curve as a force along +X.
  out.active[kPelvisX] = m.pelvis_force_N * activation(t, s.pelvis_mfg_on_s, s.pelvis_mfg_off_s,
                                                       m.tau_act_s, m.tau_deact_s,
                                                       m.smoothness_n);
  out.passive[kPelvisX] = -m.pelvis_stiffness_N_per_m * q[kPelvisX] -
                          m.pelvis_damping_Ns_per_m * u[kPelvisX];
  for (int c = kPelvisRotation; c < kNumCoords; ++c)
    out.passive[c] = passiveTorque(m.passive[c], m.damping_Nms_per_rad, q[c], u[c]);
}

void validateGolfer(const GolferParams& g) {
  const auto check = [](const char* what, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi))
      throw InputError(std::string("golfer: ") + what + " = " + std::to_string(v) +
                       " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  const Anthropometry& a = g.body;
  check("height_m", a.height_m, 1.2, 2.3);
  check("mass_kg", a.mass_kg, 35, 160);
  check("torso_forward_tilt_rad", a.torso_forward_tilt_rad, 0, 1.3);
  check("torso_side_tilt_rad", a.torso_side_tilt_rad, -0.6, 0.6);
  const MuscleParams& m = g.muscles;
  for (double T : {m.pelvis_torque_Nm, m.torso_torque_Nm, m.shoulder_total_torque_Nm,
                   m.elbow_torque_Nm, m.forearm_torque_Nm, m.wrist_torque_Nm})
    check("isometric torque (N·m)", T, 0, 2000);
  check("trunk_omega_max_radps", m.trunk_omega_max_radps, 1, 200);
  check("arm_omega_max_radps", m.arm_omega_max_radps, 1, 200);
  check("tau_act_s", m.tau_act_s, 1e-3, 1);
  check("tau_deact_s", m.tau_deact_s, 1e-3, 1);
  check("smoothness_n", m.smoothness_n, 1, 10);
  check("eccentric_ratio_Tr", m.eccentric_ratio_Tr, 1, 3);
  check("pelvis_force_N", m.pelvis_force_N, 0, 5000);
  check("pelvis_stiffness_N_per_m", m.pelvis_stiffness_N_per_m, 0, 1e6);
  check("pelvis_damping_Ns_per_m", m.pelvis_damping_Ns_per_m, 0, 1e5);
  check("damping_Nms_per_rad", m.damping_Nms_per_rad, 0, 100);
  for (int c = kPelvisX; c < kNumCoords; ++c) {
    const auto [lo, hi] = g.range_of_motion[c];
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
      throw InputError(std::string("golfer: range of motion of ") + jointTable()[c].name +
                       " must have min < max (got " + std::to_string(lo) + ", " +
                       std::to_string(hi) + ")");
  }
  validateExtensions(g.extensions);
}

MuscleParams effectiveMuscles(const GolferParams& g) {
  MuscleParams m = g.muscles;
  const PelvisRangeExtension& r = g.extensions.pelvis_range;
  if (r.enabled) {
    PassiveCurve& c = m.passive[kPelvisRotation];
    c.theta1_rad *= r.breakpoint_scale;
    c.theta2_rad *= r.breakpoint_scale;
    c.k1_Nm *= r.stiffness_scale;
    c.k3_Nm *= r.stiffness_scale;
  }
  return m;
}

Generator lumbarGenerator(const MuscleParams& m, const LumbarExtension& l,
                          const std::vector<Generator>& gens) {
  for (Generator g : gens)
    if (g.coord == kTorsoRotation) {
      g.T_ds = l.max_torque_Nm;
      g.T_bs = m.backswing_torque_fraction * l.max_torque_Nm;
      return g;
    }
  throw std::logic_error("lumbarGenerator: no torso generator");
}

GeneratorOutput generatorOutputs(const MuscleParams& m, const ActivationSchedule& s, double t,
                                 const std::array<double, kNumCoords>& q,
                                 const std::array<double, kNumCoords>& u) {
  GeneratorOutput out;
  addOutputs(m, s, generators(m, s), t, q, u, out);
  return out;
}

double downswingStart_s(const ActivationSchedule& s) {
  return std::min({s.pelvis_bs_off_s, s.torso_bs_off_s, s.shoulder_ds_on_s, s.elbow_ds_on_s,
                   s.forearm_ds_on_s, s.wrist_ds_on_s, s.pelvis_mfg_on_s});
}

}  // namespace golfdrive::golfer
