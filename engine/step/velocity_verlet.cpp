#include "engine/step/velocity_verlet.hpp"

#include "engine/step/density_phase.hpp"
#include "engine/step/pair_loop.hpp"

namespace vesph {

void VelocityVerlet::refresh_neighbours(System& system) {
  Particles& p = system.particles;
  for (auto& x : p.position) x = system.box().wrap(x);
  system.neighbours.set_affine_shear(system.spec.shear_rate, 0.5 * system.box().length.z());
  system.neighbours_built_at = system.time;
  system.neighbours.build(p.position, p.fluid_count, system.box(), system.spec.cutoff,
                          system.spec.numerics.neighbour_skin * system.spec.cutoff);
}

WallForces VelocityVerlet::prepare(System& system) const {
  refresh_neighbours(system);
  compute_number_density(system);
  return compute_forces(system);
}

void VelocityVerlet::half_kick(System& system, double h) {
  Particles& p = system.particles;
  if (system.polymer) {
    const OldroydB& law = *system.polymer;
    parallel_over(p.fluid_count, [&](std::size_t i) {
      p.velocity[i] += h * p.acceleration[i];
      p.conformation[i] = law.advance(p.conformation[i], p.velocity_gradient[i], h);
    });
  } else {
    parallel_over(p.fluid_count, [&](std::size_t i) { p.velocity[i] += h * p.acceleration[i]; });
  }
}

WallForces VelocityVerlet::step(System& system, double dt) const {
  Particles& p = system.particles;
  half_kick(system, 0.5 * dt);
  parallel_over(p.fluid_count, [&](std::size_t i) { p.position[i] += dt * p.velocity[i]; });
  const double shift = dt * system.walls.speed;
  for (std::size_t j = p.first_bottom_wall(); j < p.first_top_wall(); ++j) p.position[j].x() -= shift;
  for (std::size_t j = p.first_top_wall(); j < p.size(); ++j) p.position[j].x() += shift;
  system.time += dt;
  if (system.neighbours.needs_rebuild(p.position, system.time - system.neighbours_built_at))
    refresh_neighbours(system);
  compute_number_density(system);
  const WallForces walls = compute_forces(system);
  half_kick(system, 0.5 * dt);
  ++system.step;
  return walls;
}

}  // namespace vesph
