// Geometric stiffness of the shaft's own tension in the modal basis
// (geometric_stiffness.h). Eigen translation unit: the Ritz shapes live on
// the finite-element mesh of modal_basis.cpp, so the integrals ∫T ψi'ψj'
// are projections of a tension-weighted FE matrix ∫T N'ᵀN'.
#include "shaft/geometric_stiffness.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <vector>

#include "shaft/beam_internal.h"

namespace golfdrive::shaft {
namespace {

// Quadrature: kGauss4X/kGauss4W (beam_internal.h), exact to degree 7; the
// tension-weighted integrands reach degree 9, whose error on the
// 120-element mesh is far below the reduction's own.

// Slopes dN/dx of the cubic Hermite shapes (v0, v0', v1, v1') at ξ = x/h.
void hermiteSlopes(double xi, double h, double dN[4]) {
  dN[0] = (-6.0 * xi + 6.0 * xi * xi) / h;
  dN[1] = 1.0 - 4.0 * xi + 3.0 * xi * xi;
  dN[2] = (6.0 * xi - 6.0 * xi * xi) / h;
  dN[3] = -2.0 * xi + 3.0 * xi * xi;
}

// ∫ₓ^b ρA (s − x_c)^k ds by Gauss quadrature (ρA cubic: exact).
double outboard(const ShaftProfile& s, double x, double b, double x_c, int k) {
  double sum = 0.0;
  for (int g = 0; g < 4; ++g) {
    const double sg = x + kGauss4X[g] * (b - x);
    sum += kGauss4W[g] * (b - x) * s.massPerLength(sg) * std::pow(sg - x_c, k);
  }
  return sum;
}

// ∫ w(x) N'ᵀN' dx on the lead-plane DOFs (v, v' of the free nodes).
template <class Weight>
Eigen::MatrixXd weightedSlopeMatrix(const ShaftProfile& s, const Clamp& c, int elements, Weight w) {
  const double x0 = c.position_m, h = (s.length_m - x0) / elements;
  const int n = 2 * (elements + 1);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int e = 0; e < elements; ++e)
    for (int g = 0; g < 4; ++g) {
      const double xi = kGauss4X[g], x = x0 + (e + xi) * h, wt = kGauss4W[g] * h * w(x);
      double dN[4];
      hermiteSlopes(xi, h, dN);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) A(2 * e + i, 2 * e + j) += wt * dN[i] * dN[j];
    }
  return A.bottomRightCorner(n - 2, n - 2);  // the clamp node is fixed
}

ModalShaft::Mat2 toMat2(const Eigen::Matrix2d& m) {
  return {{{m(0, 0), m(0, 1)}, {m(1, 0), m(1, 1)}}};
}

// Tension range of the table: from none (compression is not corrected:
// the steady-rotation estimate of the load can be wrong in sign in a free
// swing, and the shaft buckles near 120 N) to 3000 N (the head alone at 60 rad/s on
// a 0.6 m arm pulls ≈ 1300 N), in 20 N steps.
constexpr double kTableMin_N = 0.0, kTableMax_N = 3000.0, kTableStep_N = 20.0;

// Exact static stiffness of the tensioned FE shaft at the tip (v, v'), by
// condensation, minus the Ritz basis's. The condensed 2×2 stiffness is the
// inverse of the tip block of the flexibility (K + T·G)⁻¹, solved with a
// sparse LDLᵀ (the FE matrices are banded: O(n) per tension instead of a
// dense O(n³) factorisation).
Eigen::Matrix2d basisError(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& G,
                           const Eigen::Matrix2d& phiKphi, const Eigen::Matrix2d& phiGphi, double T) {
  const Eigen::SparseMatrix<double> KT = K + T * G;
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(KT);
  const int n = int(KT.rows());
  Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(n, 2);
  unit(n - 2, 0) = unit(n - 1, 1) = 1.0;
  const Eigen::MatrixXd flex = ldlt.solve(unit);
  const Eigen::Matrix2d cond = flex.bottomRows(2).inverse();
  return cond - (phiKphi + T * phiGphi);
}

}  // namespace

ModalShaft::Mat2 GeometricStiffness::basisCorrectionAt(double T) const {
  if (basis_correction.empty()) return {};
  const double u = (T - table_min_N) / table_step_N;
  const int last = int(basis_correction.size()) - 1;
  const int k = std::clamp(int(std::floor(u)), 0, std::max(0, last - 1));
  const double w = std::clamp(u - k, 0.0, 1.0);
  const auto& a = basis_correction[size_t(k)];
  const auto& b = basis_correction[size_t(std::min(k + 1, last))];
  ModalShaft::Mat2 out{};
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) out[r][c] = (1.0 - w) * a[r][c] + w * b[r][c];
  return out;
}

GeometricStiffness geometricStiffness(const ShaftProfile& installed, const TipBody& tip,
                                      const Clamp& clamp, const ModalShaft& modal) {
  validateBeam(installed, tip, clamp);
  const int elements = modalBasisElements();
  const FeMatrices fe = assembleFe(installed, clamp, elements);
  const Eigen::MatrixXd phi = leadPlaneRitzBasis(fe, tip);
  const double x_c = clamp.position_m, b = installed.length_m;
  const Eigen::MatrixXd G_fe = weightedSlopeMatrix(installed, clamp, elements, [](double) { return 1.0; });
  const Eigen::MatrixXd Tm_fe = weightedSlopeMatrix(
      installed, clamp, elements, [&](double x) { return outboard(installed, x, b, x_c, 0); });
  const Eigen::MatrixXd Ts_fe = weightedSlopeMatrix(
      installed, clamp, elements, [&](double x) { return outboard(installed, x, b, x_c, 1); });
  const Eigen::Matrix2d G = phi.transpose() * G_fe * phi;
  // What the add-on already carries: at d inboard of the tip on the head
  // body it moves axially by −½ qᵀ(G − d E₂₂) q (foreshortening of the tip
  // minus the swing of its arm d about the tip), under the field at
  // x_a = tip − d.
  const double m_a = modal.addon_mass_kg, d = modal.addon_inboard_m;
  const double x_a = b - d;
  Eigen::Matrix2d lumped = G;
  lumped(1, 1) -= d;
  GeometricStiffness out;
  out.per_axial_field = toMat2(phi.transpose() * Tm_fe * phi - m_a * lumped);
  out.per_spin_squared = toMat2(phi.transpose() * Ts_fe * phi - m_a * (x_a - x_c) * lumped);

  // The basis error under the head's (uniform) tension, on the lead-plane
  // FE stiffness; zero at no tension by construction.
  std::vector<int> y;
  for (int i = 0; i < fe.K.rows(); ++i)
    if (i % kDofPerNode < 2) y.push_back(i);
  Eigen::MatrixXd Ky(y.size(), y.size());
  for (size_t r = 0; r < y.size(); ++r)
    for (size_t c = 0; c < y.size(); ++c) Ky(r, c) = fe.K(y[r], y[c]);
  // The shaft's own tension rides along as under a uniform axial field of
  // the head's strength, T_h / m_h per unit mass outboard.
  const Eigen::MatrixXd per_N = G_fe + Tm_fe / tip.mass_kg;
  const Eigen::SparseMatrix<double> Ky_s = Ky.sparseView(), per_N_s = per_N.sparseView();
  const Eigen::Matrix2d phiKphi = phi.transpose() * Ky * phi, phiGphi = phi.transpose() * per_N * phi;
  const Eigen::Matrix2d at_zero = basisError(Ky_s, per_N_s, phiKphi, phiGphi, 0.0);
  out.table_min_N = kTableMin_N;
  out.table_step_N = kTableStep_N;
  for (double T = kTableMin_N; T <= kTableMax_N + 1e-9; T += kTableStep_N)
    out.basis_correction.push_back(toMat2(basisError(Ky_s, per_N_s, phiKphi, phiGphi, T) - at_zero));
  out.head_mass_kg = tip.mass_kg;
  out.head_arm_m = (b - x_c) + tip.p_TipCg_InB.x;
  return out;
}

}  // namespace golfdrive::shaft
