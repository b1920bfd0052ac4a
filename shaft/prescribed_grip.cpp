// Prescribed-grip mode (shaft.h): the thesis's shaft validation set-up
// (Sec. 4.2), where the measured grip motion drives shaft and head alone.
//
// Strategy: the grip frame K rides on a chain Ground → Translation (x, y,
// z in Ground) → Pin about Y → Pin about X → Pin about Z (the body-fixed
// Y-X-Z Euler angles of the measurement), every mobility prescribed by a
// Motion::Custom that evaluates a natural cubic spline of its channel (q,
// q̇, q̈ exact derivatives of one spline). The club is added to the last
// link as to a golfer's hand, so the flexible club's modal element is the
// only free part. The intermediate links carry a token mass: their motion
// is prescribed, so it changes no free coordinate's dynamics.
// Before the data, `pause_s` of held first samples; the shaft starts at its
// static equilibrium under gravity (Newton on the free accelerations), so
// the pause shows no transient.
#include <algorithm>
#include <cmath>

#include "core/input_error.h"
#include "shaft/shaft.h"

namespace golfdrive::shaft {
namespace {

using SimTK::Real;
using SimTK::Rotation;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

// Natural cubic spline through (t_i, y_i): second derivatives from the
// tridiagonal system (Thomas algorithm), zero at both ends.
class NaturalSpline {
public:
  NaturalSpline(std::vector<double> t, std::vector<double> y) : m_t(std::move(t)), m_y(std::move(y)) {
    const size_t n = m_t.size();
    m_m.assign(n, 0.0);
    std::vector<double> c(n, 0.0), d(n, 0.0);
    for (size_t i = 1; i + 1 < n; ++i) {
      const double h0 = m_t[i] - m_t[i - 1], h1 = m_t[i + 1] - m_t[i];
      const double a = h0, b = 2.0 * (h0 + h1), cc = h1;
      const double r = 6.0 * ((m_y[i + 1] - m_y[i]) / h1 - (m_y[i] - m_y[i - 1]) / h0);
      const double denom = b - a * c[i - 1];
      c[i] = cc / denom;
      d[i] = (r - a * d[i - 1]) / denom;
    }
    for (size_t i = n - 1; i-- > 1;) m_m[i] = d[i] - c[i] * m_m[i + 1];
  }
  // Value, first and second derivative at t: held before the first knot
  // (the pause); the last piece's cubic at and after the last knot, so the
  // motion stays smooth where the integration ends.
  void eval(double t, double& y, double& dy, double& ddy) const {
    if (t <= m_t.front()) {
      y = m_y.front();
      dy = ddy = 0.0;
      return;
    }
    const size_t i = std::min<size_t>(std::upper_bound(m_t.begin(), m_t.end(), t) - m_t.begin() - 1,
                                      m_t.size() - 2);
    const double h = m_t[i + 1] - m_t[i], a = (m_t[i + 1] - t) / h, b = (t - m_t[i]) / h;
    const double m0 = m_m[i], m1 = m_m[i + 1];
    y = a * m_y[i] + b * m_y[i + 1] + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
    dy = (m_y[i + 1] - m_y[i]) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
    ddy = a * m0 + b * m1;
  }

private:
  std::vector<double> m_t, m_y, m_m;
};

// Prescribes each q of one mobilizer by its own spline.
class SplineMotion : public SimTK::Motion::Custom::Implementation {
public:
  explicit SplineMotion(std::vector<const NaturalSpline*> channels) : m_channels(std::move(channels)) {}
  Implementation* clone() const override { return new SplineMotion(*this); }
  SimTK::Motion::Level getLevel(const State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const State& s, int nq, Real* q) const override { fill(s, nq, q, 0); }
  void calcPrescribedPositionDot(const State& s, int nq, Real* qd) const override { fill(s, nq, qd, 1); }
  void calcPrescribedPositionDotDot(const State& s, int nq, Real* qdd) const override { fill(s, nq, qdd, 2); }

private:
  void fill(const State& s, int nq, Real* out, int order) const {
    for (int i = 0; i < nq; ++i) {
      double v[3];
      m_channels[i]->eval(s.getTime(), v[0], v[1], v[2]);
      out[i] = v[order];
    }
  }
  std::vector<const NaturalSpline*> m_channels;
};

void checkMotion(const GripMotion& m) {
  const size_t n = m.time_s.size();
  if (n < 4) throw InputError("grip motion: at least 4 samples are needed, got " + std::to_string(n));
  if (m.p_GK.size() != n || m.yxz_rad.size() != n)
    throw InputError("grip motion: position and angle columns must have one value per time");
  for (size_t i = 1; i < n; ++i)
    if (!(m.time_s[i] > m.time_s[i - 1]))
      throw InputError("grip motion: time_s must increase strictly (sample " + std::to_string(i + 1) + ")");
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(m.p_GK[i][k]) || !std::isfinite(m.yxz_rad[i][k]))
        throw InputError("grip motion: a non-finite value at sample " + std::to_string(i + 1));
}

// Channel k of the motion with the pause prepended as held samples at the
// first sampling interval.
NaturalSpline channel(const GripMotion& m, double pause_s, int k) {
  const double dt = m.time_s[1] - m.time_s[0];
  const int held = pause_s > 0.0 ? static_cast<int>(std::ceil(pause_s / dt)) : 0;
  std::vector<double> t, y;
  const double y0 = k < 3 ? m.p_GK[0][k] : m.yxz_rad[0][k - 3];
  for (int i = held; i >= 1; --i) {
    t.push_back(m.time_s[0] - pause_s * i / held);
    y.push_back(y0);
  }
  for (size_t i = 0; i < m.time_s.size(); ++i) {
    t.push_back(m.time_s[i]);
    double v = k < 3 ? m.p_GK[i][k] : m.yxz_rad[i][k - 3];
    // Angles: unwrapped, so a turn through ±180° (where Euler angles are
    // reported wrapped) stays continuous.
    if (k >= 3 && i > 0) v += 2.0 * SimTK::Pi * std::round((y.back() - v) / (2.0 * SimTK::Pi));
    y.push_back(v);
  }
  return NaturalSpline(std::move(t), std::move(y));
}

const SimTK::Body::Rigid& linkBody() {
  static const SimTK::Body::Rigid body(SimTK::MassProperties(1e-3, Vec3(0), SimTK::Inertia(1e-6)));
  return body;
}

// Static equilibrium of the free coordinates (the head's) at the state's
// time, u = 0: Newton on the free accelerations with a finite-difference
// Jacobian (5×5 for the modal head).
void settleUnderGravity(const SimTK::MultibodySystem& system, const SimTK::MobilizedBody& head, State& state) {
  const int nq = head.getNumQ(state);
  if (nq == 0 || head.getNumU(state) != nq) return;
  const auto udotAt = [&](const SimTK::Vector& q) {
    for (int i = 0; i < nq; ++i) head.setOneQ(state, i, q[i]);
    for (int i = 0; i < nq; ++i) head.setOneU(state, i, 0.0);
    system.realize(state, SimTK::Stage::Acceleration);
    SimTK::Vector a(nq);
    for (int i = 0; i < nq; ++i) a[i] = head.getOneUDot(state, i);
    return a;
  };
  SimTK::Vector q(nq, 0.0);
  for (int it = 0; it < 8; ++it) {
    const SimTK::Vector f = udotAt(q);
    if (f.normInf() < 1e-9) break;
    SimTK::Matrix J(nq, nq);
    for (int j = 0; j < nq; ++j) {
      SimTK::Vector qp = q;
      const double h = 1e-7;
      qp[j] += h;
      const SimTK::Vector fp = udotAt(qp);
      for (int i = 0; i < nq; ++i) J(i, j) = (fp[i] - f[i]) / h;
    }
    SimTK::FactorLU lu(J);
    SimTK::Vector dq;
    lu.solve(f, dq);
    q -= dq;
  }
  udotAt(q);
}

}  // namespace

PrescribedGripResult simulatePrescribedGrip(const ClubDescription& d, const std::string& model,
                                            const GripMotion& motion, const PrescribedGripOptions& o) {
  checkMotion(motion);
  if (!(o.pause_s >= 0.0 && o.pause_s <= 10.0)) throw InputError("prescribed grip: pause_s must be in [0, 10] s");
  if (!(o.sample_interval_s > 0.0)) throw InputError("prescribed grip: sample_interval_s must be > 0");
  const std::unique_ptr<ClubModel> club = makeClubModel(model, d);
  std::vector<NaturalSpline> ch;
  ch.reserve(6);
  for (int k = 0; k < 6; ++k) ch.push_back(channel(motion, o.pause_s, k));

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  if (o.gravity_mps2 != 0.0) SimTK::Force::UniformGravity(forces, matter, Vec3(0, -o.gravity_mps2, 0));
  SimTK::MobilizedBody::Translation move(matter.updGround(), Transform(), linkBody(), Transform());
  // Pins turn about their frames' z: tilt z onto y and onto x.
  const Transform onY(Rotation(-SimTK::Pi / 2, SimTK::XAxis)), onX(Rotation(SimTK::Pi / 2, SimTK::YAxis));
  SimTK::MobilizedBody::Pin turnY(move, onY, linkBody(), onY);
  SimTK::MobilizedBody::Pin turnX(turnY, onX, linkBody(), onX);
  SimTK::MobilizedBody::Pin turnZ(turnX, Transform(), linkBody(), Transform());
  SimTK::Motion::Custom(move, new SplineMotion({&ch[0], &ch[1], &ch[2]}));
  SimTK::Motion::Custom(turnY, new SplineMotion({&ch[3]}));
  SimTK::Motion::Custom(turnX, new SplineMotion({&ch[4]}));
  SimTK::Motion::Custom(turnZ, new SplineMotion({&ch[5]}));
  const ClubBodies bodies = club->addTo(matter, forces, turnZ, Transform());
  const ClubGeometry geometry = club->geometry();
  const Vec3 p_HTip(d.head.p_HShaftTip_InH.x, d.head.p_HShaftTip_InH.y, d.head.p_HShaftTip_InH.z);

  State state = system.realizeTopology();
  const double t0 = motion.time_s.front() - o.pause_s, t_end = motion.time_s.back();
  state.setTime(t0);
  system.realize(state, SimTK::Stage::Time);
  system.prescribe(state);
  settleUnderGravity(system, bodies.head, state);

  SimTK::RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(o.accuracy);
  integ.initialize(state);
  PrescribedGripResult r;
  const auto record = [&](const State& s) {
    system.realize(s, SimTK::Stage::Velocity);
    r.time_s.push_back(s.getTime());
    r.deflection.push_back(shaftDeflection(bodies, geometry, p_HTip, s));
    const Vec3 p_BTip = bodies.X_HeadBody_H * p_HTip;
    r.p_GTip_speed_mps.push_back(bodies.head.findStationVelocityInGround(s, p_BTip).norm());
    if (bodies.head.getNumQ(s) == 5) {
      const std::array<double, 5> q = modalCoordinates(bodies, s);
      const double slope = std::max(std::abs(q[1]), std::abs(q[3]));
      r.max_bending_slope_rad = std::max(r.max_bending_slope_rad, slope);
    }
  };
  const int samples = static_cast<int>(std::floor((t_end - t0) / o.sample_interval_s + 1e-6));
  if (bodies.head.getNumU(state) == 0) {
    // A rigid club: every coordinate prescribed, nothing to integrate.
    for (int k = 0; k <= samples; ++k) {
      state.setTime(std::min(t0 + k * o.sample_interval_s, t_end));
      system.realize(state, SimTK::Stage::Time);
      system.prescribe(state);
      record(state);
    }
    return r;
  }
  record(integ.getState());
  for (int k = 1; k <= samples; ++k) {
    const double t = std::min(t0 + k * o.sample_interval_s, t_end);
    while (integ.getTime() < t - 1e-9) {
      const auto status = integ.stepTo(t);
      if (status == SimTK::Integrator::EndOfSimulation)
        throw std::runtime_error("prescribed grip: the integrator stopped at t = " +
                                 std::to_string(integ.getTime()) + " s");
    }
    record(integ.getState());
  }
  r.steps = integ.getNumStepsTaken();
  r.within_valid_range = r.max_bending_slope_rad <= kModalSlopeLimit_rad;
  return r;
}

}  // namespace golfdrive::shaft
