#include "engine/step/density_phase.hpp"

#include <cmath>

#include "engine/step/pair_loop.hpp"

namespace vesph {

void compute_number_density(System& system) {
  Particles& p = system.particles;
  const QuinticKernel& kernel = system.kernel;
  const double self = kernel.value(0.0);
  const Vec3* x = p.position.data();
  const double cutoff2 = kernel.cutoff() * kernel.cutoff();
  const EquationOfState eos = system.equation_of_state;
  const NeighbourList& list = system.neighbours;
  parallel_over(p.fluid_count, [&](std::size_t i) {
    double d = self;
    for_each_partner(list, x, i, cutoff2, [&](std::uint32_t, const Vec3&, double r2) { d += kernel.value(std::sqrt(r2)); });
    p.number_density[i] = d;
    const double inverse = 1.0 / d;
    p.inverse_density[i] = inverse;
    p.pressure_over_density2[i] = eos.pressure(d) * inverse * inverse;
  });
}

}  // namespace vesph
