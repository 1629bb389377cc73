#include "engine/fluid/oldroyd_b.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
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
  const Vec3& l = eig.eigenvalues();  // ascending
  if (l[1] - l[0] < kCloseEigenvalues * (std::abs(l[0]) + std::abs(l[1])) ||
      l[2] - l[1] < kCloseEigenvalues * (std::abs(l[1]) + std::abs(l[2])))
    eig.compute(t);
}

}  // namespace

Mat3 advect_log_conformation(const Mat3& c, const Mat3& kappa, double h) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  decompose_symmetric(eig, c);
  const Mat3& u = eig.eigenvectors();
  const Vec3 ell = eig.eigenvalues().cwiseMax(1e-300);
  const Vec3 psi = ell.array().log();
  const Mat3 m = u.transpose() * kappa * u;  // κ in the eigenbasis of c
  // dΨ/dt in the eigenbasis: diagonal 2m_αα (stretching); off-diagonal the
  // rotation term (Ω̃Ψ̃ − Ψ̃Ω̃)_αβ written as g_αβ (ℓ_β m_αβ + ℓ_α m_βα) with
  // g = (ψ_β − ψ_α)/(ℓ_β − ℓ_α), which stays finite (→ 1/ℓ) for equal eigenvalues.
  Mat3 rate;
  for (int a = 0; a < 3; ++a) {
    rate(a, a) = 2.0 * m(a, a);
    for (int b = 0; b < 3; ++b) {
      if (a == b) continue;
      const double dl = ell[b] - ell[a];
      const double g = std::abs(dl) > 1e-10 * (ell[a] + ell[b]) ? (psi[b] - psi[a]) / dl
                                                                 : 2.0 / (ell[a] + ell[b]);
      rate(a, b) = g * (ell[b] * m(a, b) + ell[a] * m(b, a));
    }
  }
  Mat3 log_c_new = u * (psi.asDiagonal().toDenseMatrix() + h * rate) * u.transpose();
  log_c_new = 0.5 * (log_c_new + log_c_new.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Mat3> eig_new;
  decompose_symmetric(eig_new, log_c_new);
  const Vec3 exp_mu = eig_new.eigenvalues().array().exp();
  return eig_new.eigenvectors() * exp_mu.asDiagonal() * eig_new.eigenvectors().transpose();
}

Mat3 OldroydB::advance(const Mat3& c, const Mat3& kappa, double h) const {
  Mat3 advected;
  if (scheme == ConformationScheme::log) {
    advected = advect_log_conformation(c, kappa, h);
  } else {
    const Mat3 kc = kappa * c;
    advected = c + h * (kc + kc.transpose());
  }
  const double r = h / relaxation_time;
  Mat3 out = advected;
  out.diagonal().array() += r;
  return out / (1.0 + r);
}

double conformation_excess(const Mat3& c) { return c.trace() + c.inverse().trace() - 6.0; }

double OldroydB::elastic_dissipation(const Mat3& c) const {
  return viscosity / (2.0 * relaxation_time * relaxation_time) * conformation_excess(c);
}

bool is_positive_definite(const Mat3& c) {
  const double m1 = c(0, 0);
  const double m2 = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
  return m1 > 0.0 && m2 > 0.0 && c.determinant() > 0.0;
}

}  // namespace vesph
