#include "engine/step/force_phase.hpp"

#include <cmath>

#include "engine/step/boundary_partner.hpp"
#include "engine/step/pair_loop.hpp"

namespace vesph {
namespace {

constexpr double kDimensions = 3.0;  // D in (2.1)

// What the fluid–boundary pairs exert back on the boundaries.
struct Reactions {
  WallForces walls;
  std::vector<Vec3> sphere;  // per sphere: force, torque (left empty by chunks that touch no sphere)
  Reactions& operator+=(const Reactions& o) {
    walls += o.walls;
    if (sphere.empty()) sphere = o.sphere;
    else
      for (std::size_t k = 0; k < o.sphere.size(); ++k) sphere[k] += o.sphere[k];
    return *this;
  }
};

// The state a partner j presents to fluid particle i: its own, or, for a
// boundary particle (wall or sphere), the no-slip velocity of the pair and the
// fluid partner's density and stress.
template <bool Polymer, bool Spheres>
WallForces forces(System& system) {
  Particles& p = system.particles;
  const QuinticKernel& kernel = system.kernel;
  const EquationOfState eos = system.equation_of_state;
  const BoundaryPartner boundary(system);
  const double cutoff2 = kernel.cutoff() * kernel.cutoff();
  const double viscous = 2.0 * (kDimensions + 2.0) * system.spec.fluid.solvent_viscosity;
  const double inv_mass = 1.0 / system.spec.particle_mass();
  const double g = Polymer ? system.polymer->modulus() : 0.0;
  const std::size_t nf = p.fluid_count;
  const std::size_t sphere_terms = Spheres ? 2 * system.spheres->count() : 0;
  const Vec3* x = p.position.data();
  const Vec3* v = p.velocity.data();
  const double* inv_d = p.inverse_density.data();
  const double* p_over_d2 = p.pressure_over_density2.data();
  const Mat3* c = Polymer ? p.conformation.data() : nullptr;

  const Reactions total = parallel_accumulate_over<Reactions>(nf, [&](std::size_t i, Reactions& out) {
    const double inv_di = inv_d[i];
    const Vec3 vi = v[i];
    const double pi_scalar = p_over_d2[i];  // P_i/d_i²
    Mat3 pi_over_d2;                         // Π_i/d_i²
    if constexpr (Polymer)
      pi_over_d2 = system.polymer->stress_tensor(eos.pressure(p.number_density[i]), c[i]) * (inv_di * inv_di);
    Vec3 force = Vec3::Zero();
    Mat3 kappa = Mat3::Zero();

    for_each_partner(system.neighbours, x, i, cutoff2, [&](std::uint32_t j, const Vec3& r, double r2) {
      const double rij = std::sqrt(r2);
      const double inv_r = 1.0 / rij;  // the pair's one division
      const Vec3 e = r * inv_r;
      const double dw = kernel.derivative(rij);
      Vec3 stress_e;  // (Π_i/d_i² + Π_j/d_j²)·e
      Vec3 vj;
      double inv_dj;
      const bool fluid = j < nf;
      if (fluid) {
        inv_dj = inv_d[j];
        vj = v[j];
        if constexpr (Polymer) {
          const double g_over_dj2 = g * inv_dj * inv_dj;
          stress_e = pi_over_d2 * e + (p_over_d2[j] + g_over_dj2) * e - g_over_dj2 * (c[j] * e);
        } else {
          stress_e = (pi_scalar + p_over_d2[j]) * e;
        }
      } else {
        inv_dj = inv_di;  // the boundary particle takes i's density and stress in this pair
        vj = boundary.velocity(i, vi, j, r);
        if constexpr (Polymer)
          stress_e = 2.0 * (pi_over_d2 * e);
        else
          stress_e = 2.0 * pi_scalar * e;
      }
      const Vec3 vij = vi - vj;
      const Vec3 pair = -dw * stress_e + (viscous * e.dot(vij) * inv_r * dw * inv_di * inv_dj) * e;
      force += pair;
      if (!fluid) {
        if (!Spheres || !boundary.is_sphere(j)) {
          (boundary.is_top_wall(j) ? out.walls.top : out.walls.bottom) += pair;
        } else if constexpr (Spheres) {
          // F = Σ_b m a_b, T = Σ_b (x_b − X) × m a_b, m a_b being the reaction of the pair.
          if (out.sphere.empty()) out.sphere.assign(sphere_terms, Vec3::Zero());
          const std::size_t k = boundary.sphere_of(j);
          out.sphere[2 * k] -= pair;
          out.sphere[2 * k + 1] -= boundary.offset(j).cross(pair);
        }
      }
      if constexpr (Polymer) kappa.noalias() -= (dw * inv_dj) * vij * e.transpose();
    });

    p.acceleration[i] = force * inv_mass;
    if constexpr (Polymer) p.velocity_gradient[i] = kappa;
  });

  if constexpr (Spheres) {
    RigidSpheres& s = *system.spheres;
    for (std::size_t k = 0; k < s.count(); ++k) {
      s.force[k] = total.sphere.empty() ? Vec3::Zero() : total.sphere[2 * k];
      s.torque[k] = total.sphere.empty() ? Vec3::Zero() : total.sphere[2 * k + 1];
    }
  }
  return total.walls;
}

}  // namespace

WallForces compute_forces(System& system) {
  const bool polymer = system.polymer.has_value(), spheres = system.spheres.has_value();
  if (polymer) return spheres ? forces<true, true>(system) : forces<true, false>(system);
  return spheres ? forces<false, true>(system) : forces<false, false>(system);
}

}  // namespace vesph
