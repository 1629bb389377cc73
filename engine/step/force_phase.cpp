#include "engine/step/force_phase.hpp"

#include <cmath>

#include "engine/boundary/wall_no_slip.hpp"
#include "engine/step/pair_loop.hpp"

namespace vesph {
namespace {

constexpr double kDimensions = 3.0;  // D in (2.1)

// The state a partner j presents to fluid particle i: its own, or, for a wall
// particle, the no-slip velocity and the fluid partner's density and stress.
template <bool Polymer>
WallForces forces(System& system) {
  Particles& p = system.particles;
  const QuinticKernel& kernel = system.kernel;
  const EquationOfState eos = system.equation_of_state;
  const double cutoff2 = kernel.cutoff() * kernel.cutoff();
  const double viscous = 2.0 * (kDimensions + 2.0) * system.spec.fluid.solvent_viscosity;
  const double inv_mass = 1.0 / system.spec.particle_mass();
  const double g = Polymer ? system.polymer->modulus() : 0.0;
  const std::size_t nf = p.fluid_count, top_begin = p.first_top_wall();
  const double lz = system.walls.top;
  const Vec3 v_bottom = system.walls.bottom_velocity(), v_top = system.walls.top_velocity();
  const Vec3* x = p.position.data();
  const Vec3* v = p.velocity.data();
  const double* d = p.number_density.data();
  const Mat3* c = Polymer ? p.conformation.data() : nullptr;

  return parallel_sum_over<WallForces>(nf, [&](std::size_t i) {
    WallForces on_walls;
    const double di = d[i];
    const double inv_di = 1.0 / di;
    const Vec3 vi = v[i];
    const double pi_scalar = eos.pressure(di) * inv_di * inv_di;  // P_i/d_i²
    Mat3 pi_over_d2;                                             // Π_i/d_i²
    if constexpr (Polymer) pi_over_d2 = system.polymer->stress_tensor(eos.pressure(di), c[i]) * (inv_di * inv_di);
    Vec3 force = Vec3::Zero();
    Mat3 kappa = Mat3::Zero();

    for_each_partner(system.neighbours, x, i, cutoff2, [&](std::uint32_t j, const Vec3& r, double r2) {
      const double rij = std::sqrt(r2);
      const Vec3 e = r / rij;
      const double dw = kernel.derivative(rij);
      Vec3 stress_e;  // (Π_i/d_i² + Π_j/d_j²)·e
      Vec3 vj;
      double inv_dj;
      const bool wall = j >= nf;
      if (!wall) {
        inv_dj = 1.0 / d[j];
        vj = v[j];
        const double pj = eos.pressure(d[j]);
        if constexpr (Polymer)
          stress_e = pi_over_d2 * e + ((pj + g) * e - g * (c[j] * e)) * (inv_dj * inv_dj);
        else
          stress_e = (pi_scalar + pj * inv_dj * inv_dj) * e;
      } else {
        // The wall particle takes i's density and stress in this pair.
        inv_dj = inv_di;
        const bool top = j >= top_begin;
        const double fluid_distance = top ? lz - x[i].z() : x[i].z();
        const double wall_distance = top ? x[j].z() - lz : -x[j].z();
        vj = wall_partner_velocity(vi, top ? v_top : v_bottom, fluid_distance, wall_distance);
        if constexpr (Polymer)
          stress_e = 2.0 * (pi_over_d2 * e);
        else
          stress_e = 2.0 * pi_scalar * e;
      }
      const Vec3 vij = vi - vj;
      const Vec3 pair = -dw * stress_e + (viscous * e.dot(vij) / rij * dw * inv_di * inv_dj) * e;
      force += pair;
      if (wall) (j >= top_begin ? on_walls.top : on_walls.bottom) += pair;
      if constexpr (Polymer) kappa.noalias() -= (dw * inv_dj) * vij * e.transpose();
    });

    p.acceleration[i] = force * inv_mass;
    if constexpr (Polymer) p.velocity_gradient[i] = kappa;
    return on_walls;
  });
}

}  // namespace

WallForces compute_forces(System& system) {
  return system.polymer ? forces<true>(system) : forces<false>(system);
}

}  // namespace vesph
