#pragma once
// The sphere-only parts of a step: contact forces at the current positions, the
// semi-implicit lubrication after each kick, and the drift with the repulsion
// sub-stepped inside it. Called only for scenes with spheres.
#include "engine/step/force_phase.hpp"

namespace vesph {

// Finds close sphere pairs, records the smallest gaps, and sets the repulsion
// (contact_force) at the current positions; returns the walls' repulsion on the spheres.
WallForces compute_sphere_contacts(System& system);

// V += h F/M, Ω += h T/I with the fluid's F, T, then lubrication over h by pairwise splitting.
void kick_spheres_with_lubrication(System& system, double h);

// X, V over dt under the repulsion in sub-steps (engine/solids/contact_drift.hpp),
// orientations by Ω dt, boundary particles carried along; returns the walls'
// repulsion on the spheres averaged over dt. A contact that needs more than
// 10⁵ sub-steps in one step is an instability (InstabilityError naming the sphere).
WallForces drift_spheres_with_contacts(System& system, double dt);

}  // namespace vesph
