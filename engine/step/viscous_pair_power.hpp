#pragma once
// The power the viscous term of the momentum equation (2.1) dissipates in one pair, in
// units of (D+2)η_s and before the factor 1/d_i that makes Σ_i θ_i/d_i the power lost:
// the discrete θ_i^visc of (3.1), written once for the observers. w = W'(r_ij)/d, the
// partner's density d_j for a fluid pair and i's own d_i for a boundary pair (the
// boundary particle carries i's density).
#include "engine/core/lanes.hpp"

namespace vesph {

// Fluid pair, i's half: −(W'/d_j)(e·v_ij)²/r_ij. With the 1/r_ij the printed (3.1) drops,
// Σ_i θ_i/d_i is exactly Σ_i v_i·f_i^visc over the fluid pairs.
[[nodiscard]] inline Lanes fluid_pair_viscous_power(const Lanes& w, const Lanes& e_dot_v, const Lanes& inv_r) {
  return -w * e_dot_v * e_dot_v * inv_r;
}

// Boundary pair, all of it (the boundary particle has no share of its own): the force
// f = 2(D+2)η_s (W'/d_i²)(e·(v_i − v_j*))/r e acts on i, −f on the boundary particle,
// which moves with its rigid velocity S(x_j); the pair dissipates −f·(v_i − S(x_j)).
// e_dot_v_no_slip = e·(v_i − v_j*), e_dot_v_rigid = e·(v_i − S(x_j)).
[[nodiscard]] inline Lanes boundary_pair_viscous_power(const Lanes& w, const Lanes& e_dot_v_no_slip,
                                                       const Lanes& e_dot_v_rigid, const Lanes& inv_r) {
  return -2.0 * w * e_dot_v_no_slip * e_dot_v_rigid * inv_r;
}

}  // namespace vesph
