#include "engine/step/density_phase.hpp"

#include <cmath>

#include "engine/step/cluster_loop.hpp"
#include "engine/step/entry_source.hpp"
#include "engine/step/mutual_reactions.hpp"
#include "engine/step/parallel_loops.hpp"
#include "engine/step/stress_term.hpp"

namespace vesph {
namespace {

// d_i = Σ_j W(r_ij) for each member of cluster c over its fluid and boundary partners,
// the self term W(0) among them, read from `from`. On a prune (Prune, from the whole
// list), as each entry's distances are at hand, those with a lane closer than `prune_r2`
// are copied into `prune_into` without a branch: each is written, the count advancing only
// for those kept. A mutual entry (Mutual) also adds its W, from the members only, to the
// partner's lanes in `reactions`. Flattened: the vector arithmetic is only fast once every
// call in it is inlined, which GCC's size heuristics otherwise stop short of.
template <bool Prune, bool Mutual>
[[gnu::flatten, gnu::noinline]] Lanes kernel_sums(const NeighbourList& list, const Vec3* x, std::size_t c,
                                                  const QuinticKernel kernel, const EntrySource from,
                                                  KeptEntries& prune_into, const Lanes prune_r2,
                                                  MutualReactions<1>* reactions) {
  Lanes sum = 0.0;
  const std::uint32_t* entries = from.entries;
  std::uint32_t* kept = prune_into.entries.data();
  const std::size_t fluid_begin = list.cluster_begin(c), boundary_begin = list.boundary_begin(c);
  std::size_t fluid_end = fluid_begin, boundary_end = boundary_begin;
  auto keep = [&](std::size_t k, const Lanes& r2) {
    if constexpr (Prune) {
      std::size_t& end = k < boundary_begin ? fluid_end : boundary_end;
      kept[end] = entries[k];
      end += stdx::any_of(r2 < prune_r2) ? 1 : 0;
    }
  };
  auto own_side = [&](std::size_t k, std::uint32_t, const Lanes&, const Lanes&, const Lanes&, const Lanes& r2) {
    sum += kernel.value(stdx::sqrt(r2));
    keep(k, r2);
  };
  const std::size_t mutual_begin = from.mutual_begin(list, c);
  for_each_cluster_entry_of(list, entries, x, c, fluid_begin, mutual_begin, own_side);
  const std::size_t one_sided_end = fluid_end;
  if constexpr (Mutual) {
    const Lanes members = member_lanes(list.cluster_size(c));
    for_each_cluster_entry_of(list, entries, x, c, mutual_begin, from.fluid_end(list, c),
                              [&](std::size_t k, std::uint32_t j, const Lanes&, const Lanes&, const Lanes&,
                                  const Lanes& r2) {
      const Lanes w = kernel.value(stdx::sqrt(r2));
      sum += w;
      reactions->of(list.lane_slot(j), 0) += w * members;
      keep(k, r2);
    });
  }
  for_each_cluster_entry_of(list, entries, x, c, boundary_begin, from.boundary_end(list, c), own_side);
  if constexpr (Prune) {
    prune_into.fluid[c] = static_cast<std::uint32_t>(fluid_end - fluid_begin);
    prune_into.mutual[c] = static_cast<std::uint32_t>(fluid_end - one_sided_end);
    prune_into.boundary[c] = static_cast<std::uint32_t>(boundary_end - boundary_begin);
  }
  return sum;
}

void size_for(KeptEntries& copy, const NeighbourList& list) {
  copy.entries.resize(list.entry_count());
  copy.fluid.resize(list.cluster_count());
  copy.boundary.resize(list.cluster_count());
  copy.mutual.resize(list.cluster_count());
}

}  // namespace

void compute_number_density(System& system) {
  Particles& p = system.particles;
  const QuinticKernel kernel = system.kernel;
  const Vec3* x = p.position.data();
  const EquationOfState eos = system.equation_of_state;
  const NeighbourList& list = system.neighbours;
  const PolymerLaw* polymer = system.polymer ? &*system.polymer : nullptr;
  // The pruned copy holds while no dropped pair has closed in by more than the margin.
  // Kept: an entry with a lane closer than cutoff + margin, by a relative 1e-9 of the
  // cutoff, so that each one dropped is still beyond the cutoff with q = r/h ≥ 3 beyond
  // rounding, where W and W' are exactly zero.
  PrunedEntries& pruned = system.pruned;
  const double margin = PrunedEntries::margin_of_skin * system.neighbour_skin;
  const double keep = kernel.cutoff() * (1.0 + 1e-9) + margin;
  const bool prune = pruned.kept.list_build != list.builds() || !(system.time >= pruned.kept.pruned_at) ||
                     list.moved_beyond(p.position, pruned.positions, margin, system.time - pruned.kept.pruned_at);
  if (prune) size_for(pruned.kept, list);
  const EntrySource from{prune ? list.entries() : pruned.kept.entries.data(), prune ? nullptr : &pruned.kept};
  const Lanes prune_r2(keep * keep);
  // Mutual pairs: what earlier clusters of the block added (null without).
  auto density_of_cluster = [&](std::size_t c, MutualReactions<1>* reactions) {
    auto sums = [&]<bool Prune>() {
      return reactions ? kernel_sums<Prune, true>(list, x, c, kernel, from, pruned.kept, prune_r2, reactions)
                       : kernel_sums<Prune, false>(list, x, c, kernel, from, pruned.kept, prune_r2, reactions);
    };
    const Lanes density = prune ? sums.template operator()<true>() : sums.template operator()<false>();
    const std::uint32_t* members = list.cluster_members(c);
    for (std::size_t lane = 0; lane < list.cluster_size(c); ++lane) {
      const std::size_t i = members[lane];
      const double d = reactions ? density[lane] + reactions->sum(list.lane_slot(i), 0) : density[lane];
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
  };
  if (list.mutual_pairs()) {
    // A block's mutual pairs add to its own later clusters only: one task a block, in order.
    parallel_over(list.block_count(), [&](std::size_t b) {
      const std::size_t first = list.block_begin(b), last = list.block_end(b);
      MutualReactions<1> reactions(first, last);
      for (std::size_t c = first; c < last; ++c) density_of_cluster(c, &reactions);
    }, 1);
  } else {
    parallel_over(list.cluster_count(), [&](std::size_t c) { density_of_cluster(c, nullptr); }, kClusterGrain);
  }
  // The force pass of these positions reads the pruned copy too (compute_forces).
  pruned.density_pass_time = system.time;
  if (prune) {
    pruned.kept.list_build = list.builds();
    pruned.kept.pruned_at = system.time;
    pruned.positions = p.position;
    ++pruned.prunes;
  }
}

}  // namespace vesph
