#include "engine/core/symmetric_eigen.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace vesph {

namespace {

// The eigen-decomposition of a symmetric 3×3 tensor: in closed form (Eigen's computeDirect:
// trigonometric eigenvalues, eigenvectors from cross products), about half the cost of the
// iterative solver. Its eigenvectors lose accuracy as two eigenvalues approach each other
// (a tensor with a double eigenvalue, off its axes, is reconstructed 1e-5 off relative to a
// step's update); there the iterative solver takes over. With kCloseEigenvalues the advance
// stays within 1e-8 of a step's update on random, stretched and nearly degenerate tensors
// (tests/engine/conformation_update_test.cpp).
constexpr double kCloseEigenvalues = 1e-3;

void decompose_symmetric(Eigen::SelfAdjointEigenSolver<Mat3>& eig, const Mat3& t) {
  eig.computeDirect(t);
  // computeDirect works on t − (Tr t/3) I scaled by its largest entry, so its error grows
  // with a gap small against the spread of the eigenvalues (an isotropic t has none).
  const Vec3& l = eig.eigenvalues();  // ascending
  const double spread = l[2] - l[0];
  if (l[1] - l[0] <= kCloseEigenvalues * spread || l[2] - l[1] <= kCloseEigenvalues * spread) eig.compute(t);
}

}  // namespace

SymmetricEigen symmetric_eigen(const Mat3& t) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  decompose_symmetric(eig, t);
  return {eig.eigenvectors(), eig.eigenvalues()};
}

}  // namespace vesph
