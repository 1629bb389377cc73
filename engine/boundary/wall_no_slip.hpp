#pragma once
// Morris (1997) no-slip: the wall particle j seen by fluid particle i carries the
// velocity that extrapolates the fluid's relative velocity linearly through the
// wall plane, capped so that v_ij ≤ 1.5 (v_i − V_w) (MODEL.md §4). Evaluated for the
// lanes of a cluster (one fluid particle each) at once, branch-free.
#include "engine/core/box.hpp"
#include "engine/core/lanes.hpp"

namespace vesph {

// v_j* = V_w − min(d_j/d_i, 0.5)(v_i − V_w), and V_w once i has crossed the plane
// (d_i ≤ 0); fluid_distance d_i and wall_distance d_j are the distances of i and j
// from the wall plane.
[[nodiscard]] inline Lanes3 wall_partner_velocity(const Lanes3& fluid_velocity, const Vec3& wall_velocity,
                                                  const Lanes& fluid_distance, double wall_distance) {
  Lanes ratio = 0.0;
  where(fluid_distance > 0.0, ratio) = stdx::min(wall_distance / fluid_distance, Lanes(0.5));
  return {wall_velocity.x() - ratio * (fluid_velocity.x - wall_velocity.x()),
          wall_velocity.y() - ratio * (fluid_velocity.y - wall_velocity.y()),
          wall_velocity.z() - ratio * (fluid_velocity.z - wall_velocity.z())};
}

}  // namespace vesph
