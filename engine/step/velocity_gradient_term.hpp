#pragma once
// One partner's term of the SPH velocity gradient κ_i = −Σ_j (W'/d) v_ij eᵀ for the lanes
// of a cluster (d = d_j for a fluid partner, d_i for a boundary one), row-major into nine
// lanes. The force pass, the flow-field observer and the energy budget all call it.
#include <array>

#include "engine/core/lanes.hpp"

namespace vesph {

// `kappa`: nine Lanes, indexable (an array of them, or a pass's lanes kept for a partner).
template <class Nine>
inline void add_velocity_gradient_term(Nine&& kappa, const Lanes& w_over_d, const Lanes& vx,
                                       const Lanes& vy, const Lanes& vz, const Lanes& ex, const Lanes& ey,
                                       const Lanes& ez) {
  const Lanes wx = w_over_d * vx, wy = w_over_d * vy, wz = w_over_d * vz;
  kappa[0] -= wx * ex; kappa[1] -= wx * ey; kappa[2] -= wx * ez;
  kappa[3] -= wy * ex; kappa[4] -= wy * ey; kappa[5] -= wy * ez;
  kappa[6] -= wz * ex; kappa[7] -= wz * ey; kappa[8] -= wz * ez;
}

}  // namespace vesph
