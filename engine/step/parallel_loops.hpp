#pragma once
// The parallel loops over particles or clusters that every pass and observer runs in,
// split in a fixed way so that a run's bits depend on neither the thread count nor the
// CPUs. The pair traversal inside a pass is cluster_loop.hpp (every pair term is evaluated
// in its body, so a step visits the list once per phase with its own data dependency);
// one particle's partners one at a time is neighbour/partner_traversal.hpp.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "engine/neighbour/neighbour_list.hpp"  // the cluster grain

namespace vesph {

// Items per parallel task: 256 particles, or the 32 clusters that hold as many (a
// grain of 256 clusters left 2 threads unbalanced in a 10⁴-particle box).
inline constexpr std::size_t kParticleGrain = 256;
inline constexpr std::size_t kClusterGrain = kParticleGrain / NeighbourList::cluster_width;

// Accumulates over items [0, n) (fluid particles, or clusters of them) in parallel:
// accumulate(i, acc) adds item i's share into acc. The split is fixed (deterministic
// reduce, constant grain) so that the summation order, hence every bit of the result,
// does not depend on the number of threads. Sums too large to return per item
// (per-sphere forces) use this form directly.
template <class Sum, class Accumulate>
inline Sum parallel_accumulate_over(std::size_t n, Accumulate&& accumulate, std::size_t grain = kParticleGrain) {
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

// Calls per_particle(i) for every item of [0, n) in parallel. The split is fixed too
// (simple_partitioner: halves down to the grain, whatever the arena's concurrency). The
// compiler may run a loop's items through more than one code version (an unrolled or
// vectorised body and its remainder, whose contracted multiply-adds can round differently),
// so which items land together decides their last bits: a split that followed the
// concurrency (auto_partitioner) made a run's results depend on the CPUs it may use.
template <class PerParticle>
inline void parallel_over(std::size_t n, PerParticle&& per_particle, std::size_t grain = kParticleGrain) {
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, grain),
      [&](const auto& r) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) per_particle(i);
      },
      tbb::simple_partitioner());
}

}  // namespace vesph
