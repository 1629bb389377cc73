#include "engine/step/density_phase.hpp"

#include <cmath>

#include "engine/step/pair_loop.hpp"

namespace vesph {

void compute_number_density(System& system) {
  Particles& p = system.particles;
  const QuinticKernel& kernel = system.kernel;
  const double self = kernel.value(0.0);
  const Vec3* x = p.position.data();
  const EquationOfState eos = system.equation_of_state;
  const NeighbourList& list = system.neighbours;
  parallel_over(p.fluid_count, [&](std::size_t i) {
    // Every listed entry, inside the cutoff or in the skin: W vanishes exactly
    // beyond the cutoff, and a loop without the test has no branch to mispredict.
    double d = self;
    for_each_listed(list, x, i, [&](std::uint32_t, const Vec3& r) { d += kernel.value(r.norm()); });
    p.number_density[i] = d;
    const double inverse = 1.0 / d;
    p.inverse_density[i] = inverse;
    p.pressure_over_density2[i] = eos.pressure(d) * inverse * inverse;
  });
}

}  // namespace vesph
