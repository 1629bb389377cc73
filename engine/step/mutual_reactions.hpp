#pragma once
// Where a pass keeps the reactions of one block's mutual pairs (NeighbourList::mutual_pairs)
// until their partners' clusters come: per partner, one vector of lanes per component,
// added to lane by lane, so that a mutual entry costs a vector add rather than a sum
// over its lanes (which cost as much as the entry it saved); each partner's lanes are
// summed once, when its own cluster is finished. Per thread, as a block is one task.
// Included only by sources compiled for the build machine's vector width (core/lanes.hpp).
#include <cstddef>
#include <vector>

#include "engine/core/lanes.hpp"
#include "engine/neighbour/neighbour_list.hpp"

namespace vesph {

template <std::size_t Components>
class MutualReactions {
 public:
  // Zeroed for the lanes of clusters [first, last).
  MutualReactions(std::size_t first_cluster, std::size_t last_cluster)
      : first_slot_(first_cluster * NeighbourList::cluster_width) {
    buffer().assign((last_cluster - first_cluster) * NeighbourList::cluster_width * Components, Lanes(0.0));
    lanes_ = buffer().data();
  }
  // Component k of the partner in lane slot `slot` (NeighbourList::lane_slot).
  [[nodiscard]] Lanes& of(std::size_t slot, std::size_t k) { return lanes_[(slot - first_slot_) * Components + k]; }

 private:
  static std::vector<Lanes>& buffer() {
    thread_local std::vector<Lanes> lanes;
    return lanes;
  }
  std::size_t first_slot_;
  Lanes* lanes_;
};

}  // namespace vesph
