#include "engine/step/sphere_phase.hpp"

#include <algorithm>

#include "engine/solids/lubrication.hpp"
#include "engine/solids/repulsion.hpp"
#include "engine/solids/rigid_motion.hpp"

namespace vesph {
namespace {

double lubrication_viscosity(const SceneSpec& spec) {
  return spec.spheres->lubrication.viscosity == LubricationViscosity::solvent ? spec.fluid.solvent_viscosity
                                                                              : spec.fluid.total_viscosity();
}

}  // namespace

WallForces compute_sphere_contacts(System& system) {
  const SphereSpec& spec = *system.spec.spheres;
  RigidSpheres& s = *system.spheres;
  const Lubrication lubrication(spec.lubrication, s.radius, lubrication_viscosity(system.spec));
  const Repulsion repulsion(spec.repulsion, s.radius, spec.lubrication.min_gap * s.radius);
  const double reach = std::max(spec.lubrication.enabled ? lubrication.reach() : 0.0,
                                spec.repulsion.enabled ? repulsion.reach() : 0.0);
  SpherePairs pairs = find_sphere_pairs(s.centre, s.radius, system.box(), reach);
  s.close_pairs = std::move(pairs.close);
  s.smallest_gap = pairs.smallest_gap;
  s.smallest_gap_seen = std::min(s.smallest_gap_seen, pairs.smallest_gap);
  const bool walls = system.spec.boundaries == Boundaries::walls;
  if (walls)
    for (const Vec3& c : s.centre)
      s.smallest_wall_gap_seen =
          std::min({s.smallest_wall_gap_seen, c.z() - s.radius, system.walls.top - c.z() - s.radius});
  if (!spec.repulsion.enabled) return {};
  return repulsion.apply(s.close_pairs, s.centre, s.radius, walls, system.walls.top, s.force);
}

void kick_spheres_with_lubrication(System& system, double h) {
  RigidSpheres& s = *system.spheres;
  kick_spheres(s, h);
  const SphereSpec& spec = *system.spec.spheres;
  if (!spec.lubrication.enabled) return;
  const Lubrication lubrication(spec.lubrication, s.radius, lubrication_viscosity(system.spec));
  (void)lubrication.integrate(s.close_pairs, s.mass, s.velocity, h);
}

}  // namespace vesph
