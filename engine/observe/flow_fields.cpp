#include "engine/observe/flow_fields.hpp"

#include <cmath>

#include "engine/fluid/oldroyd_b.hpp"
#include "engine/parallel/slab_domain.hpp"
#include "engine/step/body_pair_phase.hpp"
#include "engine/step/boundary_partner.hpp"
#include "engine/step/cluster_loop.hpp"
#include "engine/step/parallel_loops.hpp"
#include "engine/step/velocity_gradient_term.hpp"
#include "engine/step/viscous_pair_power.hpp"

namespace vesph {
namespace {

struct Totals {
  double viscous = 0.0, elastic = 0.0;
  Totals& operator+=(const Totals& o) {
    viscous += o.viscous;
    elastic += o.elastic;
    return *this;
  }
};
// Over the partners of each member of a cluster (one per lane): θ^visc before its factor
// (D+2)η_s (engine/step/viscous_pair_power.hpp) and κ = −Σ_j (W'/d_j) v_ij eᵀ, a
// boundary partner carrying its no-slip velocity and i's own density.
struct ClusterFlowSums {
  Lanes theta = 0.0;
  std::array<Lanes, 9> kappa{};  // row-major
};

template <bool Spheres>
[[gnu::flatten, gnu::noinline]] ClusterFlowSums cluster_flow_sums(const NeighbourList& list, const Vec3* x,
                                                                  const double* v, const double* inv_d,
                                                                  const QuinticKernel kernel,
                                                                  const BoundaryPartner& boundary, std::size_t c) {
  const std::uint32_t* m = list.cluster_members(c);
  const Lanes3 vi = lane_vectors_of(m, v);
  const Lanes inv_di = lanes_of(m, [&](std::uint32_t i) { return inv_d[i]; });
  ClusterFlowSums s;
  for (Lanes& k : s.kappa) k = 0.0;

  for_each_cluster_entry(list, x, c, list.cluster_begin(c), list.boundary_begin(c),
                         [&](std::uint32_t j, const Lanes& rx, const Lanes& ry, const Lanes& rz, const Lanes& r2) {
    const auto [inv_r, ex, ey, ez, dw] = pair_geometry(kernel, rx, ry, rz, r2);
    const Lanes w = dw * inv_d[j];
    const Lanes vx = vi.x - v[3 * j], vy = vi.y - v[3 * j + 1], vz = vi.z - v[3 * j + 2];
    s.theta += fluid_pair_viscous_power(w, ex * vx + ey * vy + ez * vz, inv_r);
    add_velocity_gradient_term(s.kappa, w, vx, vy, vz, ex, ey, ez);
  });
  const Lanes3 xi = lane_vectors_of(m, x->data());
  for_each_cluster_entry_of(list, list.entries(), x, c, list.boundary_begin(c), list.cluster_end(c),
                            [&](std::size_t k, std::uint32_t j, const Lanes& rx, const Lanes& ry, const Lanes& rz,
                                const Lanes& r2) {
    const auto [inv_r, ex, ey, ez, dw] = pair_geometry(kernel, rx, ry, rz, r2);
    const Lanes w = dw * inv_di;
    const Vec3& shift = list.shift_of_image()[NeighbourList::image_of(list.entries()[k])];
    const NoSlipVelocity no_slip = boundary.velocity<Spheres>(j, shift, vi, xi);
    const Lanes vx = vi.x - no_slip.velocity.x, vy = vi.y - no_slip.velocity.y, vz = vi.z - no_slip.velocity.z;
    const Lanes e_rigid = ex * (vi.x - no_slip.rigid.x()) + ey * (vi.y - no_slip.rigid.y()) +
                          ez * (vi.z - no_slip.rigid.z());
    s.theta += boundary_pair_viscous_power(w, ex * vx + ey * vy + ez * vz, e_rigid, inv_r);
    add_velocity_gradient_term(s.kappa, w, vx, vy, vz, ex, ey, ez);
  });
  return s;
}

template <bool Spheres>
FlowFields flow_fields(const System& system) {
  const Particles& p = system.particles;
  const std::size_t n = p.fluid_count;
  const NeighbourList& list = system.neighbours;
  const BoundaryPartner boundary(system);
  const double theta_coefficient = system.solvent.dissipation_coefficient();
  FlowFields f;
  f.viscous_dissipation.resize(n);
  f.flow_type.resize(n);
  f.extension_rate.resize(n);
  if (system.polymer) f.elastic_dissipation.resize(n);

  Totals t = parallel_accumulate_over<Totals>(list.cluster_count(), [&](std::size_t c, Totals& out) {
    const ClusterFlowSums s = cluster_flow_sums<Spheres>(list, p.position.data(), p.velocity.data()->data(),
                                                         p.inverse_density.data(), system.kernel, boundary, c);
    const std::uint32_t* members = list.cluster_members(c);
    for (std::size_t lane = 0; lane < list.cluster_size(c); ++lane) {
      const std::size_t i = members[lane];
      const double theta = theta_coefficient * s.theta[lane];
      Mat3 kappa;
      kappa << s.kappa[0][lane], s.kappa[1][lane], s.kappa[2][lane], s.kappa[3][lane], s.kappa[4][lane],
          s.kappa[5][lane], s.kappa[6][lane], s.kappa[7][lane], s.kappa[8][lane];
      f.viscous_dissipation[i] = theta;
      f.flow_type[i] = flow_type_parameter(kappa);
      const Mat3 d = 0.5 * (kappa + kappa.transpose());
      f.extension_rate[i] = std::sqrt(0.5 * d.squaredNorm());
      const double inv_di = p.inverse_density[i];
      out.viscous += theta * inv_di;
      if (system.polymer) {
        const double elastic = system.polymer->elastic_dissipation(p.conformation[i]);
        f.elastic_dissipation[i] = elastic;
        out.elastic += elastic * inv_di;
      }
    }
  }, kClusterGrain);
  if (system.domain) t = reduce_in_rank_order(*system.domain, t);  // each rank's own fluid
  const double volume = system.box().volume();
  // The pairs between different bodies' boundary particles dissipate too (they stand in
  // for the fluid a narrow gap has lost).
  f.mean_viscous_dissipation = (t.viscous + body_pair_power(system).viscous_dissipation) / volume;
  f.mean_elastic_dissipation = t.elastic / volume;
  return f;
}

}  // namespace

double flow_type_parameter(const Mat3& k) {
  const Mat3 d = 0.5 * (k + k.transpose()), w = 0.5 * (k - k.transpose());
  const double ld2 = 0.5 * d.squaredNorm(), lw2 = 0.5 * w.squaredNorm();
  return ld2 + lw2 > 0.0 ? (ld2 - lw2) / (ld2 + lw2) : 0.0;
}

FlowFields compute_flow_fields(const System& system) {
  return system.spheres ? flow_fields<true>(system) : flow_fields<false>(system);
}

}  // namespace vesph
