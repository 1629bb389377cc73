#pragma once
#include "engine/step/force_phase.hpp"

namespace vesph {

// Adds the SPH pairs between boundary particles of different bodies (engine/solids/
// body_pair_law.hpp) to the sphere forces and torques that compute_forces left, and
// returns their reaction on the walls (the force the walls exert on the spheres).
// Only bodies within a cutoff of each other are searched. A no-op without the pairs.
WallForces add_body_pair_forces(System& system);

// The power the same pairs' viscous terms dissipate at the current state (0 without
// them): part of the discrete dissipation, as the fluid pairs' θ^visc is.
double body_pair_viscous_dissipation(const System& system);

}  // namespace vesph
