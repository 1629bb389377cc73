#pragma once
// Some of the neighbour list's entries, each cluster's kept in the list's own ranges: fluid
// ones from cluster_begin(c), boundary ones from boundary_begin(c), each in the list's order.
// With mutual pairs (NeighbourList::mutual_pairs) the fluid ones are the kept one-sided
// entries followed by the kept mutual ones, the last mutual[c] of them; the mirrored are
// not kept. The density pass keeps those with a member within a radius when it prunes
// (pruned_entries.hpp); an entry left out must add exact zeros to every pass that reads
// the copy instead of the list.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace vesph {

struct KeptEntries {
  std::vector<std::uint32_t> entries;  // as many slots as the list has entries
  std::vector<std::uint32_t> fluid, boundary;  // per cluster: how many of each were kept
  std::vector<std::uint32_t> mutual;           // per cluster: how many of the fluid ones are mutual
  // What they were kept for: the list build (NeighbourList::builds) and the time of the prune.
  std::size_t list_build = 0;
  double pruned_at = std::numeric_limits<double>::quiet_NaN();

  // How many of cluster c's kept fluid entries come before its mutual ones.
  [[nodiscard]] std::size_t one_sided(std::size_t c) const { return fluid[c] - mutual[c]; }
  [[nodiscard]] std::size_t bytes() const {
    return (entries.capacity() + fluid.capacity() + boundary.capacity() + mutual.capacity()) * sizeof(std::uint32_t);
  }
};

}  // namespace vesph
