#pragma once
// The one pair traversal of the engine. Every pair term (density, momentum,
// velocity gradient, wall reaction) is evaluated inside `body`, so a step visits
// the neighbour list once per phase that has its own data dependency (density
// first, then everything that needs the densities).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "engine/neighbour/neighbour_list.hpp"

// The fluid–fluid pair loops are vectorised over the listed partners with gathers.
// Measured on the project's machine (results/BENCHMARKS.md): with AVX-512 the density
// and force passes run 1.9× faster than the scalar loop; with AVX2's 4-wide gathers
// they run slower than it, so below AVX-512 the loops stay scalar.
// The scalar loops skip the skin's entries beyond the cutoff, which the vector loops
// evaluate (to exact zeros) rather than branch on.
#define VESPH_PRAGMA(x) _Pragma(#x)
// VESPH_SIMD_PAIRS forces the vector loops below AVX-512 (how the AVX2 variant was measured).
#if defined(__AVX512F__) || defined(VESPH_SIMD_PAIRS)
#define VESPH_PAIR_SIMD_PRAGMA(clause) VESPH_PRAGMA(omp simd clause)
namespace vesph { inline constexpr bool kVectorisedPairs = true; }
#else
#define VESPH_PAIR_SIMD_PRAGMA(clause)
namespace vesph { inline constexpr bool kVectorisedPairs = false; }
#endif

namespace vesph {

// The pair geometry of listed entry k seen from fluid particle i, in a form a loop
// over k vectorises (plain doubles, the image unpacked by shifts): the fluid–fluid
// parts of the density and force passes run as `omp simd` loops over it. Entries
// beyond the cutoff need no branch there: the kernel and its derivative are exactly
// zero for r ≥ r_cut.
struct PairGeometry {
  std::uint32_t j;
  double rx, ry, rz, r2;  // r_ij = x_i − x_j through the listed image
};

class PairFrame {
 public:
  PairFrame(const NeighbourList& list, const Vec3* x, std::size_t i)
      : entries_(list.entries()),
        x_(x->data()),
        shift_of_image_(list.shift_of_image().data()),
        xi_{x[i].x(), x[i].y(), x[i].z()},
        period_{list.period().x(), list.period().y(), list.period().z()} {}

  [[nodiscard]] PairGeometry operator()(std::size_t k) const {
    const std::uint32_t e = entries_[k];
    const std::uint32_t j = e & NeighbourList::index_mask;
    // 32-bit offsets (3j < 2³¹ for the list's 2²⁶ indices) so that the loads become gathers.
    const std::int32_t o = 3 * static_cast<std::int32_t>(j);
    double sx, sy, sz;  // the image's shift: unpacked arithmetically in vector loops, looked up in scalar ones
    if constexpr (kVectorisedPairs) {
      sx = NeighbourList::image_along(e, 0) * period_[0];
      sy = NeighbourList::image_along(e, 1) * period_[1];
      sz = NeighbourList::image_along(e, 2) * period_[2];
    } else {
      const Vec3& s = shift_of_image_[e >> NeighbourList::index_bits];
      sx = s.x(), sy = s.y(), sz = s.z();
    }
    const double rx = xi_[0] - x_[o] - sx;
    const double ry = xi_[1] - x_[o + 1] - sy;
    const double rz = xi_[2] - x_[o + 2] - sz;
    return {j, rx, ry, rz, rx * rx + ry * ry + rz * rz};
  }

 private:
  const std::uint32_t* entries_;
  const double* x_;
  const Vec3* shift_of_image_;
  double xi_[3], period_[3];
};

// Calls body(j, r_ij, |r_ij|²) for listed entries [k_begin, k_end) of fluid particle i
// whose partner lies within the cutoff.
template <class Body>
inline void for_each_listed_partner(const NeighbourList& list, const Vec3* x, std::size_t i,
                                    std::size_t k_begin, std::size_t k_end, double cutoff2, Body&& body) {
  const PairFrame pair(list, x, i);
  for (std::size_t k = k_begin; k < k_end; ++k) {
    const PairGeometry g = pair(k);
    if (g.r2 < cutoff2) body(g.j, Vec3(g.rx, g.ry, g.rz), g.r2);
  }
}

// Every listed partner of i within the cutoff, fluid ones first.
template <class Body>
inline void for_each_partner(const NeighbourList& list, const Vec3* x, std::size_t i,
                             double cutoff2, Body&& body) {
  for_each_listed_partner(list, x, i, list.begin(i), list.end(i), cutoff2, body);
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
