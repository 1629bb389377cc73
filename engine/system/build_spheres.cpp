#include "engine/system/build_spheres.hpp"

#include <algorithm>

#include "engine/solids/rigid_motion.hpp"
#include "engine/solids/sphere_shells.hpp"

namespace vesph {

RigidSpheres build_spheres(const SceneSpec& spec, Particles& p) {
  const SphereSpec& in = *spec.spheres;
  RigidSpheres s;
  s.radius = in.radius;
  s.mass = spec.fluid.density * in.volume_each();
  s.inertia = 0.4 * s.mass * in.radius * in.radius;
  s.body_offset = sphere_shell_offsets(in.radius, spec.dx, spec.cutoff);
  s.per_sphere = s.body_offset.size();
  for (const Vec3& o : s.body_offset) s.outer_shell = std::max(s.outer_shell, o.norm());
  const std::size_t n = in.positions.size();
  s.centre = in.positions;
  s.velocity.assign(n, Vec3::Zero());
  if (in.motion == SphereMotion::translating) s.velocity = in.velocities;
  s.moves_freely = in.moves_freely();
  s.translates = in.motion == SphereMotion::translating;
  s.spin.assign(n, in.motion == SphereMotion::spinning ? in.spin : Vec3::Zero());
  if (s.moves_freely && spec.initial_velocity == InitialVelocity::couette)
    for (std::size_t k = 0; k < n; ++k) {
      s.velocity[k].x() = spec.shear_rate * (s.centre[k].z() - 0.5 * spec.box.length.z());
      s.spin[k].y() = 0.5 * spec.shear_rate;
    }
  s.orientation.assign(n, Eigen::Quaterniond::Identity());
  s.force.assign(n, Vec3::Zero());
  s.torque.assign(n, Vec3::Zero());
  s.contact_force.assign(n, Vec3::Zero());
  s.offset.assign(n * s.per_sphere, Vec3::Zero());
  s.image.assign(n * s.per_sphere, Vec3::Zero());
  p.sphere_boundary_count = n * s.per_sphere;
  p.position.resize(p.first_sphere_boundary() + p.sphere_boundary_count, Vec3::Zero());
  wrap_spheres(s, p, spec.box);
  return s;
}

}  // namespace vesph
