#pragma once
// Where a pass reads a cluster's entries from: the list itself, or the density pass's pruned
// copy (engine/neighbour/pruned_entries.hpp), which keeps them in the list's own ranges (fluid
// from cluster_begin, boundary from boundary_begin). Fluid: one-sided ones up to mutual_begin,
// then mutual ones up to fluid_end (none without mutual pairs); the list's mirrored ones after
// them are not read.
#include <cstddef>
#include <cstdint>

#include "engine/neighbour/kept_entries.hpp"
#include "engine/neighbour/neighbour_list.hpp"
#include "engine/neighbour/pruned_entries.hpp"

namespace vesph {

struct EntrySource {
  const std::uint32_t* entries;
  const KeptEntries* pruned;  // the pruned copy between prunes; null: the whole list
  [[nodiscard]] std::size_t mutual_begin(const NeighbourList& list, std::size_t c) const {
    return pruned ? list.cluster_begin(c) + pruned->one_sided(c) : list.mutual_begin(c);
  }
  [[nodiscard]] std::size_t fluid_end(const NeighbourList& list, std::size_t c) const {
    return pruned ? list.cluster_begin(c) + pruned->fluid[c] : list.mirrored_begin(c);
  }
  [[nodiscard]] std::size_t boundary_end(const NeighbourList& list, std::size_t c) const {
    return pruned ? list.boundary_begin(c) + pruned->boundary[c] : list.cluster_end(c);
  }
};

// The entries at the positions of time `at`: the density pass's pruned copy where it holds for
// them (the pass ran there), the whole list otherwise. Dropped entries add exact zeros, so
// either gives the same bits.
[[nodiscard]] inline EntrySource entries_at(const NeighbourList& list, const PrunedEntries& pruned, double at) {
  if (pruned.holds_for(list.builds(), at)) return {pruned.kept.entries.data(), &pruned.kept};
  return {list.entries(), nullptr};
}

}  // namespace vesph
