#include "engine/solids/sphere_pairs.hpp"

#include <algorithm>
#include <cmath>

namespace vesph {

SpherePairs find_sphere_pairs(const std::vector<Vec3>& c, double radius, const Box& box, double reach) {
  SpherePairs out;
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t j = i + 1; j < c.size(); ++j) {
      const Vec3 r = box.separation(c[i], c[j]);
      const double distance = r.norm();
      const double gap = distance - 2.0 * radius;
      out.smallest_gap = std::min(out.smallest_gap, gap);
      if (gap < reach)
        out.close.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), r / distance, gap});
    }
  return out;
}

}  // namespace vesph
