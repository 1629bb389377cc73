#pragma once
// The SPH pair between boundary particles of two different bodies (sphere–sphere,
// sphere–wall; docs/model.md §5). A gap narrower than about dx holds no fluid particle, so
// the bodies' boundary particles would see fluid pressure on every side but the gap's,
// and the background pressure would push them together. Letting the two bodies'
// boundary particles interact as fluid at the reference state fills that hole: each
// carries the background pressure P0 = P(n0) at the number density n0 = ρ0/m of the
// lattice, and the solvent viscous term of the momentum equation (2.1) acts on the
// difference of their rigid-body velocities. The pair is central, so it conserves
// linear and angular momentum. The polymer stress of the squeezed-out fluid is not
// represented (it is what the lubrication model is for).
#include "engine/core/box.hpp"
#include "engine/fluid/equation_of_state.hpp"
#include "engine/fluid/solvent.hpp"
#include "engine/kernel/quintic.hpp"

namespace vesph {

struct BodyPairLaw {
  QuinticKernel kernel;
  double pressure_term = 0.0;  // 2 P0 / n0²
  double viscous = 0.0;        // 2(D+2) η_s / n0²

  // `carried_density`: the number density whose pressure the boundary particles carry, n0 in
  // the momentum form (P0), the fluid's mean d_b in the transport form (zero pressure there:
  // at n0 it would be c_s²(ρ0 − m d_b), 1.2 % of ρ0c_s² in the single-sphere box, a spurious
  // repulsion between close bodies). Both weigh the pair at n0, the bodies' own lattice.
  static BodyPairLaw from(const QuinticKernel& kernel, const EquationOfState& eos, const Solvent& solvent,
                          double carried_density) {
    const double n0 = eos.rest_number_density();
    return {kernel, 2.0 * eos.pressure(carried_density) / (n0 * n0), solvent.pair_coefficient() / (n0 * n0)};
  }

  // Force on particle b from b', r = x_b − x_b' (0 < |r| < r_cut), v = v_b − v_b'.
  [[nodiscard]] Vec3 force(const Vec3& r, const Vec3& v) const {
    const double distance = r.norm();
    const Vec3 e = r / distance;
    const double dw = kernel.derivative(distance);  // ≤ 0
    return (viscous * dw * e.dot(v) / distance - dw * pressure_term) * e;
  }

  // The power the pair's viscous term dissipates, −f_visc·v ≥ 0.
  [[nodiscard]] double viscous_dissipation(const Vec3& r, const Vec3& v) const {
    const double distance = r.norm();
    const double ev = r.dot(v) / distance;
    return -viscous * kernel.derivative(distance) * ev * ev / distance;
  }
};

}  // namespace vesph
