#pragma once
// Sphere no-slip (MODEL.md §4): the boundary particle j of a sphere seen by fluid
// particle i carries the rigid surface velocity at the point nearest i,
// extrapolated through the surface like the Morris wall condition, with the
// correction clamped to ±0.5 so that v_ij stays bounded as i reaches the surface.
// Evaluated for the lanes of a cluster (one fluid particle each) at once, branch-free.
#include <Eigen/Geometry>

#include "engine/core/box.hpp"
#include "engine/core/lanes.hpp"

namespace vesph {

// v_j*: the rigid surface velocity S at the point nearest i extrapolated through the
// surface, v_j* = S − clamp(d_j/d_i, ±0.5)(v_i − S); the rigid velocity at x_j itself
// once i is inside (d_i ≤ 0). fluid_from_centre = x_i − X, boundary_from_centre = x_j − X.
[[nodiscard]] inline Lanes3 sphere_partner_velocity(const Lanes3& fluid_velocity, const Lanes3& fluid_from_centre,
                                                    const Vec3& boundary_from_centre, double radius,
                                                    const Vec3& centre_velocity, const Vec3& spin) {
  const Lanes distance =
      stdx::sqrt(fluid_from_centre.x * fluid_from_centre.x + fluid_from_centre.y * fluid_from_centre.y +
                 fluid_from_centre.z * fluid_from_centre.z);
  const Lanes fluid_depth = distance - radius;
  const Lanes nx = fluid_from_centre.x / distance, ny = fluid_from_centre.y / distance,
              nz = fluid_from_centre.z / distance;
  const Lanes boundary_depth =
      radius - (boundary_from_centre.x() * nx + boundary_from_centre.y() * ny + boundary_from_centre.z() * nz);
  const Lanes sx = centre_velocity.x() + spin.y() * (radius * nz) - spin.z() * (radius * ny);
  const Lanes sy = centre_velocity.y() + spin.z() * (radius * nx) - spin.x() * (radius * nz);
  const Lanes sz = centre_velocity.z() + spin.x() * (radius * ny) - spin.y() * (radius * nx);
  const Lanes correction = stdx::min(stdx::max(boundary_depth / fluid_depth, Lanes(-0.5)), Lanes(0.5));
  Lanes3 v{sx - correction * (fluid_velocity.x - sx), sy - correction * (fluid_velocity.y - sy),
           sz - correction * (fluid_velocity.z - sz)};
  const Vec3 rigid = centre_velocity + spin.cross(boundary_from_centre);
  const auto inside = fluid_depth <= 0.0;
  where(inside, v.x) = Lanes(rigid.x());
  where(inside, v.y) = Lanes(rigid.y());
  where(inside, v.z) = Lanes(rigid.z());
  return v;
}

}  // namespace vesph
