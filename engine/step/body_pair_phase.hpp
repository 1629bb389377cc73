#pragma once
#include "engine/step/force_phase.hpp"

namespace vesph {

// Adds the SPH pairs between boundary particles of different bodies (engine/solids/
// body_pair_law.hpp) to the sphere forces and torques that compute_forces left, and
// returns their reaction on the walls (the force the walls exert on the spheres).
// Only bodies within a cutoff of each other are searched. A no-op without the pairs.
WallForces add_body_pair_forces(System& system);

// The same pairs' powers at the current state (all 0 without them). Per pair, f on one
// site and −f on the other, v the sites' relative rigid velocity: f·v splits into the
// viscous term's −(dissipation) and the background pressure's share (a conservative
// force: its power averages out); the bodies' share goes to the free spheres, or comes
// from what prescribes the walls and held spheres.
struct BodyPairPower {
  double viscous_dissipation = 0.0;  // −f_visc·v ≥ 0, part of the discrete dissipation as θ^visc is
  double pressure_power = 0.0;       // f_P0·v
  double boundary_power = 0.0;       // put in by the walls and prescribed spheres
  double free_body_power = 0.0;      // Σ over the free spheres of F·V + T·Ω from the pairs
  BodyPairPower& operator+=(const BodyPairPower& o) {
    viscous_dissipation += o.viscous_dissipation;
    pressure_power += o.pressure_power;
    boundary_power += o.boundary_power;
    free_body_power += o.free_body_power;
    return *this;
  }
};
BodyPairPower body_pair_power(const System& system);

}  // namespace vesph
