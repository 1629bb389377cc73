#pragma once
// near_diagonal_eigen (engine/core/symmetric_eigen.hpp) for eight tensors at once, one in each
// lane. Included only by sources compiled for the build machine, as lanes.hpp.
#include "engine/core/lane_matrix.hpp"
#include "engine/core/symmetric_eigen.hpp"

namespace vesph {

// Diagonalises each lane's symmetric w: on return w's diagonal holds the eigenvalues and
// r the rotation with w_in = r diag(w) rᵀ, lane by lane, each lane's bits its own whatever
// the other lanes hold. Returns the sweeps the batch took.
NearDiagonalSweeps near_diagonal_eigen_lanes(LaneMat3& w, LaneMat3& r);

}  // namespace vesph
