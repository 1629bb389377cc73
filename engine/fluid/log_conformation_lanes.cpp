// The log-conformation update (Fattal & Kupferman's rotation-stretching split, then the
// backward-Euler relaxation) for up to eight particles at once, one in each lane. A
// particle's update is a long chain of dependent operations (products in its eigenbasis,
// rotations that re-diagonalise log c); eight particles side by side fill the vector units
// that one particle leaves idle. Each lane computes exactly what it would alone, so a
// particle's bits do not depend on which particles share its batch.
#include <experimental/simd>

#include "engine/core/lanes.hpp"
#include "engine/fluid/oldroyd_b.hpp"

namespace vesph {

namespace {

using Mask = Lanes::mask_type;

struct LaneMat3 {
  Lanes e[3][3];
  Lanes& operator()(int i, int j) { return e[i][j]; }
  const Lanes& operator()(int i, int j) const { return e[i][j]; }
};

// Lane l holds entry(l, i, j) at (i, j).
template <class Entry>
LaneMat3 lane_matrix(Entry&& entry) {
  LaneMat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = Lanes([&](auto l) { return entry(std::size_t(l), i, j); });
  return m;
}

LaneMat3 product(const LaneMat3& a, const LaneMat3& b) {
  LaneMat3 c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  return c;
}

LaneMat3 transposed_product(const LaneMat3& a, const LaneMat3& b) {  // aᵀ b
  LaneMat3 c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c(i, j) = a(0, i) * b(0, j) + a(1, i) * b(1, j) + a(2, i) * b(2, j);
  return c;
}

// U diag(ℓ) Uᵀ: the tensor a kept decomposition stands for. Evaluated only here, so that a
// c formed here tells by exact equality that it is still its decomposition's tensor.
LaneMat3 tensor_of(const LaneMat3& u, const Lanes (&ell)[3]) {
  LaneMat3 t;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      t(i, j) = u(i, 0) * ell[0] * u(j, 0) + u(i, 1) * ell[1] * u(j, 1) + u(i, 2) * ell[2] * u(j, 2);
      t(j, i) = t(i, j);
    }
  return t;
}

// The sweeps of small-angle rotations that re-diagonalise log c in c's old eigenbasis: the
// lane form of near_diagonal_eigen's small-angle path (engine/core/symmetric_eigen.cpp says
// why it converges in two or three). On return `w` is diagonal to round-off and `r` holds
// the rotation in the lanes that `needs_scalar` leaves false; in the others (an angle not
// small: two eigenvalues nearly meet) near_diagonal_eigen decides, lane by lane.
void diagonalise_small_angles(LaneMat3& w, LaneMat3& r, Mask& needs_scalar) {
  constexpr int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int sweep = 0;; ++sweep) {
    Mask open(false);
    Lanes t[3], cos[3], sin[3];
    for (int k = 0; k < 3; ++k) {
      const int p = pairs[k][0], q = pairs[k][1];
      const Lanes app = w(p, p), aqq = w(q, q), apq = w(p, q);
      const Mask negligible = stdx::abs(apq) <= kNegligibleOffDiagonal * (1.0 + stdx::abs(app) + stdx::abs(aqq));
      const Mask small = stdx::abs(apq) < kSmallRotation * stdx::abs(aqq - app);
      needs_scalar |= !negligible && !small;
      open |= !negligible;
      // The identity rotation (t = 0, cos = 1, sin = 0: an exact no-op) where the entry is
      // already round-off, or where the lane goes to the scalar solver.
      Lanes rho = apq / (aqq - app);
      where(negligible || !small, rho) = 0.0;
      const Lanes rho2 = rho * rho;
      t[k] = rho * (1.0 - rho2 * (1.0 - 2.0 * rho2));
      const Lanes t2 = t[k] * t[k];
      cos[k] = 1.0 - t2 * (0.5 - 0.375 * t2);
      sin[k] = t[k] * cos[k];
    }
    const Mask active = open && !needs_scalar;
    if (stdx::none_of(active)) return;
    if (sweep == kMaxJacobiSweeps) {
      needs_scalar |= active;
      return;
    }
    for (int k = 0; k < 3; ++k) {
      const int p = pairs[k][0], q = pairs[k][1], o = 3 - p - q;
      const Lanes c = cos[k], s = sin[k];
      const Lanes app = w(p, p), aqq = w(q, q), apq = w(p, q), aop = w(o, p), aoq = w(o, q);
      w(p, p) = c * c * app - 2.0 * c * s * apq + s * s * aqq;
      w(q, q) = s * s * app + 2.0 * c * s * apq + c * c * aqq;
      w(p, q) = w(q, p) = (c * c - s * s) * apq + c * s * (app - aqq);
      w(o, p) = w(p, o) = c * aop - s * aoq;
      w(o, q) = w(q, o) = s * aop + c * aoq;
      for (int i = 0; i < 3; ++i) {
        const Lanes rip = r(i, p), riq = r(i, q);
        r(i, p) = c * rip - s * riq;
        r(i, q) = s * rip + c * riq;
      }
    }
  }
}

}  // namespace

void OldroydB::advance_log_lanes(Mat3* c, SymmetricEigen* basis, const Mat3* kappa, std::size_t count,
                                 double h) const {
  // Lanes past `count` hold the identity, at rest: their results are not stored.
  const auto vectors = [&](std::size_t l, int i, int j) { return l < count ? basis[l].vectors(i, j) : double(i == j); };
  LaneMat3 u = lane_matrix(vectors);
  Lanes ell[3];
  for (int a = 0; a < 3; ++a) ell[a] = Lanes([&](auto l) { return l < count ? basis[l].values[a] : 1.0; });

  // A c that is not its kept decomposition's (the first update, a changed c) is decomposed.
  const LaneMat3 kept = tensor_of(u, ell);
  for (std::size_t l = 0; l < count; ++l) {
    bool same = true;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) same = same && c[l](i, j) == kept(i, j)[l];
    if (same) continue;
    basis[l] = symmetric_eigen(c[l]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) u(i, j)[l] = basis[l].vectors(i, j);
    for (int a = 0; a < 3; ++a) ell[a][l] = basis[l].values[a];
  }

  Lanes psi[3];
  for (int a = 0; a < 3; ++a) {
    ell[a] = stdx::max(ell[a], Lanes(1e-300));
    psi[a] = stdx::log(ell[a]);
  }
  const LaneMat3 k = lane_matrix([&](std::size_t l, int i, int j) { return l < count ? kappa[l](i, j) : 0.0; });
  const LaneMat3 m = transposed_product(u, product(k, u));  // κ in the eigenbasis of c
  // log c + h dΨ/dt in the eigenbasis of c. dΨ/dt: diagonal 2m_αα (stretching);
  // off-diagonal the rotation term (Ω̃Ψ̃ − Ψ̃Ω̃)_αβ written as g_αβ (ℓ_β m_αβ + ℓ_α m_βα)
  // with g = (ψ_β − ψ_α)/(ℓ_β − ℓ_α), which stays finite (→ 1/ℓ) for equal eigenvalues
  // and is symmetric in α, β, as the term is.
  LaneMat3 w;
  for (int a = 0; a < 3; ++a) {
    w(a, a) = psi[a] + 2.0 * h * m(a, a);
    for (int b = a + 1; b < 3; ++b) {
      const Lanes dl = ell[b] - ell[a];
      Lanes g = (psi[b] - psi[a]) / dl;
      where(!(stdx::abs(dl) > 1e-10 * (ell[a] + ell[b])), g) = 2.0 / (ell[a] + ell[b]);
      w(a, b) = w(b, a) = h * g * (ell[b] * m(a, b) + ell[a] * m(b, a));
    }
  }

  // Diagonal but for the step's change, so rotations from c's basis diagonalise it.
  LaneMat3 r = lane_matrix([](std::size_t, int i, int j) { return double(i == j); });
  Mask needs_scalar(false);
  LaneMat3 w_start = w;
  diagonalise_small_angles(w, r, needs_scalar);
  for (std::size_t l = 0; l < count; ++l) {
    if (!needs_scalar[l]) continue;
    Mat3 wl;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) wl(i, j) = w_start(i, j)[l];
    const SymmetricEigen in_basis = near_diagonal_eigen(wl);
    for (int i = 0; i < 3; ++i) {
      w(i, i)[l] = in_basis.values[i];
      for (int j = 0; j < 3; ++j) r(i, j)[l] = in_basis.vectors(i, j);
    }
  }

  // The advected c's decomposition, then the backward-Euler relaxation (c + rI)/(1 + r),
  // which keeps the eigenvectors: each eigenvalue relaxes.
  LaneMat3 u_next = product(u, r);
  // One Newton step of the polar decomposition, U ← U + U(I − UᵀU)/2, keeps U orthonormal
  // to round-off over any number of updates: a rotation by t below √ulp has cos rounded to 1,
  // so without it each such rotation lengthens U's columns by t²/2 (≈ 2.5e-17 per update
  // measured, 1e-10 over a long run).
  const LaneMat3 gram = transposed_product(u_next, u_next);
  LaneMat3 half_defect;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) half_defect(i, j) = 0.5 * (double(i == j) - gram(i, j));
  const LaneMat3 correction = product(u_next, half_defect);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) u_next(i, j) += correction(i, j);
  const double relax = h / relaxation_time;
  Lanes ell_next[3];
  for (int a = 0; a < 3; ++a) ell_next[a] = (stdx::exp(w(a, a)) + relax) / (1.0 + relax);
  const LaneMat3 c_next = tensor_of(u_next, ell_next);
  for (std::size_t l = 0; l < count; ++l)
    for (int i = 0; i < 3; ++i) {
      basis[l].values[i] = ell_next[i][l];
      for (int j = 0; j < 3; ++j) {
        basis[l].vectors(i, j) = u_next(i, j)[l];
        c[l](i, j) = c_next(i, j)[l];
      }
    }
}

}  // namespace vesph
