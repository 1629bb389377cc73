#include "engine/core/symmetric_eigen.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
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

bool negligible(double off, double a, double b) {
  return std::abs(off) <= kNegligibleOffDiagonal * (1.0 + std::abs(a) + std::abs(b));
}

// A plane rotation in (p, q): cos and sin of θ, and t = tan θ.
struct Rotation {
  double t, cos, sin;
};

bool small_angle(double app, double aqq, double apq) { return std::abs(apq) < kSmallRotation * std::abs(aqq - app); }

// The small-angle rotation that zeroes m_pq: the series t = ρ − ρ³ + 2ρ⁵ (of t = ρ(1 − t²),
// tan 2θ = 2ρ) and cos = 1 − t²/2 + 3t⁴/8, exact to 1e-20 there, cost one division.
Rotation small_zeroing_rotation(double app, double aqq, double apq) {
  const double rho = apq / (aqq - app), rho2 = rho * rho;
  const double t = rho * (1.0 - rho2 * (1.0 - 2.0 * rho2));
  const double t2 = t * t;
  const double cos = 1.0 - t2 * (0.5 - 0.375 * t2);
  return {t, cos, t * cos};
}

// The rotation that zeroes m_pq at any angle, |θ| ≤ π/4: t the smaller root of
// t² + 2θ̂t − 1 = 0, θ̂ = (m_qq − m_pp)/(2m_pq) (Golub & Van Loan §8.5).
Rotation zeroing_rotation(double app, double aqq, double apq) {
  if (small_angle(app, aqq, apq)) return small_zeroing_rotation(app, aqq, apq);
  const double theta = (aqq - app) / (2.0 * apq);
  const double t = std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
  const double cos = 1.0 / std::sqrt(t * t + 1.0);
  return {t, cos, t * cos};
}

constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};

// m ← Gᵀ m G and r ← r G for the rotation G in (p, q), every entry of m transformed (the
// pair's own entry falls to zero only if g was computed from it).
void rotate(Mat3& m, Mat3& r, int p, int q, const Rotation& g) {
  const int o = 3 - p - q;
  const double c = g.cos, s = g.sin;
  const double app = m(p, p), aqq = m(q, q), apq = m(p, q), aop = m(o, p), aoq = m(o, q);
  m(p, p) = c * c * app - 2.0 * c * s * apq + s * s * aqq;
  m(q, q) = s * s * app + 2.0 * c * s * apq + c * c * aqq;
  m(p, q) = m(q, p) = (c * c - s * s) * apq + c * s * (app - aqq);
  m(o, p) = m(p, o) = c * aop - s * aoq;
  m(o, q) = m(q, o) = s * aop + c * aoq;
  for (int k = 0; k < 3; ++k) {
    const double rkp = r(k, p), rkq = r(k, q);
    r(k, p) = c * rkp - s * rkq;
    r(k, q) = s * rkp + c * rkq;
  }
}

}  // namespace

SymmetricEigen near_diagonal_eigen(const Mat3& m_in) {
  Mat3 m = m_in;
  Mat3 r = Mat3::Identity();
  for (int sweep = 0; sweep < kMaxJacobiSweeps; ++sweep) {
    bool diagonal = true, small = true;
    for (const auto& [p, q] : kPairs) {
      if (negligible(m(p, q), m(p, p), m(q, q))) continue;
      diagonal = false;
      small = small && small_angle(m(p, p), m(q, q), m(p, q));
    }
    if (diagonal) return {r, m.diagonal()};
    if (small) {
      // Every angle small: the three rotations are computed from this m at once (their
      // divisions overlap) and then applied in turn. Each leaves its pair an entry of
      // second order in the off-diagonal part, which the next sweep takes.
      Rotation g[3];
      for (int k = 0; k < 3; ++k) {
        const auto [p, q] = kPairs[k];
        g[k] = negligible(m(p, q), m(p, p), m(q, q)) ? Rotation{0.0, 1.0, 0.0}
                                                     : small_zeroing_rotation(m(p, p), m(q, q), m(p, q));
      }
      for (int k = 0; k < 3; ++k) rotate(m, r, kPairs[k][0], kPairs[k][1], g[k]);
    } else {
      // Near-equal eigenvalues: cyclic Jacobi, each rotation from the current m, exact.
      for (const auto& [p, q] : kPairs)
        if (!negligible(m(p, q), m(p, p), m(q, q))) {
          rotate(m, r, p, q, zeroing_rotation(m(p, p), m(q, q), m(p, q)));
          m(p, q) = m(q, p) = 0.0;
        }
    }
  }
  // Not diagonal after kMaxJacobiSweeps: far from it to begin with; the general solver decides.
  return symmetric_eigen(m_in);
}

SymmetricEigen symmetric_eigen(const Mat3& t) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  decompose_symmetric(eig, t);
  return {eig.eigenvectors(), eig.eigenvalues()};
}

}  // namespace vesph
