#pragma once
// The drift of the sphere centres under the short-range repulsion, sub-stepped
// (multiple time stepping). At the paper's range τ⁻¹ = 0.001a the repulsion is
// F ≈ F_rep/s at a gap s ≪ 1/τ, so its stiffness F_rep/s² outgrows any fluid Δt
// long before the spheres touch, while the hydrodynamic force varies on the
// fluid's own time scale. The fluid force therefore kicks at the outer step (as
// the rest of the velocity Verlet step), and the repulsion is integrated inside
// the drift by velocity-Verlet sub-steps δ with
//   δ ω ≤ 0.05,         ω² = k(s)/μ, k = −dF/ds, μ the pair's reduced mass
//                       (the sphere's mass against a wall);
//   δ u ≤ 0.025 s,      u the closing speed, so that a pair crosses the kink of
//                       the shifted force at s = 5/τ in small steps.
// The sub-step shrinks as a pair closes, which makes the scheme first order in δ
// (not time-reversible): a head-on elastic collision returns its speed to 0.06 %
// (tests/solids/contact_drift_test.cpp), against the lubrication that dissipates
// most of the approach energy in a suspension.
// The repulsion is central, so it exerts no torque and the spins do not change.
#include <cstddef>
#include <vector>

#include "engine/core/box.hpp"
#include "engine/solids/repulsion.hpp"

namespace vesph {

struct ContactDriftResult {
  WallForces wall_reaction;  // the walls' repulsion on the spheres, averaged over dt
  std::size_t substeps = 0;
  double smallest_gap = std::numeric_limits<double>::infinity();       // over the sub-steps
  double smallest_wall_gap = std::numeric_limits<double>::infinity();  // over the sub-steps
  // Set when the contact needed more than max_substeps: the drift stopped there,
  // `sphere` is the one whose contact set the last sub-step `substep`.
  bool exceeded = false;
  std::size_t sphere = 0;
  double substep = 0.0;
};

struct ContactDriftInput {
  const Repulsion& repulsion;
  const Box& box;
  double radius = 0.0, mass = 0.0;
  bool walls = false;
  double wall_top = 0.0;
  std::size_t max_substeps = 0;  // more than this is an instability
  double stiffness_fraction = 0.05;  // the bound on δω
};

// Advances centres and velocities over dt; `pairs` (the close pairs found at the
// start) get their gaps and normals updated to the end; `contact_force` holds the
// repulsion at the start on entry and at the end on return.
ContactDriftResult drift_with_repulsion(const ContactDriftInput& in, std::vector<SpherePair>& pairs,
                                        std::vector<Vec3>& centres, std::vector<Vec3>& velocities,
                                        std::vector<Vec3>& contact_force, double dt);

// The repulsion at the given positions: sphere–sphere over `pairs`, sphere–wall
// over every sphere when the scene has walls. Returns the walls' reaction.
WallForces repulsion_forces(const ContactDriftInput& in, const std::vector<SpherePair>& pairs,
                            const std::vector<Vec3>& centres, std::vector<Vec3>& contact_force);

}  // namespace vesph
