// The element's valid range and the shaft at rest (shaft.h): both read or set
// the modal coordinates of the head's mobilizer (modal_element.h) by index.
#include <algorithm>
#include <cmath>

#include "shaft/modal_element.h"
#include "shaft/shaft.h"

namespace golfdrive::shaft {

std::array<double, 5> modalCoordinates(const ClubBodies& b, const SimTK::State& state) {
  std::array<double, 5> q{};
  if (b.flexible_length_m <= 0.0 || b.head.getNumQ(state) != kModalCoordinates) return q;
  for (int i = 0; i < kModalCoordinates; ++i) q[std::size_t(i)] = b.head.getOneQ(state, kModalMobility[i]);
  return q;
}

void setModalCoordinate(const ClubBodies& b, SimTK::State& state, int index, double value) {
  if (b.flexible_length_m <= 0.0 || b.head.getNumQ(state) != kModalCoordinates) return;
  b.head.setOneQ(state, kModalMobility[index], value);
}

ShaftRange shaftRange(const ClubBodies& b, const SimTK::State& state) {
  ShaftRange r;
  if (b.flexible_length_m <= 0.0 || b.head.getNumQ(state) != kModalCoordinates) return r;
  const std::array<double, 5> q = modalCoordinates(b, state);
  r.tip_deflection_m = std::hypot(q[0], q[2]);
  r.bending_slope_rad = std::hypot(q[1], q[3]);
  r.fraction_of_range = std::max(r.tip_deflection_m / (kValidTipDeflectionFraction * b.flexible_length_m),
                                 r.bending_slope_rad / kModalSlopeLimit_rad);
  r.within_valid_range = r.fraction_of_range <= 1.0;
  return r;
}

ShaftWork shaftWork(const ClubBodies& b, const SimTK::State& state) {
  if (!b.shaft_work || !b.shaft_work->first.isValid()) return {};
  const SimTK::Vector& z = state.getZ(b.shaft_work->subsystem);
  return {z[b.shaft_work->first], z[b.shaft_work->first + 1]};
}

namespace {

// Generalised applied force on the head's coordinates with every speed and
// acceleration zero: the inverse-dynamics residual of the head's mobilities
// is minus the applied force (gravity, modal stiffness) on them. The
// loop-closure constraints do not touch the head, so ignoring them is exact.
SimTK::Vector headForce(const SimTK::MobilizedBody& head, SimTK::State& state) {
  const SimTK::SimbodyMatterSubsystem& matter = head.getMatterSubsystem();
  const auto& system = SimTK::MultibodySystem::downcast(matter.getSystem());
  system.realize(state, SimTK::Stage::Dynamics);
  SimTK::Vector residual;
  matter.calcResidualForceIgnoringConstraints(
      state, system.getMobilityForces(state, SimTK::Stage::Dynamics),
      system.getRigidBodyForces(state, SimTK::Stage::Dynamics), SimTK::Vector(state.getNU(), 0.0),
      residual);
  const int u0 = int(head.getFirstUIndex(state)), n = head.getNumU(state);
  SimTK::Vector f(n);
  for (int i = 0; i < n; ++i) f[i] = -residual[u0 + i];
  return f;
}

}  // namespace

void settleShaftAtRest(const ClubBodies& b, SimTK::State& state) {
  const SimTK::MobilizedBody& head = b.head;
  if (b.flexible_length_m <= 0.0 || head.getNumQ(state) != kModalCoordinates) return;
  const int n = kModalCoordinates;
  for (int i = 0; i < n; ++i) head.setOneU(state, i, 0.0);
  const auto forceAt = [&](const SimTK::Vector& q) {
    for (int i = 0; i < n; ++i) head.setOneQ(state, i, q[i]);
    return headForce(head, state);
  };
  // The force is nearly linear in q (gravity turns with the small head
  // rotation): Newton with a finite-difference Jacobian, step 1e-6 (mm-scale
  // deflections, forces of order 1 N), converges in two or three steps.
  SimTK::Vector q = head.getQAsVector(state);
  for (int it = 0; it < 10; ++it) {
    const SimTK::Vector f = forceAt(q);
    if (f.normInf() < 1e-10) break;
    SimTK::Matrix J(n, n);
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
      SimTK::Vector qp = q;
      qp[j] += h;
      const SimTK::Vector fp = forceAt(qp);
      for (int i = 0; i < n; ++i) J(i, j) = (fp[i] - f[i]) / h;
    }
    SimTK::Vector dq;
    SimTK::FactorLU(J).solve(f, dq);
    q -= dq;
  }
  forceAt(q);
}

}  // namespace golfdrive::shaft
