#include "engine/fluid/oldroyd_b.hpp"

#include <Eigen/LU>
#include <limits>

namespace vesph {

Mat3 advect_log_conformation(const Mat3& c, const Mat3& kappa, double h) {
  // The log update with no relaxation (λ → ∞: the relaxation's (ℓ + 0)/(1 + 0) is exact).
  const OldroydB unrelaxed{.relaxation_time = std::numeric_limits<double>::infinity(), .scheme = ConformationScheme::log};
  SymmetricEigen basis;  // the identity's: the update decomposes any other c
  return unrelaxed.advance_log(c, basis, kappa, h);
}

Mat3 OldroydB::advance_log(const Mat3& c, SymmetricEigen& basis, const Mat3& kappa, double h) const {
  Mat3 next = c;
  advance_log_lanes(&next, &basis, &kappa, 1, h);
  return next;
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
