#pragma once
// Sphere no-slip (MODEL.md §4): the boundary particle j of a sphere seen by fluid
// particle i carries the rigid surface velocity at the point nearest i,
// extrapolated through the surface like the Morris wall condition, with the
// correction clamped to ±0.5 so that v_ij stays bounded as i reaches the surface.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "engine/core/box.hpp"

namespace vesph {

// fluid_from_centre = x_i − X, boundary_from_centre = x_j − X (both through the pair's image).
inline Vec3 sphere_partner_velocity(const Vec3& fluid_velocity, const Vec3& fluid_from_centre,
                                    const Vec3& boundary_from_centre, double radius, const Vec3& centre_velocity,
                                    const Vec3& spin) {
  const double distance = fluid_from_centre.norm();
  const double fluid_depth = distance - radius;  // d_i, > 0 above the surface
  if (fluid_depth <= 0.0) return centre_velocity + spin.cross(boundary_from_centre);
  const Vec3 normal = fluid_from_centre / distance;
  const double boundary_depth = radius - boundary_from_centre.dot(normal);  // d_j
  const Vec3 surface = centre_velocity + spin.cross(radius * normal);
  const double correction = std::clamp(boundary_depth / fluid_depth, -0.5, 0.5);
  return surface - correction * (fluid_velocity - surface);
}

}  // namespace vesph
