#include "engine/step/density_phase.hpp"

#include <cmath>

#include "engine/step/pair_loop.hpp"

namespace vesph {
namespace {

// Σ_k W(r_k) over listed entries [begin, end): one vectorised loop (arguments by
// value so that nothing in it is reached through a pointer the compiler must reload).
double kernel_sum(const PairFrame pair, std::size_t begin, std::size_t end, const QuinticKernel kernel) {
  const double cutoff2 = kernel.cutoff() * kernel.cutoff();
  double d = 0.0;
  VESPH_PAIR_SIMD_PRAGMA(reduction(+ : d))
  for (std::size_t k = begin; k < end; ++k) {
    const double r2 = pair(k).r2;
    if constexpr (!kVectorisedPairs)
      if (r2 >= cutoff2) continue;
    d += kernel.value(std::sqrt(r2));
  }
  return d;
}

}  // namespace

void compute_number_density(System& system) {
  Particles& p = system.particles;
  const QuinticKernel& kernel = system.kernel;
  const double self = kernel.value(0.0);
  const Vec3* x = p.position.data();
  const EquationOfState eos = system.equation_of_state;
  const NeighbourList& list = system.neighbours;
  const OldroydB* polymer = system.polymer ? &*system.polymer : nullptr;
  parallel_over(p.fluid_count, [&](std::size_t i) {
    const double d = self + kernel_sum(PairFrame(list, x, i), list.begin(i), list.end(i), kernel);
    p.number_density[i] = d;
    const double inverse = 1.0 / d;
    p.inverse_density[i] = inverse;
    const double pressure = eos.pressure(d);
    if (!polymer) {
      p.pressure_over_density2[i] = pressure * inverse * inverse;
    } else {
      // c is symmetric to round-off (exactly so in the direct scheme): Π's symmetric part.
      const Mat3 pi = polymer->stress_tensor(pressure, p.conformation[i]) * (inverse * inverse);
      p.stress_over_density2[i] = {pi(0, 0), pi(1, 1), pi(2, 2), 0.5 * (pi(0, 1) + pi(1, 0)),
                                   0.5 * (pi(0, 2) + pi(2, 0)), 0.5 * (pi(1, 2) + pi(2, 1))};
    }
  });
}

}  // namespace vesph
