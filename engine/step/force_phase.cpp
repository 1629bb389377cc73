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

// What the fluid–fluid pair loop reads, by value and as plain arrays so that the
// loop vectorises (gathers over the listed partners).
struct FluidPairData {
  QuinticKernel kernel;
  double viscous;  // 2(D+2)η_s
  const double* inv_d;
  const double* p_over_d2;  // Newtonian: P/d²
  const double* v;          // 3 per particle
  const double* stress;  // Oldroyd-B: Π/d², 6 per particle (xx, yy, zz, xy, xz, yz)
};

// Sums over the fluid partners of i of the pair force less its Π_i part (f), of
// −W' e (a, which Π_i/d_i² multiplies once), and of κ_i's terms −(W'/d_j) v_ij eᵀ.
// The pair force is −W'(Π_i/d_i² + Π_j/d_j²)·e + (2(D+2)η_s W' e·v_ij / (r d_i d_j)) e,
// Π_j = P_j I − G(c_j − I) (Newtonian: Π = P I, and only f is summed).
struct FluidPairSums {
  double fx = 0, fy = 0, fz = 0;
  double ax = 0, ay = 0, az = 0;
  double k00 = 0, k01 = 0, k02 = 0, k10 = 0, k11 = 0, k12 = 0, k20 = 0, k21 = 0, k22 = 0;
};

template <bool Polymer>
FluidPairSums fluid_pair_sums(const PairFrame pair, std::size_t begin, std::size_t end,
                                       const FluidPairData in, const Vec3 vi, const double inv_di,
                                       const double pi_scalar) {
  const QuinticKernel kernel = in.kernel;
  const double* inv_d = in.inv_d;
  const double* p_over_d2 = in.p_over_d2;
  const double* vd = in.v;
  const double* stress = in.stress;
  const double viscous = in.viscous;
  const double vix = vi.x(), viy = vi.y(), viz = vi.z();
  double fx = 0.0, fy = 0.0, fz = 0.0, ax = 0.0, ay = 0.0, az = 0.0;
  double k00 = 0.0, k01 = 0.0, k02 = 0.0, k10 = 0.0, k11 = 0.0, k12 = 0.0, k20 = 0.0, k21 = 0.0, k22 = 0.0;
  const double cutoff2 = kernel.cutoff() * kernel.cutoff();
  VESPH_PAIR_SIMD_PRAGMA(reduction(+ : fx, fy, fz, ax, ay, az, k00, k01, k02, k10, k11, k12, k20, k21, k22))
  for (std::size_t k = begin; k < end; ++k) {
    const PairGeometry g = pair(k);
    if constexpr (!kVectorisedPairs)
      if (g.r2 >= cutoff2) continue;
    const std::int32_t j = static_cast<std::int32_t>(g.j);  // 32-bit offsets: gathers
    const double rij = std::sqrt(g.r2);
    const double inv_r = 1.0 / rij;  // the pair's one division
    const double ex = g.rx * inv_r, ey = g.ry * inv_r, ez = g.rz * inv_r;
    const double dw = kernel.derivative(rij);
    const double inv_dj = inv_d[j];
    const double vx = vix - vd[3 * j], vy = viy - vd[3 * j + 1], vz = viz - vd[3 * j + 2];
    const double viscous_part = viscous * (ex * vx + ey * vy + ez * vz) * inv_r * dw * inv_di * inv_dj;
    if constexpr (Polymer) {
      const std::int32_t o = 6 * j;  // Π_j/d_j², indexed (not a pointer) so that the loads gather
      const double sxx = stress[o], syy = stress[o + 1], szz = stress[o + 2];
      const double sxy = stress[o + 3], sxz = stress[o + 4], syz = stress[o + 5];
      fx += viscous_part * ex - dw * (sxx * ex + sxy * ey + sxz * ez);
      fy += viscous_part * ey - dw * (sxy * ex + syy * ey + syz * ez);
      fz += viscous_part * ez - dw * (sxz * ex + syz * ey + szz * ez);
      ax -= dw * ex;
      ay -= dw * ey;
      az -= dw * ez;
      const double s = dw * inv_dj;
      k00 -= s * vx * ex; k01 -= s * vx * ey; k02 -= s * vx * ez;
      k10 -= s * vy * ex; k11 -= s * vy * ey; k12 -= s * vy * ez;
      k20 -= s * vz * ex; k21 -= s * vz * ey; k22 -= s * vz * ez;
    } else {
      const double along = -dw * (pi_scalar + p_over_d2[j]) + viscous_part;
      fx += along * ex;
      fy += along * ey;
      fz += along * ez;
    }
  }
  return {fx, fy, fz, ax, ay, az, k00, k01, k02, k10, k11, k12, k20, k21, k22};
}

// Momentum (and, for Oldroyd-B, the velocity gradient κ) of every fluid particle.
template <bool Polymer, bool Spheres>
WallForces forces(System& system) {
  Particles& p = system.particles;
  const QuinticKernel& kernel = system.kernel;
  const BoundaryPartner boundary(system);
  const double cutoff2 = kernel.cutoff() * kernel.cutoff();
  const double viscous = 2.0 * (kDimensions + 2.0) * system.spec.fluid.solvent_viscosity;
  const double inv_mass = 1.0 / system.spec.particle_mass();
  const std::size_t nf = p.fluid_count;
  const std::size_t sphere_terms = Spheres ? 2 * system.spheres->count() : 0;
  const Vec3* x = p.position.data();
  const Vec3* v = p.velocity.data();
  const double* inv_d = p.inverse_density.data();
  const double* p_over_d2 = Polymer ? nullptr : p.pressure_over_density2.data();
  const FluidPairData fluid{kernel, viscous, inv_d, p_over_d2, v->data(),
                            Polymer ? p.stress_over_density2.data()->data() : nullptr};

  const Reactions total = parallel_accumulate_over<Reactions>(nf, [&](std::size_t i, Reactions& out) {
    const double inv_di = inv_d[i];
    const Vec3 vi = v[i];
    const double pi_scalar = Polymer ? 0.0 : p_over_d2[i];  // P_i/d_i² (Newtonian)
    Mat3 pi_over_d2;                                          // Π_i/d_i² (Oldroyd-B)
    if constexpr (Polymer) {
      const std::array<double, 6>& m = p.stress_over_density2[i];
      pi_over_d2 << m[0], m[3], m[4], m[3], m[1], m[5], m[4], m[5], m[2];
    }

    const std::size_t fluid_end = system.neighbours.boundary_begin(i);
    const FluidPairSums sums = fluid_pair_sums<Polymer>(PairFrame(system.neighbours, x, i),
                                                        system.neighbours.begin(i), fluid_end, fluid, vi, inv_di,
                                                        pi_scalar);
    Vec3 force(sums.fx, sums.fy, sums.fz);
    Mat3 kappa;
    if constexpr (Polymer) {
      force += pi_over_d2 * Vec3(sums.ax, sums.ay, sums.az);
      kappa << sums.k00, sums.k01, sums.k02, sums.k10, sums.k11, sums.k12, sums.k20, sums.k21, sums.k22;
    }

    // Boundary partners (walls, spheres): the no-slip velocity of the pair, i's own
    // density and stress for the boundary particle, and the reaction on the body.
    for_each_listed_partner(system.neighbours, x, i, fluid_end, system.neighbours.end(i), cutoff2,
                            [&](std::uint32_t j, const Vec3& r, double r2) {
      const double rij = std::sqrt(r2);
      const double inv_r = 1.0 / rij;
      const Vec3 e = r * inv_r;
      const double dw = kernel.derivative(rij);
      const Vec3 vij = vi - boundary.velocity(i, vi, j, r);
      Vec3 stress_e;  // 2(Π_i/d_i²)·e
      if constexpr (Polymer)
        stress_e = 2.0 * (pi_over_d2 * e);
      else
        stress_e = 2.0 * pi_scalar * e;
      const Vec3 pair_force = -dw * stress_e + (viscous * e.dot(vij) * inv_r * dw * inv_di * inv_di) * e;
      force += pair_force;
      if (!Spheres || !boundary.is_sphere(j)) {
        (boundary.is_top_wall(j) ? out.walls.top : out.walls.bottom) += pair_force;
      } else if constexpr (Spheres) {
        // F = Σ_b m a_b, T = Σ_b (x_b − X) × m a_b, m a_b being the reaction of the pair.
        if (out.sphere.empty()) out.sphere.assign(sphere_terms, Vec3::Zero());
        const std::size_t k = boundary.sphere_of(j);
        out.sphere[2 * k] -= pair_force;
        out.sphere[2 * k + 1] -= boundary.offset(j).cross(pair_force);
      }
      if constexpr (Polymer) kappa.noalias() -= (dw * inv_di) * vij * e.transpose();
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
