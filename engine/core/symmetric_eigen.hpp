#pragma once
#include "engine/core/box.hpp"

namespace vesph {

// A symmetric tensor's eigen-decomposition, c = U diag(ℓ) Uᵀ (ℓ in no set order). The
// log-conformation update keeps the one it produced for each particle, so that the next
// update starts from it instead of decomposing c again.
struct SymmetricEigen {
  Mat3 vectors = Mat3::Identity();  // U, orthonormal columns
  Vec3 values = Vec3::Ones();       // ℓ
};

// The decomposition of a symmetric tensor: in closed form, or iteratively where two
// eigenvalues meet (engine/core/symmetric_eigen.cpp says why).
SymmetricEigen symmetric_eigen(const Mat3& t);

// The decomposition of a symmetric tensor that is already nearly diagonal, by Jacobi
// rotations from the identity. The log-conformation update writes log c + h dΨ/dt in the
// eigenbasis of the c it starts from, where the off-diagonal entries are of the order of the
// step's change: there each sweep's three rotations are small-angle, computed at once by a
// series (a division each, no square root or trigonometric function), and two sweeps bring
// the entries to round-off. Where two eigenvalues nearly meet it turns to exact cyclic
// Jacobi rotations, which stay accurate there, where the closed form does not. Here
// `vectors` is the rotation R with m = R diag(values) Rᵀ; values keep the diagonal's order
// to within the rotations' mixing.
SymmetricEigen near_diagonal_eigen(const Mat3& m);

// near_diagonal_eigen's constants, shared with the log-conformation update's lane form
// (engine/fluid/log_conformation_lanes.cpp):
// - an off-diagonal entry below kNegligibleOffDiagonal·(1 + |m_pp| + |m_qq|) is round-off:
//   m is log c, dimensionless and near 0 where c is near I, and an entry ε moves c by ≈ ℓε;
// - a rotation is small-angle where |m_pq| < kSmallRotation·|m_qq − m_pp|, as in every
//   sweep but where two eigenvalues nearly meet;
// - after kMaxJacobiSweeps sweeps a tensor still not diagonal (a step far beyond the explicit
//   limit h|κ| ≪ 1) goes to the general solver; a near-diagonal one needs two or three, as
//   the off-diagonal part falls quadratically from one sweep to the next.
inline constexpr double kNegligibleOffDiagonal = 0x1p-56;  // 1.4e-17
inline constexpr double kSmallRotation = 1e-3;
inline constexpr int kMaxJacobiSweeps = 8;

}  // namespace vesph
