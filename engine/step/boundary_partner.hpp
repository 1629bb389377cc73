#pragma once
// What a boundary particle (wall or sphere) presents to the fluid particles in the
// lanes of a cluster: the no-slip velocity of each pair. Shared by the force pass and
// the dissipation observer so the boundary condition is written once. Included only
// by sources compiled for the build machine's vector width (core/lanes.hpp).
#include "engine/boundary/wall_no_slip.hpp"
#include "engine/solids/sphere_no_slip.hpp"
#include "engine/system/system.hpp"

namespace vesph {

class BoundaryPartner {
 public:
  explicit BoundaryPartner(const System& s)
      : top_begin_(s.particles.first_top_wall()),
        sphere_begin_(s.particles.first_sphere_boundary()),
        top_(s.walls.top),
        rule_(s.no_slip),
        v_bottom_(s.walls.bottom_velocity()),
        v_top_(s.walls.top_velocity()),
        x_(s.particles.position.data()),
        spheres_(s.spheres ? &*s.spheres : nullptr) {}

  [[nodiscard]] bool is_sphere(std::size_t j) const { return j >= sphere_begin_; }
  [[nodiscard]] bool is_top_wall(std::size_t j) const { return j >= top_begin_ && j < sphere_begin_; }
  [[nodiscard]] std::size_t sphere_of(std::size_t j) const { return spheres_->body_of(j - sphere_begin_); }
  // x_j − X for a sphere boundary particle.
  [[nodiscard]] const Vec3& offset(std::size_t j) const { return spheres_->offset[j - sphere_begin_]; }

  // The centre of sphere boundary particle j's sphere as the fluid particles of a pair see it,
  // through the pair's image `shift`: X + (the particle's own periodic shift) + shift. The
  // boundary particles of the sphere seen through one image give the same point (or one an
  // ulp away, where a particle's wrap into the box rounded), so a pass can take the fluid's
  // side of their pairs (sphere_side) once for a run of them and again where the point differs.
  [[nodiscard]] Vec3 centre_seen(std::size_t j, const Vec3& shift) const {
    return spheres_->centre[sphere_of(j)] + (spheres_->image[j - sphere_begin_] + shift);
  }
  // The fluid particles at xi (lanes) against the sphere of boundary particle j, whose centre
  // they see at `centre`.
  [[nodiscard]] SphereFluidSide sphere_side(std::size_t j, const Vec3& centre, const Lanes3& xi) const {
    const std::size_t k = sphere_of(j);
    return sphere_fluid_side({xi.x - centre.x(), xi.y - centre.y(), xi.z - centre.z()}, spheres_->radius,
                             spheres_->velocity[k], spheres_->spin[k]);
  }
  // v_j* (and its extrapolation ratio) for sphere boundary particle j seen by fluid particles
  // with velocities vi and that side.
  [[nodiscard]] NoSlipVelocity sphere_velocity(std::size_t j, const SphereFluidSide& fluid, const Lanes3& vi) const {
    const std::size_t k = sphere_of(j);
    return sphere_partner_velocity(rule_, vi, fluid, offset(j), spheres_->radius, spheres_->velocity[k],
                                   spheres_->spin[k]);
  }
  // v_j* for wall particle j seen by fluid particles with velocities vi at heights zi.
  [[nodiscard]] NoSlipVelocity wall_velocity(std::size_t j, const Lanes3& vi, const Lanes& zi) const {
    const bool top = j >= top_begin_;
    const Lanes fluid_distance = top ? top_ - zi : zi;
    const double wall_distance = top ? x_[j].z() - top_ : -x_[j].z();
    return wall_partner_velocity(rule_, vi, top ? v_top_ : v_bottom_, fluid_distance, wall_distance);
  }
  // Either, for boundary particle j seen through `shift` by fluid particles at xi with
  // velocities vi. Spheres = false: the scene has none, so j is a wall particle.
  template <bool Spheres>
  [[nodiscard]] NoSlipVelocity velocity(std::size_t j, const Vec3& shift, const Lanes3& vi, const Lanes3& xi) const {
    if constexpr (Spheres) {
      if (j >= sphere_begin_) return sphere_velocity(j, sphere_side(j, centre_seen(j, shift), xi), vi);
    }
    return wall_velocity(j, vi, xi.z);
  }

 private:
  std::size_t top_begin_, sphere_begin_;
  double top_;
  NoSlipRule rule_;
  Vec3 v_bottom_, v_top_;
  const Vec3* x_;
  const RigidSpheres* spheres_;
};

}  // namespace vesph
