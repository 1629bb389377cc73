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
// rotations from the identity: small-angle ones where they suffice, exact ones where two
// eigenvalues nearly meet (engine/core/near_diagonal_eigen.cpp says why; it holds the lane
// form, for eight tensors at once, that this runs with one). `vectors` is the rotation R
// with m = R diag(values) Rᵀ; values keep the diagonal's order to within the rotations' mixing.
SymmetricEigen near_diagonal_eigen(const Mat3& m);

}  // namespace vesph
