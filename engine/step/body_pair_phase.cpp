#include "engine/step/body_pair_phase.hpp"

#include <algorithm>
#include <vector>

#include "engine/step/parallel_loops.hpp"

namespace vesph {
namespace {

// The nearest image of a separation already within 1.5 box lengths of it: every
// separation below is a minimum-image one plus at most two sphere offsets (each < L/2).
Vec3 nearest_image(Vec3 r, const Box& box) {
  for (int d = 0; d < 3; ++d) {
    if (d == 2 && !box.periodic_z) continue;
    const double half = 0.5 * box.length[d];
    if (r[d] > half) r[d] -= box.length[d];
    else if (r[d] < -half) r[d] += box.length[d];
  }
  return r;
}

// Boundary particles of one sphere that can reach another body: their offsets x_b − X
// and rigid velocities V + Ω × (x_b − X).
struct Reachable {
  std::vector<Vec3> offset, velocity;
};

// Sphere k's boundary particles for which near(offset) holds.
template <class Near>
Reachable reachable(const RigidSpheres& s, std::size_t k, Near&& near) {
  Reachable out;
  for (std::size_t b = k * s.per_sphere; b < (k + 1) * s.per_sphere; ++b) {
    if (!near(s.offset[b])) continue;
    out.offset.push_back(s.offset[b]);
    out.velocity.push_back(s.surface_velocity(k, s.offset[b]));
  }
  return out;
}

// One pair's two ends: a sphere (body ≥ 0) with the particle's offset from its centre,
// or a wall (kBottomWall, kTopWall).
constexpr long kBottomWall = -1, kTopWall = -2;
struct BodySite {
  long body;
  Vec3 offset;
};

// Calls pair(sum, b, b', r = x_b − x_b', v = v_b − v_b') for every pair of boundary
// particles of different bodies within the cutoff, once each, summed over tasks (a close
// sphere pair, or a sphere and a wall within reach of it) in a fixed order.
template <class Sum, class Pair>
Sum sum_over_body_pairs(const System& system, Pair&& pair) {
  const RigidSpheres& s = *system.spheres;
  const Particles& p = system.particles;
  const Box& box = system.box();
  const double cutoff = system.kernel.cutoff(), cutoff2 = cutoff * cutoff;
  const double reach = s.outer_shell + cutoff;  // of a sphere's particles around the other body's centre

  struct Task {
    std::uint32_t sphere = 0;
    long other = 0;                 // the second sphere, or a wall
    Vec3 separation = Vec3::Zero();  // sphere pair: X_sphere − X_other, nearest image
  };
  std::vector<Task> tasks;
  for (const SpherePair& pair_of_spheres : find_sphere_pairs(s.centre, s.radius, box, cutoff).close)
    tasks.push_back({pair_of_spheres.first, static_cast<long>(pair_of_spheres.second),
                     box.separation(s.centre[pair_of_spheres.first], s.centre[pair_of_spheres.second])});
  if (system.walls.present)
    for (std::uint32_t k = 0; k < s.count(); ++k) {
      if (s.centre[k].z() < reach) tasks.push_back({k, kBottomWall, Vec3::Zero()});
      if (system.walls.top - s.centre[k].z() < reach) tasks.push_back({k, kTopWall, Vec3::Zero()});
    }

  return parallel_accumulate_over<Sum>(tasks.size(), [&](std::size_t t, Sum& out) {
    const Task& task = tasks[t];
    const long sphere = static_cast<long>(task.sphere);
    const Vec3& centre = s.centre[task.sphere];
    if (task.other >= 0) {
      // x_b − x_b' = R + (x_b − X) − (x_b' − X'), R the centres' nearest-image separation.
      const Vec3& R = task.separation;
      const Reachable first = reachable(s, task.sphere, [&](const Vec3& o) {
        return nearest_image(R + o, box).squaredNorm() < reach * reach;
      });
      const Reachable second = reachable(s, static_cast<std::size_t>(task.other), [&](const Vec3& o) {
        return nearest_image(o - R, box).squaredNorm() < reach * reach;
      });
      for (std::size_t u = 0; u < first.offset.size(); ++u) {
        const Vec3 from = R + first.offset[u];
        for (std::size_t w = 0; w < second.offset.size(); ++w) {
          const Vec3 r = nearest_image(from - second.offset[w], box);
          const double r2 = r.squaredNorm();
          if (r2 >= cutoff2 || r2 == 0.0) continue;
          pair(out, BodySite{sphere, first.offset[u]}, BodySite{task.other, second.offset[w]}, r,
               first.velocity[u] - second.velocity[w]);
        }
      }
      return;
    }
    // Sphere and wall: the wall's particles lie within a cutoff below z = 0 or above z = L_z.
    const bool top = task.other == kTopWall;
    const double plane = top ? system.walls.top : 0.0;
    const Vec3 wall_velocity = top ? system.walls.top_velocity() : system.walls.bottom_velocity();
    const std::size_t begin = top ? p.first_top_wall() : p.first_bottom_wall();
    const std::size_t end = top ? p.first_sphere_boundary() : p.first_top_wall();
    const Reachable near = reachable(s, task.sphere, [&](const Vec3& o) {
      return std::abs(centre.z() + o.z() - plane) < cutoff;
    });
    if (near.offset.empty()) return;
    for (std::size_t j = begin; j < end; ++j) {
      // x_j − X, nearest image; wall particles are wrapped into the box.
      const Vec3 d = nearest_image(p.position[j] - centre, box);
      if (d.squaredNorm() >= reach * reach) continue;
      for (std::size_t u = 0; u < near.offset.size(); ++u) {
        const Vec3 r = nearest_image(near.offset[u] - d, box);
        const double r2 = r.squaredNorm();
        if (r2 >= cutoff2 || r2 == 0.0) continue;
        pair(out, BodySite{sphere, near.offset[u]}, BodySite{task.other, d}, r, near.velocity[u] - wall_velocity);
      }
    }
  }, 1);
}

// Per sphere force and torque, and the walls' reactions.
struct Reactions {
  std::vector<Vec3> sphere;  // force, torque per sphere (empty until a pair adds to it)
  WallForces walls;
  Reactions& operator+=(const Reactions& o) {
    if (sphere.empty()) sphere = o.sphere;
    else if (!o.sphere.empty())
      for (std::size_t k = 0; k < sphere.size(); ++k) sphere[k] += o.sphere[k];
    walls += o.walls;
    return *this;
  }
};

}  // namespace

WallForces add_body_pair_forces(System& system) {
  if (!system.body_pairs) return {};
  const BodyPairLaw& law = *system.body_pairs;
  RigidSpheres& s = *system.spheres;
  const std::size_t terms = 2 * s.count();
  // f acts on the first site and −f on the second; a wall's reaction is what it exerts.
  const Reactions total = sum_over_body_pairs<Reactions>(
      system, [&](Reactions& out, const BodySite& b, const BodySite& other, const Vec3& r, const Vec3& v) {
        if (out.sphere.empty()) out.sphere.assign(terms, Vec3::Zero());
        const Vec3 f = law.force(r, v);
        out.sphere[2 * b.body] += f;
        out.sphere[2 * b.body + 1] += b.offset.cross(f);
        if (other.body >= 0) {
          out.sphere[2 * other.body] -= f;
          out.sphere[2 * other.body + 1] -= other.offset.cross(f);
        } else {
          (other.body == kTopWall ? out.walls.top : out.walls.bottom) += f;
        }
      });
  if (!total.sphere.empty())
    for (std::size_t k = 0; k < s.count(); ++k) {
      s.force[k] += total.sphere[2 * k];
      s.torque[k] += total.sphere[2 * k + 1];
    }
  return total.walls;
}

BodyPairPower body_pair_power(const System& system) {
  if (!system.body_pairs) return {};
  const BodyPairLaw& law = *system.body_pairs;
  const RigidSpheres& s = *system.spheres;
  const bool spheres_prescribed = !s.moves_freely;
  // A site's rigid velocity, and whether something outside the system prescribes it.
  auto velocity_of = [&](const BodySite& site) -> Vec3 {
    if (site.body >= 0) return s.surface_velocity(static_cast<std::size_t>(site.body), site.offset);
    return site.body == kTopWall ? system.walls.top_velocity() : system.walls.bottom_velocity();
  };
  auto prescribed = [&](const BodySite& site) { return site.body < 0 || spheres_prescribed; };
  return sum_over_body_pairs<BodyPairPower>(
      system, [&](BodyPairPower& out, const BodySite& b, const BodySite& other, const Vec3& r, const Vec3& v) {
        const Vec3 f = law.force(r, v);  // on b; −f on other
        const double dissipation = law.viscous_dissipation(r, v);
        out.viscous_dissipation += dissipation;
        out.pressure_power += f.dot(v) + dissipation;
        const Vec3 ub = velocity_of(b), uo = velocity_of(other);
        // A prescribed body puts in the power of the force it exerts on the other one.
        if (prescribed(other)) out.boundary_power += f.dot(uo);
        else out.free_body_power -= f.dot(uo);
        if (prescribed(b)) out.boundary_power -= f.dot(ub);
        else out.free_body_power += f.dot(ub);
      });
}

}  // namespace vesph
