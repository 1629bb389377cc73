#include "engine/step/body_pair_phase.hpp"

#include <algorithm>
#include <vector>

#include "engine/step/pair_loop.hpp"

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

// Boundary particles of one sphere that can reach another body: their index in the
// sphere range, their offset x_b − X and their rigid velocity V + Ω × (x_b − X).
struct Reachable {
  std::vector<std::size_t> index;
  std::vector<Vec3> offset, velocity;
};

// Sphere k's boundary particles for which near(offset) holds.
template <class Near>
Reachable reachable(const RigidSpheres& s, std::size_t k, Near&& near) {
  Reachable out;
  for (std::size_t b = k * s.per_sphere; b < (k + 1) * s.per_sphere; ++b) {
    if (!near(s.offset[b])) continue;
    out.index.push_back(b);
    out.offset.push_back(s.offset[b]);
    out.velocity.push_back(s.surface_velocity(k, s.offset[b]));
  }
  return out;
}

// Per sphere force and torque, and the walls' reactions, summed over tasks.
struct Totals {
  std::vector<Vec3> sphere;  // force, torque per sphere (empty until a task adds to it)
  WallForces walls;
  Totals& operator+=(const Totals& o) {
    if (sphere.empty()) sphere = o.sphere;
    else if (!o.sphere.empty())
      for (std::size_t k = 0; k < sphere.size(); ++k) sphere[k] += o.sphere[k];
    walls += o.walls;
    return *this;
  }
};

// One task: a close pair of spheres, or one sphere and one wall within reach of it.
struct Task {
  std::uint32_t sphere = 0, other = 0;  // other: the second sphere, or 0 bottom / 1 top wall
  bool wall = false;
  Vec3 separation = Vec3::Zero();       // sphere pair: X_sphere − X_other, nearest image
};

}  // namespace

WallForces add_body_pair_forces(System& system) {
  if (!system.body_pairs) return {};
  const BodyPairLaw& law = *system.body_pairs;
  RigidSpheres& s = *system.spheres;
  const Particles& p = system.particles;
  const Box& box = system.box();
  const double cutoff = law.kernel.cutoff(), cutoff2 = cutoff * cutoff;
  double outer = 0.0;  // the outermost boundary particle's distance from its centre
  for (const Vec3& o : s.body_offset) outer = std::max(outer, o.norm());
  const double reach = outer + cutoff;  // of a sphere's particles around the other body's centre

  std::vector<Task> tasks;
  for (const SpherePair& pair : find_sphere_pairs(s.centre, s.radius, box, cutoff).close)
    tasks.push_back({pair.first, pair.second, false, box.separation(s.centre[pair.first], s.centre[pair.second])});
  const bool walls = system.spec.boundaries == Boundaries::walls;
  if (walls)
    for (std::uint32_t k = 0; k < s.count(); ++k) {
      if (s.centre[k].z() < reach) tasks.push_back({k, 0, true, Vec3::Zero()});
      if (system.walls.top - s.centre[k].z() < reach) tasks.push_back({k, 1, true, Vec3::Zero()});
    }
  if (tasks.empty()) return {};

  const Totals total = parallel_accumulate_over<Totals>(tasks.size(), [&](std::size_t t, Totals& out) {
    const Task& task = tasks[t];
    if (out.sphere.empty()) out.sphere.assign(2 * s.count(), Vec3::Zero());
    Vec3& force = out.sphere[2 * task.sphere];
    Vec3& torque = out.sphere[2 * task.sphere + 1];
    const Vec3& centre = s.centre[task.sphere];
    if (!task.wall) {
      // x_b − x_b' = R + (x_b − X) − (x_b' − X'), R the centres' nearest-image separation.
      const Vec3& R = task.separation;
      const Reachable first = reachable(s, task.sphere, [&](const Vec3& o) {
        return nearest_image(R + o, box).squaredNorm() < reach * reach;
      });
      const Reachable second = reachable(s, task.other, [&](const Vec3& o) {
        return nearest_image(o - R, box).squaredNorm() < reach * reach;
      });
      Vec3& other_force = out.sphere[2 * task.other];
      Vec3& other_torque = out.sphere[2 * task.other + 1];
      for (std::size_t u = 0; u < first.index.size(); ++u) {
        const Vec3 from = R + first.offset[u];
        for (std::size_t w = 0; w < second.index.size(); ++w) {
          const Vec3 r = nearest_image(from - second.offset[w], box);
          const double r2 = r.squaredNorm();
          if (r2 >= cutoff2 || r2 == 0.0) continue;
          const Vec3 f = law.force(r, first.velocity[u] - second.velocity[w]);
          force += f;
          torque += first.offset[u].cross(f);
          other_force -= f;
          other_torque -= second.offset[w].cross(f);
        }
      }
      return;
    }
    // Sphere and wall: the wall's particles lie within a cutoff below z = 0 or above z = L_z.
    const bool top = task.other == 1;
    const double plane = top ? system.walls.top : 0.0;
    const Vec3 wall_velocity = top ? system.walls.top_velocity() : system.walls.bottom_velocity();
    const std::size_t begin = top ? p.first_top_wall() : p.first_bottom_wall();
    const std::size_t end = top ? p.first_sphere_boundary() : p.first_top_wall();
    const Reachable near = reachable(s, task.sphere, [&](const Vec3& o) {
      return std::abs(centre.z() + o.z() - plane) < cutoff;
    });
    if (near.index.empty()) return;
    Vec3& reaction = top ? out.walls.top : out.walls.bottom;
    for (std::size_t j = begin; j < end; ++j) {
      // x_j − X, nearest image; wall particles are wrapped into the box.
      const Vec3 d = nearest_image(p.position[j] - centre, box);
      if (d.squaredNorm() >= reach * reach) continue;
      for (std::size_t u = 0; u < near.index.size(); ++u) {
        const Vec3 r = nearest_image(near.offset[u] - d, box);
        const double r2 = r.squaredNorm();
        if (r2 >= cutoff2 || r2 == 0.0) continue;
        const Vec3 f = law.force(r, near.velocity[u] - wall_velocity);
        force += f;
        torque += near.offset[u].cross(f);
        reaction += f;  // what the wall exerts on the sphere
      }
    }
  }, 1);

  if (!total.sphere.empty())
    for (std::size_t k = 0; k < s.count(); ++k) {
      s.force[k] += total.sphere[2 * k];
      s.torque[k] += total.sphere[2 * k + 1];
    }
  return total.walls;
}

}  // namespace vesph
