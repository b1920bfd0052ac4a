// The shaft-on-a-hub rigs of nonlinear_chain.h.
#include "nonlinear_chain.h"

#include <cmath>
#include <stdexcept>

namespace golfdrive::shaft::nonlinear {
namespace {

using SimTK::Inertia;
using SimTK::MassProperties;
using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

class PrescribedHub : public SimTK::Motion::Custom::Implementation {
public:
  explicit PrescribedHub(HubMotion m) : m_motion(std::move(m)) {}
  Implementation* clone() const override { return new PrescribedHub(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const SimTK::State& s, int, SimTK::Real* q) const override {
    q[0] = m_motion.angle_rad(s.getTime());
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int, SimTK::Real* qd) const override {
    qd[0] = m_motion.rate_radps(s.getTime());
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int, SimTK::Real* qdd) const override {
    qdd[0] = m_motion.accel_radps2(s.getTime());
  }

private:
  HubMotion m_motion;
};

void addHub(Rig& rig, const RigSpec& spec, const HubMotion& motion) {
  // A massless-looking hub: light, its inertia irrelevant (prescribed).
  rig.hub = MobilizedBody::Pin(rig.matter.updGround(), Transform(),
                               SimTK::Body::Rigid(MassProperties(1.0, Vec3(0), Inertia(1.0))),
                               Transform());
  SimTK::Motion::Custom(rig.hub, new PrescribedHub(motion));
  rig.X_HubClamp = Transform(Rotation(), Vec3(spec.hub_to_butt_m + spec.clamp.position_m, 0, 0));
  rig.flexible_length_m = spec.installed.length_m - spec.clamp.position_m;
}

// ∫ f over [a, b] by 8-panel Simpson: the profiles are cubics.
template <class F>
double integral(F f, double a, double b) {
  const int n = 8;
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

}  // namespace

HubMotion steadySpin(double w) {
  return {[w](double t) { return w * t; }, [w](double) { return w; }, [](double) { return 0.0; }};
}

HubMotion swingLikeRamp(double W, double T) {
  auto tau = [T](double t) { return std::min(t, T) / T; };
  return {[=](double t) {
            const double a = tau(t);
            return W * T * a * a * a * a / 4.0 + (t > T ? W * (t - T) : 0.0);
          },
          [=](double t) {
            const double a = tau(t);
            return W * a * a * a;
          },
          [=](double t) {
            const double a = tau(t);
            return t > T ? 0.0 : 3.0 * W * a * a / T;
          }};
}

RigSpec defaultClubRig() {
  const FlexibleClub club{ClubDescription{}};
  RigSpec spec;
  spec.installed = club.installedProfile();
  spec.clamp = club.clamp();
  spec.tip = club.tipBody();
  spec.modal = club.modal();
  const BeamModes modes = modalModes(spec.modal, spec.installed, spec.tip, spec.clamp);
  spec.first_bending_rad_s = 2.0 * SimTK::Pi * modes.lead_lag_hz.front();
  spec.torsion_rad_s = 2.0 * SimTK::Pi * modes.torsion_hz;
  return spec;
}

Vec3 Rig::tipDisplacement(const SimTK::State& s) const {
  const Vec3 p_Hub = head.findStationLocationInAnotherBody(s, Vec3(0), hub);
  const Vec3 p_Clamp = ~X_HubClamp * p_Hub;
  return p_Clamp - Vec3(flexible_length_m, 0, 0);
}

std::unique_ptr<Rig> modalRig(const RigSpec& spec, const HubMotion& motion, bool geometric_stiffness) {
  auto rig = std::make_unique<Rig>();
  addHub(*rig, spec, motion);
  ModalElementParams p;
  p.modal = spec.modal;
  p.tip = spec.tip;
  p.bending_damping_ratio = spec.bending_damping_ratio;
  p.torsion_damping_ratio = spec.torsion_damping_ratio;
  p.first_bending_rad_s = spec.first_bending_rad_s;
  p.torsion_rad_s = spec.torsion_rad_s;
  p.geometric_stiffness = geometric_stiffness;
  p.geometric = geometricStiffness(spec.installed, spec.tip, spec.clamp, spec.modal);
  rig->head = addModalHead(rig->matter, rig->forces, rig->hub, rig->X_HubClamp, p,
                           std::make_shared<ShaftWorkSlot>());
  rig->system.realizeTopology();
  return rig;
}

std::unique_ptr<Rig> chainRig(const RigSpec& spec, const HubMotion& motion, int slices) {
  auto rig = std::make_unique<Rig>();
  addHub(*rig, spec, motion);
  const ShaftProfile& s = spec.installed;
  const double x_c = spec.clamp.position_m, L = s.length_m, h = (L - x_c) / slices;
  // Joints at the mid-points of N equal segments, each with the segment's
  // exact rotational compliance ∫dx/EI (tip-load deflection converges as
  // h²); the shaft up to the first joint is part of the clamp.
  const double beta_b = 2.0 * spec.bending_damping_ratio / spec.first_bending_rad_s;
  const double beta_t = 2.0 * spec.torsion_damping_ratio / spec.torsion_rad_s;
  // Universal: rotation about F.x = beam z (lead slope), then about the
  // new F.y = beam y (minus the toe slope).
  const Rotation R_BU(SimTK::Mat33(0, 0, -1, 0, 1, 0, 1, 0, 0));
  MobilizedBody parent = rig->hub;
  Transform X_PF = rig->X_HubClamp * Transform(Vec3(0.5 * h, 0, 0));
  double x_joint = x_c + 0.5 * h;
  for (int i = 0; i < slices; ++i) {
    const double a = x_joint, b = std::min(x_joint + h, L);
    const double m = integral([&](double x) { return s.massPerLength(x); }, a, b);
    const double xm = integral([&](double x) { return s.massPerLength(x) * x; }, a, b) / m;
    const double Jt = integral([&](double x) {
      return s.massPerLength(x) * (x - xm) * (x - xm) + 0.5 * s.polarInertiaPerLength(x);
    }, a, b);
    const double Jp = integral([&](double x) { return s.polarInertiaPerLength(x); }, a, b);
    const MassProperties mp(m, Vec3(xm - a, 0, 0),
                            Inertia(Jp, Jt, Jt).shiftFromMassCenter(-Vec3(xm - a, 0, 0), m));
    MobilizedBody::Universal slice(parent, Transform(X_PF.R() * R_BU, X_PF.p()), SimTK::Body::Rigid(mp),
                                   Transform(R_BU));
    const double seg0 = x_c + i * h, seg1 = seg0 + h;
    const double k = 1.0 / integral([&](double x) { return 1.0 / s.bending_stiffness_Nm2.at(x); }, seg0, seg1);
    for (int c = 0; c < 2; ++c) {
      SimTK::Force::MobilityLinearSpring(rig->forces, slice, SimTK::MobilizerQIndex(c), k, 0.0);
      SimTK::Force::MobilityLinearDamper(rig->forces, slice, SimTK::MobilizerUIndex(c), beta_b * k);
    }
    parent = slice;
    X_PF = Transform(Vec3(b - a, 0, 0));
    x_joint = b;
  }
  // The head on a torsion pin at the tip (Pin turns about F.z = beam x),
  // with the shaft's whole torsional compliance ∫dx/GJ.
  const TipBody& t = spec.tip;
  const auto& J = t.inertia_about_cg_InB;
  const Vec3 p_cg = toSimTK(t.p_TipCg_InB);
  const MassProperties head_mp(
      t.mass_kg, p_cg, Inertia(J.xx, J.yy, J.zz, J.xy, J.xz, J.yz).shiftFromMassCenter(-p_cg, t.mass_kg));
  const Rotation R_BPin(SimTK::Pi / 2, SimTK::YAxis);
  MobilizedBody::Pin head(parent, Transform(R_BPin, X_PF.p()), SimTK::Body::Rigid(head_mp), Transform(R_BPin));
  const double kt = 1.0 / integral([&](double x) { return 1.0 / s.torsional_stiffness_Nm2.at(x); }, x_c, L);
  SimTK::Force::MobilityLinearSpring(rig->forces, head, SimTK::MobilizerQIndex(0), kt, 0.0);
  SimTK::Force::MobilityLinearDamper(rig->forces, head, SimTK::MobilizerUIndex(0), beta_t * kt);
  rig->head = head;
  rig->stiff = true;
  rig->system.realizeTopology();
  return rig;
}

SimTK::Vec3 steadyTipDisplacement(Rig& rig) {
  SimTK::State s = rig.system.getDefaultState();
  s.setTime(0.0);
  const int nq = s.getNQ(), nu = s.getNU();
  if (nq != nu) throw std::runtime_error("steady state: expects q = u coordinates");
  const int hub_q = rig.hub.getFirstQIndex(s);
  std::vector<int> free_q;
  for (int i = 0; i < nq; ++i)
    if (i != hub_q) free_q.push_back(i);
  const int n = int(free_q.size());
  auto residual = [&](SimTK::State& st) {
    rig.system.realize(st, SimTK::Stage::Acceleration);
    SimTK::Vector r(n);
    for (int i = 0; i < n; ++i) r[i] = st.getUDot()[free_q[i]];
    return r;
  };
  for (int iter = 0; iter < 30; ++iter) {
    s.updU() = 0.0;
    rig.system.realize(s, SimTK::Stage::Time);
    rig.system.prescribeQ(s);  // the prescribed hub angle and rate
    rig.system.realize(s, SimTK::Stage::Position);
    rig.system.prescribeU(s);
    const SimTK::Vector r = residual(s);
    SimTK::Matrix Jac(n, n);
    for (int j = 0; j < n; ++j) {
      const double dq = 1e-7;
      SimTK::State sp = s, sm = s;
      sp.updQ()[free_q[j]] += dq;
      sm.updQ()[free_q[j]] -= dq;
      const SimTK::Vector rp = residual(sp), rm = residual(sm);
      for (int i = 0; i < n; ++i) Jac(i, j) = (rp[i] - rm[i]) / (2 * dq);
    }
    SimTK::Vector dq, rhs = -r;
    SimTK::FactorLU(Jac).solve(rhs, dq);
    for (int j = 0; j < n; ++j) s.updQ()[free_q[j]] += dq[j];
    // Converged when the Newton step is below 1e-12 rad (or m): the
    // accelerations of the light slices are too large for an absolute test.
    if (dq.normInf() < 1e-12) {
      rig.system.realize(s, SimTK::Stage::Position);
      return rig.tipDisplacement(s);
    }
  }
  throw std::runtime_error("steady state: Newton did not converge");
}

std::vector<SimTK::Vec3> tipHistory(Rig& rig, double duration_s, double sample_s,
                                    const std::function<void(const SimTK::State&)>& observe, int* steps) {
  SimTK::State s = rig.system.getDefaultState();
  // The chain's light slices make it stiff: an implicit (BDF) integrator
  // steps over their fast modes; the modal element integrates explicitly.
  std::unique_ptr<SimTK::Integrator> owned;
  if (rig.stiff)
    owned = std::make_unique<SimTK::CPodesIntegrator>(rig.system, SimTK::CPodes::BDF, SimTK::CPodes::Newton);
  else
    owned = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(rig.system);
  SimTK::Integrator& integ = *owned;
  integ.setAccuracy(1e-6);
  SimTK::TimeStepper ts(rig.system, integ);
  ts.initialize(s);
  integ.setReturnEveryInternalStep(true);
  std::vector<SimTK::Vec3> out;
  out.push_back(rig.tipDisplacement(integ.getState()));
  double next = sample_s;
  while (next <= duration_s + 1e-12) {
    ts.stepTo(next);
    const SimTK::State& st = integ.getState();
    if (observe) observe(st);
    if (st.getTime() < next - 1e-12) continue;  // an internal step before the sample
    rig.system.realize(st, SimTK::Stage::Position);
    out.push_back(rig.tipDisplacement(st));
    next += sample_s;
  }
  if (steps) *steps = integ.getNumStepsTaken();
  return out;
}

}  // namespace golfdrive::shaft::nonlinear
