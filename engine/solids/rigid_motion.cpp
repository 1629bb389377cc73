#include "engine/solids/rigid_motion.hpp"

#include <tbb/parallel_for.h>

namespace vesph {
namespace {

void place_boundary_particles(RigidSpheres& s, Particles& p) {
  const std::size_t first = p.first_sphere_boundary();
  tbb::parallel_for(std::size_t{0}, s.count(), [&](std::size_t k) {
    const Eigen::Matrix3d rotation = s.orientation[k].toRotationMatrix();
    for (std::size_t b = k * s.per_sphere; b < (k + 1) * s.per_sphere; ++b) {
      s.offset[b] = rotation * s.body_offset[b - k * s.per_sphere];
      p.position[first + b] = s.centre[k] + s.offset[b] + s.image[b];
    }
  });
}

}  // namespace

void kick_spheres(RigidSpheres& s, double h) {
  for (std::size_t k = 0; k < s.count(); ++k) {
    s.velocity[k] += (h / s.mass) * s.force[k];
    s.spin[k] += (h / s.inertia) * s.torque[k];
  }
}

void drift_spheres(RigidSpheres& s, Particles& p, double dt) {
  for (std::size_t k = 0; k < s.count(); ++k) s.centre[k] += dt * s.velocity[k];
  rotate_spheres(s, p, dt);
}

void rotate_spheres(RigidSpheres& s, Particles& p, double dt) {
  for (std::size_t k = 0; k < s.count(); ++k) {
    const double angle = s.spin[k].norm() * dt;
    if (angle > 0.0)
      s.orientation[k] = (Eigen::Quaterniond(Eigen::AngleAxisd(angle, s.spin[k].normalized())) * s.orientation[k])
                             .normalized();
  }
  place_boundary_particles(s, p);
}

void wrap_spheres(RigidSpheres& s, Particles& p, const Box& box) {
  for (auto& x : s.centre) x = box.wrap(x);
  for (auto& i : s.image) i.setZero();
  place_boundary_particles(s, p);
  const std::size_t first = p.first_sphere_boundary();
  for (std::size_t b = 0; b < s.offset.size(); ++b) {
    const Vec3 x = p.position[first + b];
    const Vec3 wrapped = box.wrap(x);
    s.image[b] = wrapped - x;
    p.position[first + b] = wrapped;
  }
}

}  // namespace vesph
