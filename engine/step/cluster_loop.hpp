#pragma once
// The fluid–fluid pair traversal: a cluster's members in the lanes of one vector,
// each listed partner's data read once and broadcast against all of them, so the
// pair arithmetic runs on contiguous registers instead of gathered loads. Included
// only by the pair passes' sources, which are compiled for the build machine's
// vector width (eight doubles: one AVX-512 register, two AVX2 ones).
#include <experimental/simd>

#include "engine/neighbour/neighbour_list.hpp"

namespace vesph {

namespace stdx = std::experimental;
using Lanes = stdx::simd<double, stdx::simd_abi::deduce_t<double, NeighbourList::cluster_width>>;

// Lane l holds value(members[l]).
template <class Value>
[[nodiscard]] inline Lanes lanes_of(const std::uint32_t* members, Value&& value) {
  return Lanes([&](auto lane) { return value(members[lane]); });
}

// Sum of the first `count` lanes (the cluster's members; the rest repeat the last one).
[[nodiscard]] inline double sum_of_lanes(const Lanes& v, std::size_t count) {
  double s = 0.0;
  for (std::size_t lane = 0; lane < count; ++lane) s += v[lane];
  return s;
}

// 1/r for the pair force: a member listed against itself (r = 0) gets a finite value,
// which multiplies the exact zeros of e and W'(0) there.
[[nodiscard]] inline Lanes pair_inverse_distance(const Lanes& r) { return 1.0 / stdx::max(r, Lanes(1e-150)); }

// Calls body(j, rx, ry, rz, r2) for listed entries [k_begin, k_end) of cluster c, with
// r = x_member − x_j through the entry's image in the lanes. Entries beyond the
// cutoff and each member against itself are not skipped: the kernel and its
// derivative vanish exactly there, so every body must contribute zero at them.
template <class Body>
inline void for_each_cluster_entry(const NeighbourList& list, const Vec3* x, std::size_t c, std::size_t k_begin,
                                   std::size_t k_end, Body&& body) {
  const std::uint32_t* m = list.cluster_members(c);
  const Lanes xi = lanes_of(m, [&](std::uint32_t i) { return x[i].x(); });
  const Lanes yi = lanes_of(m, [&](std::uint32_t i) { return x[i].y(); });
  const Lanes zi = lanes_of(m, [&](std::uint32_t i) { return x[i].z(); });
  const std::uint32_t* entries = list.entries();
  const Vec3* shift = list.shift_of_image().data();
  for (std::size_t k = k_begin; k < k_end; ++k) {
    const std::uint32_t e = entries[k];
    const std::uint32_t j = NeighbourList::index_of(e);
    const Vec3 xj = x[j] + shift[NeighbourList::image_of(e)];
    const Lanes rx = xi - xj.x(), ry = yi - xj.y(), rz = zi - xj.z();
    body(j, rx, ry, rz, rx * rx + ry * ry + rz * rz);
  }
}

}  // namespace vesph
