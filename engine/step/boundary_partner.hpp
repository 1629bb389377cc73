#pragma once
// What a boundary particle (wall or sphere) presents to a fluid partner: the
// no-slip velocity of that pair. Shared by the force pass and the dissipation
// observer so the boundary condition is written once.
#include "engine/boundary/wall_no_slip.hpp"
#include "engine/solids/sphere_no_slip.hpp"
#include "engine/system/system.hpp"

namespace vesph {

class BoundaryPartner {
 public:
  explicit BoundaryPartner(const System& s)
      : fluid_end_(s.particles.fluid_count),
        top_begin_(s.particles.first_top_wall()),
        sphere_begin_(s.particles.first_sphere_boundary()),
        top_(s.walls.top),
        v_bottom_(s.walls.bottom_velocity()),
        v_top_(s.walls.top_velocity()),
        x_(s.particles.position.data()),
        spheres_(s.spheres ? &*s.spheres : nullptr) {}

  [[nodiscard]] bool is_fluid(std::size_t j) const { return j < fluid_end_; }
  [[nodiscard]] bool is_sphere(std::size_t j) const { return j >= sphere_begin_; }
  [[nodiscard]] bool is_top_wall(std::size_t j) const { return j >= top_begin_ && j < sphere_begin_; }
  [[nodiscard]] std::size_t sphere_of(std::size_t j) const { return spheres_->body_of(j - sphere_begin_); }
  [[nodiscard]] double top_plane() const { return top_; }  // z of the top wall (the bottom one is z = 0)
  [[nodiscard]] const Vec3& wall_velocity(bool top) const { return top ? v_top_ : v_bottom_; }
  [[nodiscard]] const RigidSpheres& spheres() const { return *spheres_; }
  // x_j − X for a sphere boundary particle.
  [[nodiscard]] const Vec3& offset(std::size_t j) const { return spheres_->offset[j - sphere_begin_]; }

  // v_j* for boundary particle j seen by fluid particle i; r = x_i − x_j through the pair's image.
  [[nodiscard]] Vec3 velocity(std::size_t i, const Vec3& vi, std::size_t j, const Vec3& r) const {
    if (j < sphere_begin_) {
      const bool top = j >= top_begin_;
      const double fluid_distance = top ? top_ - x_[i].z() : x_[i].z();
      const double wall_distance = top ? x_[j].z() - top_ : -x_[j].z();
      return wall_partner_velocity(vi, top ? v_top_ : v_bottom_, fluid_distance, wall_distance);
    }
    const std::size_t k = sphere_of(j);
    const Vec3& rj = offset(j);
    return sphere_partner_velocity(vi, r + rj, rj, spheres_->radius, spheres_->velocity[k], spheres_->spin[k]);
  }

 private:
  std::size_t fluid_end_, top_begin_, sphere_begin_;
  double top_;
  Vec3 v_bottom_, v_top_;
  const Vec3* x_;
  const RigidSpheres* spheres_;
};

}  // namespace vesph
