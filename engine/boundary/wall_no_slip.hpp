#pragma once
// Morris (1997) no-slip: the wall particle j seen by fluid particle i carries the
// velocity that extrapolates the fluid's relative velocity linearly through the
// wall plane, capped so that v_ij ≤ 1.5 (v_i − V_w) (MODEL.md §4).
#include <algorithm>

#include "engine/core/box.hpp"

namespace vesph {

// fluid_distance d_i and wall_distance d_j are the distances of i and j from the wall plane
// (d_i ≤ 0 once i has crossed it).
inline Vec3 wall_partner_velocity(const Vec3& fluid_velocity, const Vec3& wall_velocity,
                                  double fluid_distance, double wall_distance) {
  if (fluid_distance <= 0.0) return wall_velocity;
  const double ratio = std::min(wall_distance / fluid_distance, 0.5);
  return wall_velocity - ratio * (fluid_velocity - wall_velocity);
}

}  // namespace vesph
