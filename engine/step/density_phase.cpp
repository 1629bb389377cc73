#include "engine/step/density_phase.hpp"

#include <cmath>

#include "engine/step/cluster_loop.hpp"
#include "engine/step/parallel_loops.hpp"
#include "engine/step/stress_term.hpp"

namespace vesph {
namespace {

// Where a cluster's entries are read from: the list itself, or the pruned copy, which keeps
// them in the list's own ranges (fluid from cluster_begin, boundary from boundary_begin).
struct EntrySource {
  const std::uint32_t* entries;
  const CutoffEntries* pruned;  // null: the whole list
  [[nodiscard]] std::size_t fluid_end(const NeighbourList& list, std::size_t c) const {
    return pruned ? list.cluster_begin(c) + pruned->fluid[c] : list.boundary_begin(c);
  }
  [[nodiscard]] std::size_t boundary_end(const NeighbourList& list, std::size_t c) const {
    return pruned ? list.boundary_begin(c) + pruned->boundary[c] : list.cluster_end(c);
  }
};

// An entry kept when a lane is closer than `r2`: written in every case, the count
// advancing only for those kept, so that the copy needs no branch.
struct EntryCopy {
  CutoffEntries& into;
  Lanes r2;
};

// d_i = Σ_j W(r_ij) for each member of cluster c over its fluid and boundary partners,
// the self term W(0) among them, read from `from`; and, as each entry's distances are at
// hand, the entries the force pass of these positions reads copied without a branch:
// between prunes those with a member within the cutoff into `within` (cutoff_entries.hpp),
// on a prune (Prune) those within cutoff + margin into the pruned copy, which the force
// pass then reads instead (its few extra entries add exact zeros). One copy a pass: a
// second cost a prune pass 40 % more. Flattened: the vector arithmetic is only fast once every call in it is inlined,
// which GCC's size heuristics otherwise stop short of.
template <bool Prune>
[[gnu::flatten, gnu::noinline]] Lanes kernel_sums(const NeighbourList& list, const Vec3* x, std::size_t c,
                                                  const QuinticKernel kernel, const EntrySource from,
                                                  const EntryCopy within, const EntryCopy pruned) {
  Lanes sum = 0.0;
  const std::uint32_t* entries = from.entries;
  std::uint32_t* kept = within.into.entries.data();
  std::uint32_t* kept_pruned = pruned.into.entries.data();
  const std::size_t fluid_begin = list.cluster_begin(c), boundary_begin = list.boundary_begin(c);
  std::size_t fluid_end = fluid_begin, boundary_end = boundary_begin;
  std::size_t pruned_fluid_end = fluid_begin, pruned_boundary_end = boundary_begin;
  auto body = [&](std::size_t k, std::uint32_t, const Lanes&, const Lanes&, const Lanes&, const Lanes& r2) {
    sum += kernel.value(stdx::sqrt(r2));
    const bool fluid = k < boundary_begin;
    if constexpr (Prune) {
      std::size_t& pruned_end = fluid ? pruned_fluid_end : pruned_boundary_end;
      kept_pruned[pruned_end] = entries[k];
      pruned_end += stdx::any_of(r2 < pruned.r2) ? 1 : 0;
    } else {
      std::size_t& end = fluid ? fluid_end : boundary_end;
      kept[end] = entries[k];
      end += stdx::any_of(r2 < within.r2) ? 1 : 0;
    }
  };
  for_each_cluster_entry_of(list, entries, x, c, fluid_begin, from.fluid_end(list, c), body);
  for_each_cluster_entry_of(list, entries, x, c, boundary_begin, from.boundary_end(list, c), body);
  if constexpr (Prune) {
    pruned.into.fluid[c] = static_cast<std::uint32_t>(pruned_fluid_end - fluid_begin);
    pruned.into.boundary[c] = static_cast<std::uint32_t>(pruned_boundary_end - boundary_begin);
  } else {
    within.into.fluid[c] = static_cast<std::uint32_t>(fluid_end - fluid_begin);
    within.into.boundary[c] = static_cast<std::uint32_t>(boundary_end - boundary_begin);
  }
  return sum;
}

void size_for(CutoffEntries& copy, const NeighbourList& list) {
  copy.entries.resize(list.entry_count());
  copy.fluid.resize(list.cluster_count());
  copy.boundary.resize(list.cluster_count());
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
  size_for(within, list);
  // Kept: an entry with a lane closer than the cutoff, by a relative 1e-9 so that every
  // entry dropped has q = r/h ≥ 3 beyond rounding, where W' is exactly zero.
  const double keep = kernel.cutoff() * (1.0 + 1e-9);
  // The pruned copy holds while no dropped pair has closed in by more than the margin, so
  // each one dropped is still beyond `keep`, where W is exactly zero.
  PrunedEntries& pruned = system.pruned;
  const double margin = PrunedEntries::margin_of_skin * system.neighbour_skin;
  const bool prune = pruned.kept.list_build != list.builds() || !(system.time >= pruned.kept.time) ||
                     list.moved_beyond(p.position, pruned.positions, margin, system.time - pruned.kept.time);
  if (prune) size_for(pruned.kept, list);
  const EntrySource from{prune ? list.entries() : pruned.kept.entries.data(), prune ? nullptr : &pruned.kept};
  const EntryCopy within_copy{within, Lanes(keep * keep)}, pruned_copy{pruned.kept, Lanes((keep + margin) * (keep + margin))};
  parallel_over(list.cluster_count(), [&](std::size_t c) {
    const Lanes density = prune ? kernel_sums<true>(list, x, c, kernel, from, within_copy, pruned_copy)
                                : kernel_sums<false>(list, x, c, kernel, from, within_copy, pruned_copy);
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
  // The force pass of these positions reads the copy just made (compute_forces).
  CutoffEntries& made = prune ? pruned.kept : within;
  made.list_build = list.builds();
  made.time = system.time;
  if (prune) {
    pruned.positions = p.position;
    ++pruned.prunes;
  }
}

}  // namespace vesph
