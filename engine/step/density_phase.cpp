#include "engine/step/density_phase.hpp"

#include <cmath>

#include "engine/step/cluster_loop.hpp"
#include "engine/step/parallel_loops.hpp"
#include "engine/step/stress_term.hpp"

namespace vesph {
namespace {

// d_i = Σ_j W(r_ij) for each member of cluster c over its fluid and boundary partners,
// the self term W(0) among them. Flattened: the vector arithmetic is only fast once every call in it is
// inlined, which GCC's size heuristics otherwise stop short of.
[[gnu::flatten, gnu::noinline]] Lanes kernel_sums(const NeighbourList& list, const Vec3* x, std::size_t c,
                                          const QuinticKernel kernel) {
  Lanes sum = 0.0;
  for_each_cluster_entry(list, x, c, list.cluster_begin(c), list.cluster_end(c), [&](std::uint32_t, const Lanes&, const Lanes&, const Lanes&, const Lanes& r2) {
    sum += kernel.value(stdx::sqrt(r2));
  });
  return sum;
}

}  // namespace

void compute_number_density(System& system) {
  Particles& p = system.particles;
  const QuinticKernel kernel = system.kernel;
  const Vec3* x = p.position.data();
  const EquationOfState eos = system.equation_of_state;
  const NeighbourList& list = system.neighbours;
  const OldroydB* polymer = system.polymer ? &*system.polymer : nullptr;
  parallel_over(list.cluster_count(), [&](std::size_t c) {
    const Lanes density = kernel_sums(list, x, c, kernel);
    const std::uint32_t* members = list.cluster_members(c);
    for (std::size_t lane = 0; lane < list.cluster_size(c); ++lane) {
      const std::size_t i = members[lane];
      const double d = density[lane];
      p.number_density[i] = d;
      const double inverse = 1.0 / d;
      p.inverse_density[i] = inverse;
      const double pressure = eos.pressure(d);
      if (!polymer) {
        p.pressure_over_density2[i] = pressure * inverse * inverse;
      } else {
        p.stress_over_density2[i] =
            symmetric_part(polymer->stress_tensor(pressure, p.conformation[i]) * (inverse * inverse));
      }
    }
  }, kClusterGrain);
}

}  // namespace vesph
