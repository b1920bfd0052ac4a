#pragma once
// Internal to shaft/: the Eigen-based pieces shared by beam_fe.cpp and
// modal_basis.cpp. Include only from Eigen translation units.
#include <Eigen/Dense>

#include <vector>

#include "shaft/beam.h"

namespace golfdrive::shaft {

/// 5×5 mass matrix of the tip body on the tip DOFs (v, v', w, w', φ).
Eigen::MatrixXd tipBodyMassMatrix(const TipBody& tip);

/// Frequencies of K x = λ M x, each attributed to the DOF family (0: y
/// bending, 1: z bending, 2: twist) holding most of its kinetic energy.
BeamModes modesOf(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M,
                  const std::vector<int>& family_of_dof);

/// 4-point Gauss–Legendre on [0, 1], exact to degree 7: the nodes
/// (1 ± ξ_i)/2 and half the weights of the [−1, 1] rule (Abramowitz &
/// Stegun Table 25.4: ξ = 0.339981043584856, 0.861136311594053;
/// w = 0.652145154862546, 0.347854845137454).
inline constexpr double kGauss4X[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                                       0.9305681557970263};
inline constexpr double kGauss4W[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
                                       0.1739274225687269};

inline constexpr int kDofPerNode = 5;  // v, v', w, w', φ per node

/// FE matrices of the shaft alone between the clamp and the tip, clamped
/// DOFs removed: node k (k = 1..elements) holds DOFs 5(k−1) .. 5(k−1)+4,
/// so the tip node's are the last five. G = ∫ N'ᵀ N' on the bending DOFs
/// (the axial foreshortening ½ ∫ (v'² + w'²)).
struct FeMatrices {
  Eigen::MatrixXd K, M, G;
  int tip = 0;  ///< first DOF of the tip node
};
FeMatrices assembleFe(const ShaftProfile& shaft, const Clamp& clamp, int elements);

/// DOF family of each FE DOF (0: y bending, 1: z bending, 2: twist).
std::vector<int> feFamilies(int dofs);

/// The Ritz basis the modal element carries (modal_basis.cpp), for the
/// geometric-stiffness projection: the lead-plane shapes (columns ψ1, ψ2)
/// on the (v, v') DOFs of every free node of `fe`, built on a mesh of
/// modalBasisElements() elements.
Eigen::MatrixXd leadPlaneRitzBasis(const FeMatrices& fe, const TipBody& tip);
int modalBasisElements();

/// Throws InputError for a non-physical shaft, tip or clamp.
void validateBeam(const ShaftProfile& shaft, const TipBody& tip, const Clamp& clamp);

}  // namespace golfdrive::shaft
