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

// The sweeps near_diagonal_eigen took: small-angle ones, then, where an angle was not small,
// exact ones from the start; and whether a tensor still not diagonal went to symmetric_eigen.
struct NearDiagonalSweeps {
  int small_angle = 0;
  int exact = 0;
  bool general_solver = false;
};

// The decomposition of a symmetric tensor that is already nearly diagonal, by Jacobi
// rotations from the identity: small-angle ones where they suffice, exact ones where two
// eigenvalues nearly meet. `vectors` is the rotation R with m = R diag(values) Rᵀ; values
// keep the diagonal's order to within the rotations' mixing. This is the lane form
// (engine/core/near_diagonal_eigen.cpp, which says why; the log update runs it on eight
// tensors at once) on one tensor: for tests and single tensors.
SymmetricEigen near_diagonal_eigen(const Mat3& m, NearDiagonalSweeps* sweeps = nullptr);

}  // namespace vesph
