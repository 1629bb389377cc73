#pragma once
// Eight doubles processed together: one AVX-512 register, two AVX2 ones
// (std::experimental::simd picks the machine's registers). The pair passes hold a
// neighbour-list cluster's members in the lanes (engine/step/cluster_loop.hpp).
// Included only by sources compiled for the build machine (engine/CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <experimental/simd>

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

}  // namespace vesph
