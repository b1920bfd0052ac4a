// Finite-element reference of the shaft (beam.h): Euler–Bernoulli Hermite
// elements in both bending planes, linear torsion, consistent mass with
// rotary and polar inertia, the tip body as a rigid body on the tip node.
// Eigen only (no Simbody in this translation unit: simbody-notes.md).
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "core/input_error.h"
#include "shaft/beam_internal.h"

namespace golfdrive::shaft {
namespace {

// Quadrature: kGauss4X/kGauss4W (beam_internal.h), exact for the degree-7
// integrands of cubic profiles times Hermite products (degree ≤ 3 + 4 for
// stiffness).

// Hermite cubic on an element of length h at ξ ∈ [0, 1]: values, first and
// second x-derivatives for DOFs (u0, u0', u1, u1').
void hermite(double xi, double h, double N[4], double dN[4], double ddN[4]) {
  const double x2 = xi * xi, x3 = x2 * xi;
  N[0] = 1 - 3 * x2 + 2 * x3;
  N[1] = h * (xi - 2 * x2 + x3);
  N[2] = 3 * x2 - 2 * x3;
  N[3] = h * (-x2 + x3);
  dN[0] = (-6 * xi + 6 * x2) / h;
  dN[1] = 1 - 4 * xi + 3 * x2;
  dN[2] = (6 * xi - 6 * x2) / h;
  dN[3] = -2 * xi + 3 * x2;
  ddN[0] = (-6 + 12 * xi) / (h * h);
  ddN[1] = (-4 + 6 * xi) / h;
  ddN[2] = (6 - 12 * xi) / (h * h);
  ddN[3] = (-2 + 6 * xi) / h;
}

}  // namespace

FeMatrices assembleFe(const ShaftProfile& s, const Clamp& clamp, int elements) {
  const double x0 = clamp.position_m, L = s.length_m;
  const double h = (L - x0) / elements;
  const int n = (elements + 1) * kDofPerNode;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n), M = K, G = K;
  for (int e = 0; e < elements; ++e) {
    const int base = e * kDofPerNode;
    for (int g = 0; g < 4; ++g) {
      const double xi = kGauss4X[g], w = kGauss4W[g] * h;
      const double x = x0 + (e + xi) * h;
      double N[4], dN[4], ddN[4];
      hermite(xi, h, N, dN, ddN);
      const double EI = s.bending_stiffness_Nm2.at(x), rhoA = s.massPerLength(x);
      const double rhoJ = s.polarInertiaPerLength(x), rhoI = 0.5 * rhoJ;
      const double GJ = s.torsional_stiffness_Nm2.at(x);
      // Bending: plane y uses node DOFs (0, 1), plane z (2, 3).
      for (int plane = 0; plane < 2; ++plane) {
        const int dof[4] = {base + 2 * plane, base + 2 * plane + 1, base + kDofPerNode + 2 * plane,
                            base + kDofPerNode + 2 * plane + 1};
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) {
            K(dof[i], dof[j]) += w * EI * ddN[i] * ddN[j];
            M(dof[i], dof[j]) += w * (rhoA * N[i] * N[j] + rhoI * dN[i] * dN[j]);
            G(dof[i], dof[j]) += w * dN[i] * dN[j];
          }
      }
      // Torsion: linear shape between the two twist DOFs.
      const int t[2] = {base + 4, base + kDofPerNode + 4};
      const double Nt[2] = {1 - xi, xi}, dNt[2] = {-1 / h, 1 / h};
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          K(t[i], t[j]) += w * GJ * dNt[i] * dNt[j];
          M(t[i], t[j]) += w * rhoJ * Nt[i] * Nt[j];
        }
    }
  }
  const int m = n - kDofPerNode;  // the clamp node's DOFs are fixed
  return {K.bottomRightCorner(m, m), M.bottomRightCorner(m, m), G.bottomRightCorner(m, m),
          m - kDofPerNode};
}

std::vector<int> feFamilies(int dofs) {
  std::vector<int> family(dofs);
  for (int i = 0; i < dofs; ++i) {
    const int local = i % kDofPerNode;
    family[i] = local < 2 ? 0 : (local < 4 ? 1 : 2);
  }
  return family;
}

Eigen::MatrixXd tipBodyMassMatrix(const TipBody& tip) {
  // Small motions of the tip node (v, v', w, w', φ): translation (0, v, w),
  // rotation vector (φ, −w', v') (a +z slope dw/dx turns about −y). The CG
  // moves by u + θ × r; kinetic energy ½ m |u̇_cg|² + ½ θ̇ᵀ I θ̇.
  Eigen::Matrix<double, 6, 5> T = Eigen::Matrix<double, 6, 5>::Zero();
  const Eigen::Vector3d r(tip.p_TipCg_InB.x, tip.p_TipCg_InB.y, tip.p_TipCg_InB.z);
  Eigen::Matrix<double, 3, 5> rot = Eigen::Matrix<double, 3, 5>::Zero();
  rot(0, 4) = 1.0;   // φ about x
  rot(1, 3) = -1.0;  // −w' about y
  rot(2, 1) = 1.0;   // v' about z
  Eigen::Matrix<double, 3, 5> trans = Eigen::Matrix<double, 3, 5>::Zero();
  trans(1, 0) = 1.0;
  trans(2, 2) = 1.0;
  for (int c = 0; c < 5; ++c) {
    const Eigen::Vector3d th = rot.col(c);
    T.block<3, 1>(0, c) = trans.col(c) + th.cross(r);
    T.block<3, 1>(3, c) = th;
  }
  Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Zero();
  D.block<3, 3>(0, 0) = tip.mass_kg * Eigen::Matrix3d::Identity();
  const auto& I = tip.inertia_about_cg_InB;
  D.block<3, 3>(3, 3) << I.xx, I.xy, I.xz, I.xy, I.yy, I.yz, I.xz, I.yz, I.zz;
  return T.transpose() * D * T;
}

BeamModes modesOf(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M,
                  const std::vector<int>& family_of_dof) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(K, M);
  if (solver.info() != Eigen::Success) throw InputError("shaft: eigen-analysis failed (is every EI, GJ and mass > 0?)");
  BeamModes modes;
  const Eigen::VectorXd& lambda = solver.eigenvalues();
  for (int k = 0; k < lambda.size(); ++k) {
    const double hz = std::sqrt(std::max(lambda(k), 0.0)) / (2.0 * 3.14159265358979323846);
    const Eigen::VectorXd x = solver.eigenvectors().col(k);
    const Eigen::VectorXd Mx = M * x;
    double energy[3] = {0, 0, 0};
    for (int i = 0; i < x.size(); ++i) energy[family_of_dof[i]] += std::fabs(x(i) * Mx(i));
    const int family = int(std::max_element(energy, energy + 3) - energy);
    modes.all_hz.push_back(hz);
    if (family == 0) modes.lead_lag_hz.push_back(hz);
    if (family == 1) modes.toe_hz.push_back(hz);
    if (family == 2 && modes.torsion_hz == 0.0) modes.torsion_hz = hz;
  }
  return modes;
}

BeamModes feModes(const ShaftProfile& shaft, const TipBody& tip, const Clamp& clamp, int elements) {
  validateBeam(shaft, tip, clamp);
  if (elements < 2 || elements > 2000) throw InputError("shaft: FE elements must be in [2, 2000]");
  FeMatrices fe = assembleFe(shaft, clamp, elements);
  fe.M.block(fe.tip, fe.tip, kDofPerNode, kDofPerNode) += tipBodyMassMatrix(tip);
  BeamModes modes = modesOf(fe.K, fe.M, feFamilies(int(fe.K.rows())));
  // Static tip compliance: unit force on the tip node's v (then w).
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(fe.K);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(fe.K.rows());
  f(fe.tip) = 1.0;
  modes.tip_compliance_y_mpN = ldlt.solve(f)(fe.tip);
  f.setZero();
  f(fe.tip + 2) = 1.0;
  modes.tip_compliance_z_mpN = ldlt.solve(f)(fe.tip + 2);
  return modes;
}

std::array<double, 5> feStaticTipUnderGravity(const ShaftProfile& shaft, const TipBody& tip,
                                              const Clamp& clamp, int elements, Vec3 g) {
  validateBeam(shaft, tip, clamp);
  const FeMatrices fe = assembleFe(shaft, clamp, elements);
  // Consistent load of the shaft's weight: ∫ ρA g N dx = M_translational g.
  // The FE mass matrix's translational part times a unit field on every
  // v (w) DOF gives exactly that (the rotary terms see no field), so build
  // it from the shaft alone with the rotary inertia switched off.
  ShaftProfile no_rotary = shaft;
  no_rotary.outer_diameter_m = {0.0, 0.0, 0.0, 0.0};
  const FeMatrices translational = assembleFe(no_rotary, clamp, elements);
  const int n = int(fe.K.rows());
  Eigen::VectorXd field = Eigen::VectorXd::Zero(n);
  for (int node = 0; node < n / kDofPerNode; ++node) {
    field(node * kDofPerNode + 0) = g.y;
    field(node * kDofPerNode + 2) = g.z;
  }
  // The clamp node's own share is fixed with the clamp; the free part:
  Eigen::VectorXd f = translational.M * field;
  // The tip body's weight m g at its CG, mapped to the tip DOFs as virtual
  // work: δW = m g · δu_cg with δu_cg = δu + δθ × r.
  const Eigen::Vector3d r(tip.p_TipCg_InB.x, tip.p_TipCg_InB.y, tip.p_TipCg_InB.z);
  const Eigen::Vector3d weight = tip.mass_kg * Eigen::Vector3d(g.x, g.y, g.z);
  const Eigen::Vector3d moment = r.cross(weight);  // about the tip node
  f(fe.tip + 0) += weight.y();
  f(fe.tip + 2) += weight.z();
  f(fe.tip + 4) += moment.x();   // φ about x
  f(fe.tip + 3) += -moment.y();  // rotation about y is −w'
  f(fe.tip + 1) += moment.z();   // rotation about z is v'
  const Eigen::VectorXd u = fe.K.ldlt().solve(f);
  return {u(fe.tip), u(fe.tip + 1), u(fe.tip + 2), u(fe.tip + 3), u(fe.tip + 4)};
}

}  // namespace golfdrive::shaft
