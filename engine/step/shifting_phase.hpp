#pragma once
// Particle shifting by the background pressure acting on the positions: each step the
// fluid particles move, besides Δt v, by
//   δx_i = −Δt² (p_b/m) [Σ_j (1/d_i² + 1/d_j²) W'_ij e_ij + Σ_b (1/d_i² + 1/d_b²) W'_ib e_ib],
// at the positions and densities the step starts from, d_b the boundary particles' density
// (ParticleShifting; with numerics.shift_rate the factor −Δt²p_b/m is −Δt λ_s/dx, the
// packing relaxed at a rate of its own): Δt times the transport velocity's
// excess ṽ − v of Adami, Hu & Adams (2013). It is −Δt² p_b/m times the gradient of
// −Σ_k 1/d_k, so it vanishes on the lattice, drives a disordered packing towards uniform
// number density, and changes no velocity, so conserves momentum.
//
// The transport form (numerics.background_pressure_form "transport") also carries each
// particle's velocity and conformation to where it lands, to first order in δx:
//   v_i += κ_i δx_i,   c_i += Σ_j (c_j − c_i) W'_ij (e_ij·δx_i)/d_j,
// the (ṽ − v)·∇ terms of the transport-velocity equations (their momentum term A = ρv(ṽ−v)
// in the non-conservative form, and the conformation's advection along ṽ), κ_i the force
// pass's velocity gradient (engine/step/velocity_gradient_term.hpp) and ∇c the fluid
// partners' difference gradient (exact for linear c away from boundaries). Without them a
// particle shifted across the shear keeps the velocity and stretch of where it came from.
// The velocity correction moves momentum by Σ m κ_i δx_i, which is not zero to round-off
// (it is O(Δt²) per step, and zero on average in steady shear); the energy the shift
// changes is booked in the energy budget's power_shifting (engine/observe/energy_budget.hpp).
// Two passes, δx and then the corrections, each over the density pass's pruned entries with
// mutual pairs (their reactions within a block, as the density and force passes).
#include <vector>

#include "engine/system/system.hpp"

namespace vesph {

// One step's shift, in the system's fluid order.
struct ParticleShift {
  std::vector<Vec3> displacement;          // δx_i, for the fluid slots (a rank's ghosts at zero)
  std::vector<Vec3> velocity_change;       // κ_i δx_i (transport form; empty otherwise)
  std::vector<Mat3> conformation_change;   // (δx_i·∇)c_i (transport form with a polymer; empty otherwise)
};

// The shift for a step of dt; the densities must be those of the current positions, and
// over ranks the ghosts' velocities and conformations those of the step's start
// (SlabDomain::exchange_sample_fields).
ParticleShift particle_shift(const System& system, double dt);

// Applies it: positions, and in the transport form velocities and conformations (the log
// scheme's stored eigen-decomposition follows the corrected c).
void apply_particle_shift(System& system, const ParticleShift& shift);

}  // namespace vesph
