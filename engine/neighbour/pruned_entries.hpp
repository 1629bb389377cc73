#pragma once
// The neighbour list's entries with a member within cutoff + margin at the last prune,
// kept for the pair passes between list builds (GROMACS's dynamic pruning). The list
// reaches cutoff + skin so that it stays valid until a rebuild; at any one step about a
// quarter of its entries have every lane beyond the cutoff, where W and W' vanish exactly.
// The passes read every entry they are given, so both read these instead of the whole
// list for as long as no dropped pair can have come within the cutoff: while the largest
// displacement since the prune (the affine shear flow discounted, as for a rebuild) stays
// within half the margin, less what the flow itself closes (NeighbourList::moved_beyond).
// A dropped entry adds exact zeros, and the kept ones stay in the list's order, so the
// densities and forces are the same bits either way; the density pass, which runs first
// at each step's positions, prunes again whenever the copy no longer holds (every few
// steps), and the force pass reads the copy only at the positions of that pass.
#include <cmath>
#include <limits>
#include <vector>

#include "engine/core/box.hpp"
#include "engine/neighbour/kept_entries.hpp"

namespace vesph {

struct PrunedEntries {
  // The margin as a fraction of the skin: a smaller one keeps fewer entries but holds for
  // fewer steps (a quarter kept 0.75 of the entries, against 0.73 within the cutoff, for
  // about a quarter of a list's life in a periodic box 30 steps after its build).
  static constexpr double margin_of_skin = 0.25;
  KeptEntries kept;             // the list's own ranges
  std::vector<Vec3> positions;  // every particle's position at the prune
  std::size_t prunes = 0;       // made so far (the benchmarks report steps per prune)
  // The time of the last density pass, which read the copy or renewed it there: the
  // force pass reads it only for the positions of that pass.
  double density_pass_time = std::numeric_limits<double>::quiet_NaN();

  // Whether the copy holds for the positions of list build `build` at time `at` that the
  // density pass has seen.
  [[nodiscard]] bool holds_for(std::size_t build, double at) const {
    return kept.list_build == build && density_pass_time == at;
  }
  [[nodiscard]] std::size_t bytes() const { return kept.bytes() + positions.capacity() * sizeof(Vec3); }
};

}  // namespace vesph
