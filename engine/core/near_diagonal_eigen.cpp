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
// does not. A rotation writes only the lanes it rotates, so a lane that is done keeps its
// bits while others go on, and no lane's result depends on its neighbours.
#include "engine/core/near_diagonal_eigen.hpp"

#include <limits>

#include "engine/core/symmetric_eigen.hpp"

namespace vesph {

namespace {

using Mask = Lanes::mask_type;

// An off-diagonal entry below kNegligible·(1 + |m_pp| + |m_qq|) is round-off: m is log c,
// dimensionless and near 0 where c is near I, and an entry ε there moves c by about ℓε. A
// non-finite entry never is (the lane runs to the general solver, which leaves it non-finite
// for the stability check to name).
constexpr double kNegligible = 0x1p-56;  // 1.4e-17
// Below this |ρ| the series is exact to 1e-20.
constexpr double kSmallAngle = 1e-3;
// Exact sweeps after which a tensor still not diagonal goes to the general solver (cyclic
// Jacobi on a 3×3 tensor takes four or five from any start, so only a non-finite one does).
constexpr int kMaxSweeps = 8;
constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};

Mask negligible(const LaneMat3& w, int p, int q) {
  const Lanes bound = kNegligible * (1.0 + stdx::abs(w(p, p)) + stdx::abs(w(q, q)));
  return stdx::abs(w(p, q)) <= bound && bound < std::numeric_limits<double>::infinity();
}

Mask small_angle(const LaneMat3& w, int p, int q) { return stdx::abs(w(p, q)) < kSmallAngle * stdx::abs(w(q, q) - w(p, p)); }

struct LaneRotation {
  Lanes cos, sin;
  Mask lanes;  // where it rotates
};

// The rotation that zeroes w_pq in the lanes `use`, for small angles: t = tan θ from
// t = ρ(1 − t²) as the series ρ − ρ³ + 2ρ⁵, cos = 1 − t²/2 + 3t⁴/8.
LaneRotation small_angle_rotation(const LaneMat3& w, int p, int q, const Mask& use) {
  const Lanes rho = w(p, q) / (w(q, q) - w(p, p));
  const Lanes rho2 = rho * rho;
  const Lanes t = rho * (1.0 - rho2 * (1.0 - 2.0 * rho2));
  const Lanes t2 = t * t;
  const Lanes cos = 1.0 - t2 * (0.5 - 0.375 * t2);
  return {cos, t * cos, use};
}

// The same at any angle, |θ| ≤ π/4: t the smaller root of t² + 2θ̂t − 1 = 0 with
// θ̂ = (w_qq − w_pp)/(2w_pq).
LaneRotation exact_rotation(const LaneMat3& w, int p, int q, const Mask& use) {
  const Lanes theta = (w(q, q) - w(p, p)) / (2.0 * w(p, q));
  Lanes t = 1.0 / (stdx::abs(theta) + stdx::sqrt(theta * theta + 1.0));
  where(theta < 0.0, t) = -t;
  where(stdx::abs(theta) > 1e150, t) = 0.5 / theta;  // θ̂² would overflow
  const Lanes cos = 1.0 / stdx::sqrt(t * t + 1.0);
  return {cos, t * cos, use};
}

// w ← Gᵀ w G and r ← r G for the rotation G in (p, q), every entry of w transformed, in the
// rotation's lanes only.
void rotate(LaneMat3& w, LaneMat3& r, int p, int q, const LaneRotation& g) {
  const int o = 3 - p - q;
  const Lanes &c = g.cos, &s = g.sin;
  const Mask& on = g.lanes;
  const Lanes app = w(p, p), aqq = w(q, q), apq = w(p, q), aop = w(o, p), aoq = w(o, q);
  where(on, w(p, p)) = c * c * app - 2.0 * c * s * apq + s * s * aqq;
  where(on, w(q, q)) = s * s * app + 2.0 * c * s * apq + c * c * aqq;
  where(on, w(p, q)) = (c * c - s * s) * apq + c * s * (app - aqq);
  where(on, w(o, p)) = c * aop - s * aoq;
  where(on, w(o, q)) = s * aop + c * aoq;
  w(q, p) = w(p, q);
  w(p, o) = w(o, p);
  w(q, o) = w(o, q);
  for (int i = 0; i < 3; ++i) {
    const Lanes rip = r(i, p), riq = r(i, q);
    where(on, r(i, p)) = c * rip - s * riq;
    where(on, r(i, q)) = s * rip + c * riq;
  }
}

// Sweeps of small-angle rotations until every lane is diagonal (counted in `sweeps`); returns
// the lanes it gave up on, where an angle was not small.
Mask small_angle_sweeps(LaneMat3& w, LaneMat3& r, int& sweeps) {
  Mask large(false);
  for (int& sweep = sweeps;; ++sweep) {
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

// Cyclic sweeps of exact rotations in the lanes `lanes` (counted in `sweeps`); returns those
// still not diagonal after kMaxSweeps.
Mask exact_sweeps(LaneMat3& w, LaneMat3& r, const Mask& lanes, int& sweeps) {
  for (int& sweep = sweeps;; ++sweep) {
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

NearDiagonalSweeps near_diagonal_eigen_lanes(LaneMat3& w, LaneMat3& r) {
  NearDiagonalSweeps sweeps;
  const LaneMat3 w_start = w;
  const LaneMat3 identity = lane_identity();
  r = identity;
  const Mask large = small_angle_sweeps(w, r, sweeps.small_angle);
  if (stdx::none_of(large)) return sweeps;
  select_where(large, w, w_start);
  select_where(large, r, identity);
  const Mask unsolved = exact_sweeps(w, r, large, sweeps.exact);
  for (std::size_t l = 0; l < Lanes::size(); ++l) {
    if (!unsolved[l]) continue;
    const SymmetricEigen e = symmetric_eigen(lane_of<Mat3>(w_start, l));
    set_lane(r, l, e.vectors);
    set_lane(w, l, Mat3(e.values.asDiagonal()));
  }
  sweeps.general_solver = stdx::any_of(unsolved);
  return sweeps;
}

SymmetricEigen near_diagonal_eigen(const Mat3& m, NearDiagonalSweeps* sweeps) {
  // m in lane 0; the others hold zero, diagonal already.
  LaneMat3 w = lane_matrix([&](std::size_t l, int i, int j) { return l == 0 ? m(i, j) : 0.0; });
  LaneMat3 r;
  const NearDiagonalSweeps taken = near_diagonal_eigen_lanes(w, r);
  if (sweeps) *sweeps = taken;
  return {lane_of<Mat3>(r, 0), Vec3(w(0, 0)[0], w(1, 1)[0], w(2, 2)[0])};
}

}  // namespace vesph
