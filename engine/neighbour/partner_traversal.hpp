#pragma once
// One fluid particle's partners, one at a time (scalar): for analyses that need them so,
// such as the neighbour-list test and the benchmark's neighbour count. The passes use the
// vectorised cluster traversal (engine/step/cluster_loop.hpp) instead.
#include "engine/neighbour/neighbour_list.hpp"

namespace vesph {

// Calls body(j, r_ij, |r_ij|²) for every partner j of fluid particle i within the
// cutoff (i itself left out), read from its cluster's list: fluid partners first,
// then boundary ones; r_ij = x_i − x_j through the listed periodic image.
template <class Body>
inline void for_each_partner(const NeighbourList& list, const Vec3* x, std::size_t i,
                             double cutoff2, Body&& body) {
  const std::size_t c = list.cluster_of(i);
  const std::uint32_t* entries = list.entries();
  const Vec3 xi = x[i];
  for (std::size_t k = list.cluster_begin(c); k < list.cluster_end(c); ++k) {
    const std::uint32_t e = entries[k], j = NeighbourList::index_of(e);
    const std::uint32_t image = NeighbourList::image_of(e);
    if (j == i && image == NeighbourList::unshifted_image) continue;
    const Vec3 r = xi - x[j] - list.shift_of_image()[image];
    const double r2 = r.squaredNorm();
    if (r2 < cutoff2) body(j, r, r2);
  }
}

}  // namespace vesph
