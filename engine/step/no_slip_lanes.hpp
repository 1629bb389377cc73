#pragma once
// The no-slip velocities of engine/boundary/wall_no_slip.hpp and
// engine/solids/sphere_no_slip.hpp for one boundary particle j seen by the lanes of a
// cluster (one fluid particle each), branch-free. tests/engine/no_slip_lanes_test.cpp
// holds them equal to the scalar definitions, which observers use.
#include <Eigen/Geometry>

#include "engine/step/cluster_loop.hpp"

namespace vesph {

struct Lanes3 {
  Lanes x, y, z;
};

// Wall: v_j* = V_w − min(d_j/d_i, 0.5)(v_i − V_w), V_w once i has crossed the plane (d_i ≤ 0).
[[nodiscard]] inline Lanes3 wall_partner_velocity(const Lanes3& fluid_velocity, const Vec3& wall_velocity,
                                                  const Lanes& fluid_distance, double wall_distance) {
  Lanes ratio = 0.0;
  where(fluid_distance > 0.0, ratio) = stdx::min(wall_distance / fluid_distance, Lanes(0.5));
  return {wall_velocity.x() - ratio * (fluid_velocity.x - wall_velocity.x()),
          wall_velocity.y() - ratio * (fluid_velocity.y - wall_velocity.y()),
          wall_velocity.z() - ratio * (fluid_velocity.z - wall_velocity.z())};
}

// Sphere: the rigid surface velocity S at the point nearest i extrapolated through the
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
