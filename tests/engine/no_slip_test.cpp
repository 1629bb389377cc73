// The engine evaluates the no-slip velocities for the eight lanes of a cluster at once,
// branch-free (engine/boundary/wall_no_slip.hpp, engine/solids/sphere_no_slip.hpp).
// Here they are held to a plain one-particle transcription of MODEL.md §4 in every
// branch: fluid particle outside, at and inside the wall plane or sphere surface, and
// the extrapolation below, at and beyond its caps.
#include <gtest/gtest.h>

#include <random>

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/boundary/wall_no_slip.hpp"
#include "engine/solids/sphere_no_slip.hpp"

namespace vesph {
namespace {

// MODEL.md §4, one fluid particle i and boundary particle j at a time.
// Wall: d_i, d_j the distances of i and j from the plane.
Vec3 reference_wall_velocity(const Vec3& vi, const Vec3& wall_velocity, double d_i, double d_j) {
  if (d_i <= 0.0) return wall_velocity;
  const double ratio = std::min(d_j / d_i, 0.5);
  return wall_velocity - ratio * (vi - wall_velocity);
}

// Sphere: from_centre = x_i − X, boundary = x_j − X.
Vec3 reference_sphere_velocity(const Vec3& vi, const Vec3& from_centre, const Vec3& boundary, double radius,
                               const Vec3& centre_velocity, const Vec3& spin) {
  const double distance = from_centre.norm();
  const double d_i = distance - radius;
  if (d_i <= 0.0) return centre_velocity + spin.cross(boundary);
  const Vec3 normal = from_centre / distance;
  const double d_j = radius - boundary.dot(normal);
  const Vec3 surface = centre_velocity + spin.cross(radius * normal);
  return surface - std::clamp(d_j / d_i, -0.5, 0.5) * (vi - surface);
}

constexpr std::size_t kLanes = Lanes::size();

Vec3 lane(const Lanes3& v, std::size_t l) { return {v.x[l], v.y[l], v.z[l]}; }

Lanes3 lanes3(const std::array<Vec3, kLanes>& v) {
  return {Lanes([&](auto l) { return v[l].x(); }), Lanes([&](auto l) { return v[l].y(); }),
          Lanes([&](auto l) { return v[l].z(); })};
}

TEST(NoSlip, WallVelocityFollowsTheModelInEveryBranch) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 wall_velocity(0.7, -0.1, 0.0);
  std::size_t capped = 0, extrapolated = 0, crossed = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double wall_distance = 0.3 * (1.0 + u(rng));  // d_j ≥ 0
    std::array<Vec3, kLanes> v{};
    std::array<double, kLanes> d{};
    for (std::size_t l = 0; l < kLanes; ++l) {
      v[l] = Vec3(u(rng), u(rng), u(rng));
      d[l] = l == 0 ? 0.0 : 1.5 * u(rng);  // d_i: at, inside (< 0) and outside the plane
    }
    const Lanes3 got = wall_partner_velocity(lanes3(v), wall_velocity, Lanes([&](auto l) { return d[l]; }), wall_distance);
    for (std::size_t l = 0; l < kLanes; ++l) {
      const Vec3 expected = reference_wall_velocity(v[l], wall_velocity, d[l], wall_distance);
      EXPECT_LT((lane(got, l) - expected).norm(), 1e-15 * (1.0 + expected.norm())) << "d_i " << d[l];
      crossed += d[l] <= 0.0;
      (d[l] > 0.0 && wall_distance / d[l] >= 0.5 ? capped : extrapolated) += d[l] > 0.0;
    }
  }
  EXPECT_GT(capped, 50u);
  EXPECT_GT(extrapolated, 50u);
  EXPECT_GT(crossed, 50u);
}

TEST(NoSlip, SphereVelocityFollowsTheModelInEveryBranch) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double radius = 1.0;
  const Vec3 centre_velocity(0.2, 0.05, -0.1), spin(0.1, -0.3, 0.6);
  std::size_t inside = 0, clamped = 0, extrapolated = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // A shell particle a little inside the surface.
    const Vec3 boundary_from_centre = (radius - 0.4 * (1.0 + u(rng)) * 0.5) * Vec3(u(rng), u(rng), u(rng)).normalized();
    std::array<Vec3, kLanes> v{}, from_centre{};
    for (std::size_t l = 0; l < kLanes; ++l) {
      v[l] = Vec3(u(rng), u(rng), u(rng));
      const double distance = l == 0 ? radius : radius + 0.8 * u(rng);  // at, inside, outside the surface
      from_centre[l] = distance * Vec3(u(rng), u(rng), u(rng)).normalized();
    }
    const Lanes3 got =
        sphere_partner_velocity(lanes3(v), lanes3(from_centre), boundary_from_centre, radius, centre_velocity, spin);
    for (std::size_t l = 0; l < kLanes; ++l) {
      const Vec3 expected =
          reference_sphere_velocity(v[l], from_centre[l], boundary_from_centre, radius, centre_velocity, spin);
      EXPECT_LT((lane(got, l) - expected).norm(), 1e-14 * (1.0 + expected.norm())) << "lane " << l;
      const double depth = from_centre[l].norm() - radius;
      if (depth <= 0.0) {
        ++inside;
      } else {
        const double ratio = (radius - boundary_from_centre.dot(from_centre[l].normalized())) / depth;
        (std::abs(ratio) >= 0.5 ? clamped : extrapolated) += 1;
      }
    }
  }
  EXPECT_GT(inside, 50u);
  EXPECT_GT(clamped, 50u);
  EXPECT_GT(extrapolated, 20u);
}

}  // namespace
}  // namespace vesph
