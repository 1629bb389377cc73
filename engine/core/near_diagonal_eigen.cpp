// The decomposition of nearly diagonal symmetric tensors by Jacobi rotations, in lanes.
//
// The log-conformation update writes log c + h dΨ/dt in the eigenbasis of the c it starts
// from, where the off-diagonal entries are of the order of the step's change ε. There each
// rotation angle is small, |ρ| = |m_pq/(m_qq − m_pp)| ≪ 1: the three rotations of a sweep
// are computed at once from a series (a division each, no square root), applied in turn,
// and leave off-diagonal entries of order ε²; two sweeps reach round-off. Where two
// eigenvalues nearly meet (c near I, a double eigenvalue) an angle is not small: such a lane
// starts again from its tensor with exact rotations, each from the current tensor (cyclic
// Jacobi, Golub & Van Loan §8.5), which stay accurate there, where the closed-form solver
// does not. A lane that is done takes identity rotations (cos = 1, sin = 0: exact no-ops)
// while others go on, so its bits do not depend on its neighbours.
#include "engine/core/near_diagonal_eigen.hpp"

#include "engine/core/symmetric_eigen.hpp"

namespace vesph {

namespace {

using Mask = Lanes::mask_type;

// An off-diagonal entry below kNegligible·(1 + |m_pp| + |m_qq|) is round-off: m is log c,
// dimensionless and near 0 where c is near I, and an entry ε there moves c by about ℓε.
constexpr double kNegligible = 0x1p-56;  // 1.4e-17
// Below this |ρ| the series is exact to 1e-20.
constexpr double kSmallAngle = 1e-3;
// Sweeps after which a tensor still not diagonal (far from it to begin with: a step beyond
// the explicit limit h|κ| ≪ 1) goes to the general solver.
constexpr int kMaxSweeps = 8;
constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};

Mask negligible(const LaneMat3& w, int p, int q) {
  return stdx::abs(w(p, q)) <= kNegligible * (1.0 + stdx::abs(w(p, p)) + stdx::abs(w(q, q)));
}

Mask small_angle(const LaneMat3& w, int p, int q) { return stdx::abs(w(p, q)) < kSmallAngle * stdx::abs(w(q, q) - w(p, p)); }

struct LaneRotation {
  Lanes cos, sin;
};

// The rotation that zeroes w_pq in the lanes `use` (the identity in the others), for small
// angles: t = tan θ from t = ρ(1 − t²) as the series ρ − ρ³ + 2ρ⁵, cos = 1 − t²/2 + 3t⁴/8.
LaneRotation small_angle_rotation(const LaneMat3& w, int p, int q, const Mask& use) {
  Lanes rho = w(p, q) / (w(q, q) - w(p, p));
  where(!use, rho) = 0.0;
  const Lanes rho2 = rho * rho;
  const Lanes t = rho * (1.0 - rho2 * (1.0 - 2.0 * rho2));
  const Lanes t2 = t * t;
  const Lanes cos = 1.0 - t2 * (0.5 - 0.375 * t2);
  return {cos, t * cos};
}

// The same at any angle, |θ| ≤ π/4: t the smaller root of t² + 2θ̂t − 1 = 0 with
// θ̂ = (w_qq − w_pp)/(2w_pq).
LaneRotation exact_rotation(const LaneMat3& w, int p, int q, const Mask& use) {
  const Lanes theta = (w(q, q) - w(p, p)) / (2.0 * w(p, q));
  Lanes t = 1.0 / (stdx::abs(theta) + stdx::sqrt(theta * theta + 1.0));
  where(theta < 0.0, t) = -t;
  where(stdx::abs(theta) > 1e150, t) = 0.5 / theta;  // θ̂² would overflow
  where(!use, t) = 0.0;
  const Lanes cos = 1.0 / stdx::sqrt(t * t + 1.0);
  return {cos, t * cos};
}

// w ← Gᵀ w G and r ← r G for the rotation G in (p, q), every entry of w transformed.
void rotate(LaneMat3& w, LaneMat3& r, int p, int q, const LaneRotation& g) {
  const int o = 3 - p - q;
  const Lanes &c = g.cos, &s = g.sin;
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

// Sweeps of small-angle rotations until every lane is diagonal; returns the lanes it gave up
// on, where an angle was not small.
Mask small_angle_sweeps(LaneMat3& w, LaneMat3& r) {
  Mask large(false);
  for (int sweep = 0;; ++sweep) {
    Mask open(false), rotating[3];
    for (int k = 0; k < 3; ++k) {
      const auto [p, q] = kPairs[k];
      const Mask needed = !negligible(w, p, q);
      large |= needed && !small_angle(w, p, q);
      open |= needed;
      rotating[k] = needed;
    }
    const Mask active = open && !large;
    if (stdx::none_of(active)) return large;
    if (sweep == kMaxSweeps) return large | active;
    LaneRotation g[3];
    for (int k = 0; k < 3; ++k) g[k] = small_angle_rotation(w, kPairs[k][0], kPairs[k][1], rotating[k] && !large);
    for (int k = 0; k < 3; ++k) rotate(w, r, kPairs[k][0], kPairs[k][1], g[k]);
  }
}

// Cyclic sweeps of exact rotations in the lanes `lanes`; returns those still not diagonal
// after kMaxSweeps.
Mask exact_sweeps(LaneMat3& w, LaneMat3& r, const Mask& lanes) {
  for (int sweep = 0;; ++sweep) {
    Mask open(false);
    for (const auto& [p, q] : kPairs) open |= !negligible(w, p, q);
    const Mask active = open && lanes;
    if (stdx::none_of(active) || sweep == kMaxSweeps) return active;
    for (const auto& [p, q] : kPairs) {
      const Mask use = lanes && !negligible(w, p, q);
      rotate(w, r, p, q, exact_rotation(w, p, q, use));
      where(use, w(p, q)) = 0.0;
      where(use, w(q, p)) = 0.0;
    }
  }
}

}  // namespace

void near_diagonal_eigen_lanes(LaneMat3& w, LaneMat3& r) {
  const LaneMat3 w_start = w;
  const LaneMat3 identity = lane_identity();
  r = identity;
  const Mask large = small_angle_sweeps(w, r);
  if (stdx::none_of(large)) return;
  select_where(large, w, w_start);
  select_where(large, r, identity);
  const Mask unsolved = exact_sweeps(w, r, large);
  for (std::size_t l = 0; l < Lanes::size(); ++l) {
    if (!unsolved[l]) continue;
    const SymmetricEigen e = symmetric_eigen(lane_of<Mat3>(w_start, l));
    set_lane(r, l, e.vectors);
    set_lane(w, l, Mat3(e.values.asDiagonal()));
  }
}

SymmetricEigen near_diagonal_eigen(const Mat3& m) {
  // m in lane 0; the others hold zero, diagonal already.
  LaneMat3 w = lane_matrix([&](std::size_t l, int i, int j) { return l == 0 ? m(i, j) : 0.0; });
  LaneMat3 r;
  near_diagonal_eigen_lanes(w, r);
  return {lane_of<Mat3>(r, 0), Vec3(w(0, 0)[0], w(1, 1)[0], w(2, 2)[0])};
}

}  // namespace vesph
