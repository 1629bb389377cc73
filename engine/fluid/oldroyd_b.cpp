#include "engine/fluid/oldroyd_b.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

namespace vesph {

namespace {

// The upper-convected advance of log c from c's decomposition: the decomposition of the
// advected c (before relaxation).
SymmetricEigen advect_log_eigen(const SymmetricEigen& c, const Mat3& kappa, double h) {
  const Mat3& u = c.vectors;
  const Vec3 ell = c.values.cwiseMax(1e-300);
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
  SymmetricEigen advected = symmetric_eigen(log_c_new);
  advected.values = advected.values.array().exp();
  return advected;
}

}  // namespace

Mat3 advect_log_conformation(const Mat3& c, const Mat3& kappa, double h) {
  return advect_log_eigen(symmetric_eigen(c), kappa, h).tensor();
}

Mat3 OldroydB::advance_log(const Mat3& c, SymmetricEigen& basis, const Mat3& kappa, double h) const {
  if (c != basis.tensor()) basis = symmetric_eigen(c);
  SymmetricEigen next = advect_log_eigen(basis, kappa, h);
  // Backward-Euler relaxation (c + rI)/(1 + r) keeps the eigenvectors: each eigenvalue relaxes.
  const double r = h / relaxation_time;
  next.values = (next.values.array() + r) / (1.0 + r);
  basis = next;
  return basis.tensor();
}

Mat3 OldroydB::advance(const Mat3& c, const Mat3& kappa, double h) const {
  if (scheme == ConformationScheme::log) {
    SymmetricEigen basis;  // the identity's: advance_log decomposes any other c
    return advance_log(c, basis, kappa, h);
  }
  const Mat3 kc = kappa * c;
  Mat3 out = c + h * (kc + kc.transpose());
  const double r = h / relaxation_time;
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
