#pragma once
// Sphere no-slip (MODEL.md §4): the boundary particle j of a sphere seen by fluid
// particle i extrapolates the fluid's velocity relative to the sphere's rigid field
// S(x) = V + Ω × (x − X) through the surface along i's normal, bounded as the no-slip
// rule says. S is taken at both ends, at i for the relative velocity and at j for the
// value carried: then fluid in any rigid motion with the sphere (translation or
// co-rotation) sees v_j* = S(x_j), v_ij = S(x_i) − S(x_j) exactly, and exerts no force or
// torque, whatever the ratio. Evaluated for the lanes of a cluster at once, branch-free.
#include <Eigen/Geometry>

#include "engine/boundary/no_slip_ratio.hpp"
#include "engine/core/box.hpp"

namespace vesph {

// v_j* = S(x_j) − ratio(d_i, d_j)(v_i − S(x_i)), with n = (x_i − X)/|x_i − X|,
// d_i = |x_i − X| − a and d_j = a − (x_j − X)·n. fluid_from_centre = x_i − X,
// boundary_from_centre = x_j − X.
[[nodiscard]] inline NoSlipVelocity sphere_partner_velocity(const NoSlipRule& rule, const Lanes3& fluid_velocity,
                                                    const Lanes3& fluid_from_centre, const Vec3& boundary_from_centre,
                                                    double radius, const Vec3& centre_velocity, const Vec3& spin) {
  const Lanes3& r = fluid_from_centre;
  const Lanes distance = stdx::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  const Lanes inv_distance = 1.0 / distance;
  const Lanes boundary_depth =
      radius - (boundary_from_centre.x() * r.x + boundary_from_centre.y() * r.y + boundary_from_centre.z() * r.z) *
                   inv_distance;
  const Lanes ratio = no_slip_ratio(rule, distance - radius, boundary_depth);
  // S(x_i) = V + Ω × (x_i − X); S(x_j) is one vector for all lanes.
  const Lanes six = centre_velocity.x() + spin.y() * r.z - spin.z() * r.y;
  const Lanes siy = centre_velocity.y() + spin.z() * r.x - spin.x() * r.z;
  const Lanes siz = centre_velocity.z() + spin.x() * r.y - spin.y() * r.x;
  const Vec3 sj = centre_velocity + spin.cross(boundary_from_centre);
  return {{sj.x() - ratio * (fluid_velocity.x - six), sj.y() - ratio * (fluid_velocity.y - siy),
           sj.z() - ratio * (fluid_velocity.z - siz)},
          ratio, sj};
}

}  // namespace vesph
