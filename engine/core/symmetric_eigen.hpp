#pragma once
#include "engine/core/box.hpp"

namespace vesph {

// A symmetric tensor's eigen-decomposition, c = U diag(ℓ) Uᵀ (ℓ ascending). The
// log-conformation update keeps the one it produced for each particle, so that the next
// update starts from it instead of decomposing c again.
struct SymmetricEigen {
  Mat3 vectors = Mat3::Identity();  // U, orthonormal columns
  Vec3 values = Vec3::Ones();       // ℓ

  // U diag(ℓ) Uᵀ, always evaluated in this one way, so that a c formed here tells by
  // exact equality that it is still this decomposition's tensor.
  [[nodiscard]] Mat3 tensor() const { return vectors * values.asDiagonal() * vectors.transpose(); }
};

// The decomposition of a symmetric tensor: in closed form, or iteratively where two
// eigenvalues meet (engine/core/symmetric_eigen.cpp says why).
SymmetricEigen symmetric_eigen(const Mat3& t);

}  // namespace vesph
