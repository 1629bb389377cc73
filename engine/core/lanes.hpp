#pragma once
// Eight doubles processed together: one AVX-512 register, two AVX2 ones
// (std::experimental::simd picks the machine's registers). The pair passes hold a
// neighbour-list cluster's members in the lanes (engine/step/cluster_loop.hpp).
// Included only by sources compiled for the build machine (engine/CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <experimental/simd>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace vesph {

namespace stdx = std::experimental;
using Lanes = stdx::simd<double, stdx::simd_abi::deduce_t<double, 8>>;

// A 3-vector of lanes. A template on the lane type so that a source compiled for
// another instruction set (tests are not built for the machine) gets a distinct type
// rather than a second, different definition of the same one.
template <class L>
struct LaneTriple {
  L x, y, z;
};
using Lanes3 = LaneTriple<Lanes>;

// Lane l holds value(members[l]).
template <class Value>
[[nodiscard]] inline Lanes lanes_of(const std::uint32_t* members, Value&& value) {
  return Lanes([&](auto lane) { return value(members[lane]); });
}

// Lane l holds the 3-vector of particle members[l] in an array of three doubles per particle.
[[nodiscard]] inline Lanes3 lane_vectors_of(const std::uint32_t* members, const double* xyz) {
  return {lanes_of(members, [&](std::uint32_t i) { return xyz[3 * i]; }),
          lanes_of(members, [&](std::uint32_t i) { return xyz[3 * i + 1]; }),
          lanes_of(members, [&](std::uint32_t i) { return xyz[3 * i + 2]; })};
}

// Sum of the first `count` lanes (a cluster's members; the rest repeat the last one).
[[nodiscard]] inline double sum_of_lanes(const Lanes& v, std::size_t count) {
  double s = 0.0;
  for (std::size_t lane = 0; lane < count; ++lane) s += v[lane];
  return s;
}

// 1 in the lanes of a cluster's `count` members, 0 in the unused lanes (which repeat the
// last member): a term summed over the lanes for the partner (a mutual pair's reaction)
// must leave those out.
[[nodiscard]] inline Lanes member_lanes(std::size_t count) {
  return Lanes([&](auto lane) { return static_cast<std::size_t>(lane) < count ? 1.0 : 0.0; });
}

// Sum of all the lanes: AVX-512's own reduction where the lanes are one register.
template <class L>
[[nodiscard]] inline double sum_of_all_lanes(const L& v) {
#if defined(__AVX512F__)
  if constexpr (requires { static_cast<__m512d>(v); }) return _mm512_reduce_add_pd(static_cast<__m512d>(v));
#endif
  return stdx::reduce(v);
}

}  // namespace vesph
