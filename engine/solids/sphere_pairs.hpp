#pragma once
// The one pair search over spheres (nearest periodic image), shared by
// lubrication, repulsion and the gap statistics. O(N²) in the number of
// spheres, which is negligible beside the fluid for any φ the model is used at.
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/core/box.hpp"

namespace vesph {

struct SpherePair {
  std::uint32_t first = 0, second = 0;
  Vec3 normal = Vec3::UnitX();  // e = R/|R|, R = X_first − X_second (nearest image)
  double gap = 0.0;             // s = |R| − 2a
};

struct SpherePairs {
  std::vector<SpherePair> close;  // pairs with s below the reach
  double smallest_gap = std::numeric_limits<double>::infinity();
};

SpherePairs find_sphere_pairs(const std::vector<Vec3>& centres, double radius, const Box& box, double reach);

}  // namespace vesph
