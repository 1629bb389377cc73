#pragma once
// The SPH pair between boundary particles of two different bodies (sphere–sphere,
// sphere–wall; docs/model.md §5). A gap narrower than about dx holds no fluid particle, so
// the bodies' boundary particles would see fluid pressure on every side but the gap's,
// and the background pressure would push them together. Letting the two bodies'
// boundary particles interact as fluid at the reference state fills that hole: each
// carries the pressure P(n0) of the form's equation of state at the number density n0 = ρ0/m
// of the lattice (the background pressure P0 in the momentum form; c_s²(ρ0 − m d_b) in the
// transport form, whose fluid fills its volume at d_b ≤ n0: near 1 % of ρ0c_s² round spheres;
// the fluid next to a body sits above that form's zero mean, and with zero here a sphere
// started 0.1a from a wall was pushed to 0.004a by strain 12, tests/engine/body_pairs_test.cpp),
// and the solvent viscous term of the momentum equation (2.1) acts on the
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

  static BodyPairLaw from(const QuinticKernel& kernel, const EquationOfState& eos, const Solvent& solvent) {
    const double n0 = eos.rest_number_density();
    return {kernel, 2.0 * eos.pressure(n0) / (n0 * n0), solvent.pair_coefficient() / (n0 * n0)};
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
