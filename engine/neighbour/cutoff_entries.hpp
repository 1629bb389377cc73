#pragma once
// The neighbour list's entries that matter at the current positions: those with at least
// one member of their cluster within the cutoff. The list reaches cutoff + skin from each
// cluster's bounding box, so about a quarter of its entries have every lane beyond the
// cutoff, where the kernel and its derivative vanish exactly and a pair term adds exact
// zeros. The density pass, which computes every entry's distances anyway, keeps the others
// here (or, on a step where it prunes, its pruned copy, pruned_entries.hpp); the force pass
// of the same positions reads only these, and its sums come out bit for bit what the whole
// list gives. Cluster c's kept entries stay in the list's own
// ranges: fluid ones from cluster_begin(c), boundary ones from boundary_begin(c). With
// mutual pairs (NeighbourList::mutual_pairs) the fluid ones are the kept one-sided entries
// followed by the kept mutual ones, the last mutual[c] of them; the mirrored are not kept.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace vesph {

struct CutoffEntries {
  std::vector<std::uint32_t> entries;  // as many slots as the list has entries
  std::vector<std::uint32_t> fluid, boundary;  // per cluster: how many of each were kept
  std::vector<std::uint32_t> mutual;           // per cluster: how many of the fluid ones are mutual
  // What they were found for: the list build (NeighbourList::builds) and the time. The
  // force pass refuses entries of another build or time; positions moved without either
  // changing (only a test or tool could do so) need the density pass run again.
  std::size_t list_build = 0;
  double time = std::numeric_limits<double>::quiet_NaN();

  [[nodiscard]] bool found_for(std::size_t build, double at) const { return list_build == build && time == at; }
  // How many of cluster c's kept fluid entries come before its mutual ones.
  [[nodiscard]] std::size_t one_sided(std::size_t c) const { return fluid[c] - mutual[c]; }
  [[nodiscard]] std::size_t bytes() const {
    return (entries.capacity() + fluid.capacity() + boundary.capacity() + mutual.capacity()) * sizeof(std::uint32_t);
  }
};

}  // namespace vesph
