#include "engine/step/force_phase.hpp"

#include <cmath>

#include "engine/step/boundary_partner.hpp"
#include "engine/step/cluster_loop.hpp"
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

// What the fluid–fluid pair loop reads per partner j, as plain arrays.
struct FluidPairData {
  QuinticKernel kernel;
  double viscous;  // 2(D+2)η_s
  const double* inv_d;
  const double* p_over_d2;  // Newtonian: P/d²
  const double* v;          // 3 per particle
  const double* stress;     // Oldroyd-B: Π/d², 6 per particle (xx, yy, zz, xy, xz, yz)
};

// Sums over the fluid partners of each member i of a cluster (one per lane) of the
// pair force less its Π_i part (f), of −W' e (a, which Π_i/d_i² multiplies once), and
// of κ_i's terms −(W'/d_j) v_ij eᵀ. The pair force is
// −W'(Π_i/d_i² + Π_j/d_j²)·e + (2(D+2)η_s W' e·v_ij / (r d_i d_j)) e,
// Π_j = P_j I − G(c_j − I) (Newtonian: Π = P I, and only f is summed).
struct FluidPairSums {
  Lanes fx = 0.0, fy = 0.0, fz = 0.0;
  Lanes ax = 0.0, ay = 0.0, az = 0.0;
  Lanes k00 = 0.0, k01 = 0.0, k02 = 0.0, k10 = 0.0, k11 = 0.0, k12 = 0.0, k20 = 0.0, k21 = 0.0, k22 = 0.0;
};

// Flattened for the reason fluid_kernel_sums (density_phase.cpp) is.
template <bool Polymer>
[[gnu::flatten]] FluidPairSums fluid_pair_sums(const NeighbourList& list, const Vec3* x, std::size_t c, const FluidPairData in) {
  const QuinticKernel kernel = in.kernel;
  const double* inv_d = in.inv_d;
  const double* p_over_d2 = in.p_over_d2;
  const double* vd = in.v;
  const double* stress = in.stress;
  const double viscous = in.viscous;
  const std::uint32_t* m = list.cluster_members(c);
  const Lanes vix = lanes_of(m, [&](std::uint32_t i) { return vd[3 * i]; });
  const Lanes viy = lanes_of(m, [&](std::uint32_t i) { return vd[3 * i + 1]; });
  const Lanes viz = lanes_of(m, [&](std::uint32_t i) { return vd[3 * i + 2]; });
  const Lanes viscous_inv_di = viscous * lanes_of(m, [&](std::uint32_t i) { return inv_d[i]; });
  Lanes pi_scalar = 0.0;  // P_i/d_i² (Newtonian)
  if constexpr (!Polymer) pi_scalar = lanes_of(m, [&](std::uint32_t i) { return p_over_d2[i]; });
  FluidPairSums s;
  for_each_cluster_entry(list, x, c, [&](std::uint32_t j, const Lanes& rx, const Lanes& ry, const Lanes& rz,
                                         const Lanes& r2) {
    const Lanes rij = stdx::sqrt(r2);
    const Lanes inv_r = pair_inverse_distance(rij);  // the pair's one division
    const Lanes ex = rx * inv_r, ey = ry * inv_r, ez = rz * inv_r;
    const Lanes dw = kernel.derivative(rij);
    const double inv_dj = inv_d[j];
    const Lanes vx = vix - vd[3 * j], vy = viy - vd[3 * j + 1], vz = viz - vd[3 * j + 2];
    const Lanes viscous_part = (ex * vx + ey * vy + ez * vz) * inv_r * dw * viscous_inv_di * inv_dj;
    if constexpr (Polymer) {
      const double* sj = stress + 6 * j;  // Π_j/d_j²
      const double sxx = sj[0], syy = sj[1], szz = sj[2], sxy = sj[3], sxz = sj[4], syz = sj[5];
      s.fx += viscous_part * ex - dw * (sxx * ex + sxy * ey + sxz * ez);
      s.fy += viscous_part * ey - dw * (sxy * ex + syy * ey + syz * ez);
      s.fz += viscous_part * ez - dw * (sxz * ex + syz * ey + szz * ez);
      s.ax -= dw * ex;
      s.ay -= dw * ey;
      s.az -= dw * ez;
      const Lanes w = dw * inv_dj;
      const Lanes wx = w * vx, wy = w * vy, wz = w * vz;
      s.k00 -= wx * ex; s.k01 -= wx * ey; s.k02 -= wx * ez;
      s.k10 -= wy * ex; s.k11 -= wy * ey; s.k12 -= wy * ez;
      s.k20 -= wz * ex; s.k21 -= wz * ey; s.k22 -= wz * ez;
    } else {
      const Lanes along = viscous_part - dw * (pi_scalar + p_over_d2[j]);
      s.fx += along * ex;
      s.fy += along * ey;
      s.fz += along * ez;
    }
  });
  return s;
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
  const std::size_t sphere_terms = Spheres ? 2 * system.spheres->count() : 0;
  const Vec3* x = p.position.data();
  const Vec3* v = p.velocity.data();
  const double* inv_d = p.inverse_density.data();
  const double* p_over_d2 = Polymer ? nullptr : p.pressure_over_density2.data();
  const FluidPairData fluid{kernel, viscous, inv_d, p_over_d2, v->data(),
                            Polymer ? p.stress_over_density2.data()->data() : nullptr};

  const NeighbourList& list = system.neighbours;
  const Reactions total = parallel_accumulate_over<Reactions>(list.cluster_count(), [&](std::size_t c, Reactions& out) {
    const FluidPairSums sums = fluid_pair_sums<Polymer>(list, x, c, fluid);
    const std::uint32_t* members = list.cluster_members(c);
    for (std::size_t lane = 0; lane < list.cluster_size(c); ++lane) {
      const std::size_t i = members[lane];
      const double inv_di = inv_d[i];
      const Vec3 vi = v[i];
      const double pi_scalar = Polymer ? 0.0 : p_over_d2[i];  // P_i/d_i² (Newtonian)
      Mat3 pi_over_d2;                                          // Π_i/d_i² (Oldroyd-B)
      Vec3 force(sums.fx[lane], sums.fy[lane], sums.fz[lane]);
      Mat3 kappa;
      if constexpr (Polymer) {
        const std::array<double, 6>& m = p.stress_over_density2[i];
        pi_over_d2 << m[0], m[3], m[4], m[3], m[1], m[5], m[4], m[5], m[2];
        force += pi_over_d2 * Vec3(sums.ax[lane], sums.ay[lane], sums.az[lane]);
        kappa << sums.k00[lane], sums.k01[lane], sums.k02[lane], sums.k10[lane], sums.k11[lane], sums.k12[lane],
            sums.k20[lane], sums.k21[lane], sums.k22[lane];
      }

      // Boundary partners (walls, spheres): the no-slip velocity of the pair, i's own
      // density and stress for the boundary particle, and the reaction on the body.
      for_each_listed_partner(list, x, i, list.boundary_begin(i), list.boundary_end(i), cutoff2,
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
    }
  }, kClusterGrain);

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
