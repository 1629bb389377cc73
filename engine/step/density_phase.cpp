#include "engine/step/density_phase.hpp"

#include <cmath>

#include "engine/step/cluster_loop.hpp"
#include "engine/step/parallel_loops.hpp"
#include "engine/step/stress_term.hpp"

namespace vesph {
namespace {

// d_i = Σ_j W(r_ij) for each member of cluster c over its fluid and boundary partners,
// the self term W(0) among them; and, as each entry's distances are at hand, the entries
// with a member within the cutoff copied into `within` (cutoff_entries.hpp), without a
// branch: every entry is written and the count advances only for those kept. Flattened:
// the vector arithmetic is only fast once every call in it is inlined, which GCC's size
// heuristics otherwise stop short of.
[[gnu::flatten, gnu::noinline]] Lanes kernel_sums(const NeighbourList& list, const Vec3* x, std::size_t c,
                                                  const QuinticKernel kernel, const Lanes keep_r2,
                                                  CutoffEntries& within) {
  Lanes sum = 0.0;
  const std::uint32_t* entries = list.entries();
  std::uint32_t* kept = within.entries.data();
  const std::size_t fluid_begin = list.cluster_begin(c), boundary_begin = list.boundary_begin(c);
  std::size_t fluid_end = fluid_begin, boundary_end = boundary_begin;
  for_each_cluster_entry_of(list, entries, x, c, fluid_begin, list.cluster_end(c),
                            [&](std::size_t k, std::uint32_t, const Lanes&, const Lanes&, const Lanes&, const Lanes& r2) {
                              sum += kernel.value(stdx::sqrt(r2));
                              const std::size_t near = stdx::any_of(r2 < keep_r2) ? 1 : 0;
                              std::size_t& end = k < boundary_begin ? fluid_end : boundary_end;
                              kept[end] = entries[k];
                              end += near;
                            });
  within.fluid[c] = static_cast<std::uint32_t>(fluid_end - fluid_begin);
  within.boundary[c] = static_cast<std::uint32_t>(boundary_end - boundary_begin);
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
  CutoffEntries& within = system.within_cutoff;
  within.entries.resize(list.entry_count());
  within.fluid.resize(list.cluster_count());
  within.boundary.resize(list.cluster_count());
  // Kept: an entry with a lane closer than the cutoff, by a relative 1e-9 so that every
  // entry dropped has q = r/h ≥ 3 beyond rounding, where W' is exactly zero.
  const double keep = kernel.cutoff() * (1.0 + 1e-9);
  const Lanes keep_r2 = keep * keep;
  parallel_over(list.cluster_count(), [&](std::size_t c) {
    const Lanes density = kernel_sums(list, x, c, kernel, keep_r2, within);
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
  within.list_build = list.builds();
  within.time = system.time;
}

}  // namespace vesph
