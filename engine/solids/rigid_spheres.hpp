#pragma once
// The suspended rigid spheres (MODEL.md §4–5), one entry per sphere, plus the
// body-frame layout of their boundary particles. All spheres share one radius,
// so sphere k owns boundary particles [k·per_sphere, (k+1)·per_sphere) of the
// sphere range in Particles.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "engine/core/box.hpp"
#include "engine/solids/sphere_pairs.hpp"

namespace vesph {

struct RigidSpheres {
  double radius = 0.0;   // a
  double mass = 0.0;     // M = ρ0 (4/3)π a³
  double inertia = 0.0;  // I = 0.4 M a²
  std::size_t per_sphere = 0;
  bool moves_freely = true;  // false: V and Ω are prescribed (held, held and spun, or translating)
  bool translates = false;   // prescribed V ≠ 0: the centres drift at it

  std::vector<Vec3> centre;    // X (wrapped at neighbour rebuilds only)
  std::vector<Vec3> velocity;  // V
  std::vector<Vec3> spin;      // Ω
  std::vector<Eigen::Quaterniond> orientation;
  std::vector<Vec3> force;          // F on each sphere from the fluid
  std::vector<Vec3> torque;         // T from the fluid
  std::vector<Vec3> contact_force;  // the repulsion (sub-stepped in the drift; lubrication is split apart)
  std::size_t contact_substeps = 1;       // sub-steps of the latest drift
  std::size_t contact_substeps_most = 1;  // over the run

  std::vector<Vec3> body_offset;  // per boundary particle of one sphere, body frame
  double outer_shell = 0.0;       // the largest |body_offset|: how far a sphere's particles reach from its centre
  std::vector<Vec3> offset;       // per boundary particle, x_b − X in the lab frame
  std::vector<Vec3> image;        // per boundary particle, periodic shift applied at the last rebuild

  // Close pairs of the latest force evaluation (lubrication and repulsion act on them).
  std::vector<SpherePair> close_pairs;
  double smallest_gap = std::numeric_limits<double>::infinity();       // at the latest evaluation
  double smallest_gap_seen = std::numeric_limits<double>::infinity();  // over the run
  double smallest_wall_gap_seen = std::numeric_limits<double>::infinity();

  [[nodiscard]] std::size_t count() const { return centre.size(); }
  [[nodiscard]] std::size_t body_of(std::size_t boundary_index) const { return boundary_index / per_sphere; }
  [[nodiscard]] Vec3 surface_velocity(std::size_t k, const Vec3& r) const { return velocity[k] + spin[k].cross(r); }
  [[nodiscard]] std::size_t bytes() const;
};

}  // namespace vesph
