#include "engine/system/system.hpp"

#include "engine/system/build_particles.hpp"
#include "engine/system/build_spheres.hpp"

namespace vesph {

System make_system(const SceneSpec& spec) {
  System s{.spec = spec,
           .kernel = QuinticKernel(spec.cutoff),
           .particles = build_particles(spec),
           .walls = {.speed = spec.wall_speed(), .top = spec.box.length.z()},
           .no_slip = NoSlipRule::from(spec),
           .equation_of_state = {.sound_speed2 = spec.fluid.sound_speed * spec.fluid.sound_speed,
                                 .reference_density = spec.fluid.reference_density,
                                 .particle_mass = spec.particle_mass()},
           .polymer = std::nullopt,
           .spheres = std::nullopt,
           .body_pairs = std::nullopt,
           .neighbours = {},
           .neighbours_built_at = 0.0};
  if (spec.fluid.polymer)
    s.polymer = OldroydB{.viscosity = spec.fluid.polymer->viscosity,
                         .relaxation_time = spec.fluid.polymer->relaxation_time,
                         .scheme = spec.numerics.conformation};
  if (spec.spheres) s.spheres = build_spheres(spec, s.particles);
  if (spec.spheres) {
    const SphereSpec& sp = *spec.spheres;
    const double a = s.spheres->radius;
    // η in the lubrication law: the solvent's or the matrix's total, as the scene says.
    const double eta = sp.lubrication.viscosity == LubricationViscosity::solvent ? spec.fluid.solvent_viscosity
                                                                                 : spec.fluid.total_viscosity();
    if (sp.lubrication.enabled) s.lubrication = Lubrication(sp.lubrication, a, eta);
    // The repulsion's floor gap is the lubrication's s_min, whether lubrication acts or not.
    if (sp.repulsion.enabled) s.repulsion = Repulsion(sp.repulsion, a, sp.lubrication.min_gap * a);
  }
  if (spec.spheres && spec.spheres->body_pairs)
    s.body_pairs = BodyPairLaw::from(s.kernel, s.equation_of_state, spec.fluid.solvent_viscosity,
                                     spec.fluid.density / spec.particle_mass());
  return s;
}

}  // namespace vesph
