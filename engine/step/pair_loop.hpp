#pragma once
// The one pair traversal of the engine. Every pair term (density, momentum,
// velocity gradient, wall reaction) is evaluated inside `body`, so a step visits
// the neighbour list once per phase that has its own data dependency (density
// first, then everything that needs the densities).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "engine/neighbour/neighbour_list.hpp"

namespace vesph {

// Calls body(j, r_ij, |r_ij|²) for each listed partner j of fluid particle i that
// lies within the cutoff; r_ij = x_i − x_j taken through the listed periodic image.
template <class Body>
inline void for_each_partner(const NeighbourList& list, const Vec3* x, std::size_t i,
                             double cutoff2, Body&& body) {
  const Vec3 xi = x[i];
  const std::size_t end = list.end(i);
  for (std::size_t k = list.begin(i); k < end; ++k) {
    const std::uint32_t j = list.partner(k);
    const Vec3 r = xi - x[j] - list.image_shift(k);
    const double r2 = r.squaredNorm();
    if (r2 < cutoff2) body(j, r, r2);
  }
}

// Accumulates over every fluid particle in parallel: accumulate(i, acc) adds particle
// i's share into acc. The split is fixed (deterministic reduce, constant grain) so
// that the summation order, hence every bit of the result, does not depend on the
// number of threads. Sums too large to return per particle (per-sphere forces) use
// this form directly.
template <class Sum, class Accumulate>
inline Sum parallel_accumulate_over(std::size_t n, Accumulate&& accumulate) {
  constexpr std::size_t grain = 256;
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, n, grain), Sum{},
      [&](const tbb::blocked_range<std::size_t>& r, Sum acc) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) accumulate(i, acc);
        return acc;
      },
      [](Sum a, const Sum& b) { return a += b; });
}

// The sum of per_particle(i) -> Sum over every fluid particle.
template <class Sum, class PerParticle>
inline Sum parallel_sum_over(std::size_t n, PerParticle&& per_particle) {
  return parallel_accumulate_over<Sum>(n, [&](std::size_t i, Sum& acc) { acc += per_particle(i); });
}

template <class PerParticle>
inline void parallel_over(std::size_t n, PerParticle&& per_particle) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) per_particle(i);
  });
}

}  // namespace vesph
