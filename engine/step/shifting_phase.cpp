#include "engine/step/shifting_phase.hpp"

#include <array>

#include "engine/core/symmetric_eigen.hpp"
#include "engine/step/boundary_partner.hpp"
#include "engine/step/cluster_loop.hpp"
#include "engine/step/parallel_loops.hpp"
#include "engine/step/velocity_gradient_term.hpp"

namespace vesph {
namespace {

// c's six independent components (xx, yy, zz, xy, xz, yz) as (row, column).
constexpr std::array<std::array<int, 2>, 6> kSymmetric = {{{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}};

template <bool Spheres>
void shift_clusters(const System& system, double dt, ParticleShift& out) {
  const Particles& p = system.particles;
  const NeighbourList& list = system.neighbours;
  const QuinticKernel& kernel = system.kernel;
  const ParticleShifting& shifting = *system.shifting;
  const double scale = -dt * dt * shifting.background_pressure / system.equation_of_state.particle_mass;
  const double boundary_inv_d2 = shifting.boundary_inverse_density2;
  const bool advects = shifting.advects, polymer = advects && p.has_polymer();
  const double* inv_d = p.inverse_density.data();
  const Vec3* x = p.position.data();
  const double* v = p.velocity.data()->data();
  const Mat3* conf = p.conformation.data();
  const BoundaryPartner boundary(system);
  parallel_over(list.cluster_count(), [&](std::size_t c) {
    const std::uint32_t* m = list.cluster_members(c);
    const Lanes inv_di = lanes_of(m, [&](std::uint32_t i) { return inv_d[i]; });
    const Lanes inv_di2 = inv_di * inv_di;
    const Lanes3 vi = lane_vectors_of(m, v);
    const Lanes3 xi = lane_vectors_of(m, x->data());
    std::array<Lanes, 6> ci{};
    if (polymer)
      for (int k = 0; k < 6; ++k) ci[k] = lanes_of(m, [&](std::uint32_t i) { return conf[i](kSymmetric[k][0], kSymmetric[k][1]); });
    Lanes sx = 0.0, sy = 0.0, sz = 0.0;
    std::array<Lanes, 9> kappa;
    for (Lanes& k : kappa) k = 0.0;
    std::array<std::array<Lanes, 3>, 6> grad_c;  // ∂c_k/∂x_d
    for (auto& row : grad_c)
      for (Lanes& g : row) g = 0.0;
    for_each_cluster_entry(list, x, c, list.cluster_begin(c), list.boundary_begin(c),
                           [&](std::uint32_t j, const Lanes& rx, const Lanes& ry, const Lanes& rz, const Lanes& r2) {
      const PairGeometry g = pair_geometry(kernel, rx, ry, rz, r2);
      const Lanes w = g.dw * (inv_di2 + inv_d[j] * inv_d[j]);
      sx += w * g.ex;
      sy += w * g.ey;
      sz += w * g.ez;
      if (!advects) return;
      const Lanes w_over_dj = g.dw * inv_d[j];
      add_velocity_gradient_term(kappa, w_over_dj, vi.x - v[3 * j], vi.y - v[3 * j + 1], vi.z - v[3 * j + 2], g.ex,
                                 g.ey, g.ez);
      if (polymer)
        for (int k = 0; k < 6; ++k) {
          const Lanes difference = w_over_dj * (conf[j](kSymmetric[k][0], kSymmetric[k][1]) - ci[k]);
          grad_c[k][0] += difference * g.ex;
          grad_c[k][1] += difference * g.ey;
          grad_c[k][2] += difference * g.ez;
        }
    });
    for_each_cluster_entry_of(list, list.entries(), x, c, list.boundary_begin(c), list.cluster_end(c),
                              [&](std::size_t k, std::uint32_t j, const Lanes& rx, const Lanes& ry, const Lanes& rz,
                                  const Lanes& r2) {
      const PairGeometry g = pair_geometry(kernel, rx, ry, rz, r2);
      const Lanes w = g.dw * (inv_di2 + boundary_inv_d2);
      sx += w * g.ex;
      sy += w * g.ey;
      sz += w * g.ez;
      if (!advects) return;
      // The boundary particle's no-slip velocity, as the force pass forms κ with it.
      const Vec3& image = list.shift_of_image()[NeighbourList::image_of(list.entries()[k])];
      const NoSlipVelocity no_slip = boundary.velocity<Spheres>(j, image, vi, xi);
      add_velocity_gradient_term(kappa, g.dw * inv_di, vi.x - no_slip.velocity.x, vi.y - no_slip.velocity.y,
                                 vi.z - no_slip.velocity.z, g.ex, g.ey, g.ez);
    });
    for (std::size_t lane = 0; lane < list.cluster_size(c); ++lane) {
      const std::uint32_t i = m[lane];
      const Vec3 d = scale * Vec3(sx[lane], sy[lane], sz[lane]);
      out.displacement[i] = d;
      if (!advects) continue;
      Mat3 k;
      k << kappa[0][lane], kappa[1][lane], kappa[2][lane], kappa[3][lane], kappa[4][lane], kappa[5][lane],
          kappa[6][lane], kappa[7][lane], kappa[8][lane];
      out.velocity_change[i] = k * d;
      if (!polymer) continue;
      Mat3& dc = out.conformation_change[i];
      for (int q = 0; q < 6; ++q) {
        const double change = grad_c[q][0][lane] * d.x() + grad_c[q][1][lane] * d.y() + grad_c[q][2][lane] * d.z();
        dc(kSymmetric[q][0], kSymmetric[q][1]) = change;
        dc(kSymmetric[q][1], kSymmetric[q][0]) = change;
      }
    }
  }, kClusterGrain);
}

}  // namespace

ParticleShift particle_shift(const System& system, double dt) {
  const Particles& p = system.particles;
  ParticleShift out;
  out.displacement.assign(p.fluid_count, Vec3::Zero());
  if (system.shifting->advects) {
    out.velocity_change.assign(p.fluid_count, Vec3::Zero());
    if (p.has_polymer()) out.conformation_change.assign(p.fluid_count, Mat3::Zero());
  }
  if (system.spheres) shift_clusters<true>(system, dt, out);
  else shift_clusters<false>(system, dt, out);
  return out;
}

void apply_particle_shift(System& system, const ParticleShift& shift) {
  Particles& p = system.particles;
  const bool velocity = !shift.velocity_change.empty(), conformation = !shift.conformation_change.empty();
  const bool basis = conformation && !p.conformation_basis.empty();
  parallel_over(p.fluid_count, [&](std::size_t i) {
    p.position[i] += shift.displacement[i];
    if (velocity) p.velocity[i] += shift.velocity_change[i];
    if (!conformation) return;
    p.conformation[i] += shift.conformation_change[i];
    if (!basis) return;
    // The stored decomposition rotated onto the corrected c, which it leaves nearly diagonal.
    SymmetricEigen& e = p.conformation_basis[i];
    const SymmetricEigen rotated = near_diagonal_eigen(e.vectors.transpose() * p.conformation[i] * e.vectors);
    e.vectors = e.vectors * rotated.vectors;
    e.values = rotated.values;
  });
}

}  // namespace vesph
