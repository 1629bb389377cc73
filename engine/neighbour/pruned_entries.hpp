#pragma once
// The neighbour list's entries with a member within cutoff + margin at the last prune,
// kept for the density pass between list builds (GROMACS's dynamic pruning). The list
// reaches cutoff + skin so that it stays valid until a rebuild; at any one step about a
// quarter of its entries have every lane beyond the cutoff, where W vanishes exactly. The
// density pass reads every entry it is given, so it reads these instead of the whole
// list for as long as no dropped pair can have come within the cutoff: while the largest
// displacement since the prune (the affine shear flow discounted, as for a rebuild) stays
// within half the margin, less what the flow itself closes (NeighbourList::moved_beyond).
// A dropped entry adds exact zeros, and the kept ones stay in the list's order, so the
// densities are the same bits either way; the pass prunes again whenever the copy no
// longer holds (every few steps).
#include <cmath>
#include <vector>

#include "engine/core/box.hpp"
#include "engine/neighbour/cutoff_entries.hpp"

namespace vesph {

struct PrunedEntries {
  // The margin as a fraction of the skin: a smaller one keeps fewer entries but holds for
  // fewer steps (a quarter kept 0.75 of the entries, against 0.73 within the cutoff, for
  // about a quarter of a list's life in a periodic box 30 steps after its build).
  static constexpr double margin_of_skin = 0.25;
  CutoffEntries kept;           // the list's own ranges; list_build and time: those of the prune
  std::vector<Vec3> positions;  // every particle's position at the prune
  std::size_t prunes = 0;       // made so far (the benchmarks report steps per prune)

  [[nodiscard]] std::size_t bytes() const { return kept.bytes() + positions.capacity() * sizeof(Vec3); }
};

}  // namespace vesph
