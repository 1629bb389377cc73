#pragma once
// A 3×3 matrix of lanes: eight particles' tensors side by side, entry by entry, for the
// per-particle tensor work that runs in vector lanes (the log-conformation update). Included
// only by sources compiled for the build machine, as lanes.hpp.
#include <cstddef>

#include "engine/core/lanes.hpp"

namespace vesph {

// A template on the lane type for the reason LaneTriple is one (lanes.hpp): a source built
// for another instruction set gets a distinct type, not a second definition of this one.
template <class L>
struct LaneMatrix3 {
  L e[3][3];
  L& operator()(int i, int j) { return e[i][j]; }
  const L& operator()(int i, int j) const { return e[i][j]; }
};
using LaneMat3 = LaneMatrix3<Lanes>;

// Lane l holds entry(l, i, j) at (i, j).
template <class Entry>
[[nodiscard]] inline LaneMat3 lane_matrix(Entry&& entry) {
  LaneMat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = Lanes([&](auto l) { return entry(std::size_t(l), i, j); });
  return m;
}

[[nodiscard]] inline LaneMat3 lane_identity() {
  return lane_matrix([](std::size_t, int i, int j) { return double(i == j); });
}

// Lane l of a (as a plain matrix type M with M(i, j)), or the lanes of it set from m.
template <class M>
[[nodiscard]] inline M lane_of(const LaneMat3& a, std::size_t l) {
  M m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = a(i, j)[l];
  return m;
}

template <class M>
inline void set_lane(LaneMat3& a, std::size_t l, const M& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j)[l] = m(i, j);
}

// where(mask) a = b, entry by entry.
inline void select_where(const Lanes::mask_type& mask, LaneMat3& a, const LaneMat3& b) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) where(mask, a(i, j)) = b(i, j);
}

[[nodiscard]] inline LaneMat3 product(const LaneMat3& a, const LaneMat3& b) {
  LaneMat3 c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  return c;
}

[[nodiscard]] inline LaneMat3 transposed_product(const LaneMat3& a, const LaneMat3& b) {  // aᵀ b
  LaneMat3 c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c(i, j) = a(0, i) * b(0, j) + a(1, i) * b(1, j) + a(2, i) * b(2, j);
  return c;
}

}  // namespace vesph
