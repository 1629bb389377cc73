#pragma once
// Where a pass keeps the reactions of one block's mutual pairs (NeighbourList::mutual_pairs)
// until their partners' clusters come: per partner, one vector of lanes per component,
// added to lane by lane, so that a mutual entry costs a vector add rather than a sum
// over its lanes (which cost as much as the entry it saved); each partner's lanes are
// summed once, when its own cluster is finished. Per thread: a block is one task, and its
// body must not call into TBB, whose waiting thread could otherwise start another block
// on the same buffer (refused, below). Cleared for each block: zeroing each slot as it is
// read instead measured no faster (results/BENCHMARKS.md, "Mutual pairs").
// Included only by sources compiled for the build machine's vector width (core/lanes.hpp).
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "engine/core/lanes.hpp"
#include "engine/neighbour/neighbour_list.hpp"

namespace vesph {

template <std::size_t Components>
class MutualReactions {
 public:
  // Zero for the lanes of clusters [first, last).
  MutualReactions(std::size_t first_cluster, std::size_t last_cluster)
      : first_slot_(first_cluster * NeighbourList::cluster_width) {
    Buffer& b = buffer();
    if (b.in_use) throw std::logic_error("MutualReactions: a second block on one thread (a block body called TBB)");
    b.lanes.assign((last_cluster - first_cluster) * NeighbourList::cluster_width * Components, Lanes(0.0));
    b.in_use = true;
    lanes_ = b.lanes.data();
  }
  ~MutualReactions() { buffer().in_use = false; }
  MutualReactions(const MutualReactions&) = delete;
  MutualReactions& operator=(const MutualReactions&) = delete;

  // Component k of the partner in lane slot `slot` (NeighbourList::lane_slot).
  [[nodiscard]] Lanes& of(std::size_t slot, std::size_t k) { return lanes_[(slot - first_slot_) * Components + k]; }
  // Its lanes summed.
  [[nodiscard]] double sum(std::size_t slot, std::size_t k) { return sum_of_all_lanes(of(slot, k)); }

 private:
  struct Buffer {
    std::vector<Lanes> lanes;
    bool in_use = false;
  };
  static Buffer& buffer() {
    thread_local Buffer b;
    return b;
  }
  std::size_t first_slot_;
  Lanes* lanes_ = nullptr;
};

}  // namespace vesph
