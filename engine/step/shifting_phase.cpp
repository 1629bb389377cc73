#include "engine/step/shifting_phase.hpp"

#include <array>

#include "engine/core/symmetric_eigen.hpp"
#include "engine/step/boundary_partner.hpp"
#include "engine/step/cluster_loop.hpp"
#include "engine/step/entry_source.hpp"
#include "engine/step/momentum_pair_term.hpp"
#include "engine/step/mutual_reactions.hpp"
#include "engine/step/parallel_loops.hpp"

namespace vesph {
namespace {

// c's six independent components (xx, yy, zz, xy, xz, yz) as (row, column).
constexpr std::array<std::array<int, 2>, 6> kSymmetric = {{{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}};

// Runs `cluster(c, reactions)` over every cluster: with mutual pairs a block at a time on one
// thread with its reactions (whose partners are summed as their clusters come), otherwise
// cluster by cluster with none.
template <std::size_t Components, class Cluster>
void over_clusters(const NeighbourList& list, Cluster&& cluster) {
  if (list.mutual_pairs()) {
    parallel_over(list.block_count(), [&](std::size_t b) {
      const std::size_t first = list.block_begin(b), last = list.block_end(b);
      MutualReactions<Components> reactions(first, last);
      for (std::size_t c = first; c < last; ++c) cluster(c, &reactions);
    }, 1);
  } else {
    parallel_over(list.cluster_count(), [&](std::size_t c) { cluster(c, static_cast<MutualReactions<Components>*>(nullptr)); },
                  kClusterGrain);
  }
}

struct ShiftInput {
  QuinticKernel kernel;
  const Vec3* x;
  const double* inv_d;
  double boundary_inv_d2;  // 1/d_L²
};

// Σ_j (1/d_i² + 1/d_j²) W'_ij e_ij + Σ_b (1/d_i² + 1/d_L²) W'_ib e_ib for the members of
// cluster c; a mutual entry adds −(its term) to the partner (e_ji = −e_ij).
template <bool Mutual>
[[gnu::flatten, gnu::noinline]] Lanes3 shift_sums(const NeighbourList& list, std::size_t c, const EntrySource from,
                                                  const ShiftInput& in, MutualReactions<3>* reactions) {
  const std::uint32_t* m = list.cluster_members(c);
  const Lanes inv_di = lanes_of(m, [&](std::uint32_t i) { return in.inv_d[i]; });
  const Lanes inv_di2 = inv_di * inv_di;
  Lanes3 s{Lanes(0.0), Lanes(0.0), Lanes(0.0)};
  auto add = [&](const PairGeometry& g, const Lanes& weight) {
    const Lanes w = g.dw * weight;
    s.x += w * g.ex;
    s.y += w * g.ey;
    s.z += w * g.ez;
    return w;
  };
  const std::size_t mutual_begin = from.mutual_begin(list, c);
  for_each_cluster_entry_of(list, from.entries, in.x, c, list.cluster_begin(c), mutual_begin,
                            [&](std::size_t, std::uint32_t j, const Lanes& rx, const Lanes& ry, const Lanes& rz,
                                const Lanes& r2) {
    add(pair_geometry(in.kernel, rx, ry, rz, r2), inv_di2 + in.inv_d[j] * in.inv_d[j]);
  });
  if constexpr (Mutual) {
    const Lanes members = member_lanes(list.cluster_size(c));
    for_each_cluster_entry_of(list, from.entries, in.x, c, mutual_begin, from.fluid_end(list, c),
                              [&](std::size_t, std::uint32_t j, const Lanes& rx, const Lanes& ry, const Lanes& rz,
                                  const Lanes& r2) {
      const PairGeometry g = pair_geometry(in.kernel, rx, ry, rz, r2);
      const Lanes w = add(g, inv_di2 + in.inv_d[j] * in.inv_d[j]) * members;
      const std::size_t slot = list.lane_slot(j);
      reactions->of(slot, 0) -= w * g.ex;
      reactions->of(slot, 1) -= w * g.ey;
      reactions->of(slot, 2) -= w * g.ez;
    });
  }
  for_each_cluster_entry_of(list, from.entries, in.x, c, list.boundary_begin(c), from.boundary_end(list, c),
                            [&](std::size_t, std::uint32_t, const Lanes& rx, const Lanes& ry, const Lanes& rz,
                                const Lanes& r2) {
    add(pair_geometry(in.kernel, rx, ry, rz, r2), inv_di2 + in.boundary_inv_d2);
  });
  return s;
}

struct CorrectionInput {
  QuinticKernel kernel;
  const Vec3* x;
  const double* inv_d;
  const double* v;   // 3 per particle
  const double* dx;  // δx, 3 per fluid particle
  const Mat3* conf;  // empty without a polymer
};

// Δv_i = κ_i δx_i = Σ_j (W'_ij/d_j)(e_ij·δx_i)(v_j − v_i) + Σ_b (W'_ib/d_i)(e_ib·δx_i)(v_b − v_i) (the
// boundary particle's no-slip velocity) and Δc_i = Σ_j (W'_ij/d_j)(e_ij·δx_i)(c_j − c_i) for the
// members; a mutual entry gives the partner its own side, (W'/d_i)(e_ji·δx_j)(v_i − v_j) and
// the same for c. Sums: Δv (3), then Δc (6) with a polymer.
template <bool Mutual, bool Spheres, bool Polymer>
[[gnu::flatten, gnu::noinline]] std::array<Lanes, Polymer ? 9 : 3> correction_sums(
    const NeighbourList& list, std::size_t c, const EntrySource from, const CorrectionInput& in,
    const BoundaryPartner& boundary, MutualReactions<Polymer ? 9 : 3>* reactions) {
  constexpr std::size_t n = Polymer ? 9 : 3;
  const std::uint32_t* m = list.cluster_members(c);
  const Lanes inv_di = lanes_of(m, [&](std::uint32_t i) { return in.inv_d[i]; });
  const Lanes3 vi = lane_vectors_of(m, in.v);
  const Lanes3 di = lane_vectors_of(m, in.dx);
  std::array<Lanes, 6> ci{};
  if constexpr (Polymer)
    for (int k = 0; k < 6; ++k) ci[k] = lanes_of(m, [&](std::uint32_t i) { return in.conf[i](kSymmetric[k][0], kSymmetric[k][1]); });
  std::array<Lanes, n> s;
  for (Lanes& l : s) l = 0.0;
  // The members' side of a fluid pair; returns nothing, adds a(v_j − v_i), a(c_j − c_i).
  auto own = [&](std::uint32_t j, const PairGeometry& g) {
    const Lanes a = g.dw * direction_dot(g.ex, g.ey, g.ez, di.x, di.y, di.z) * in.inv_d[j];
    s[0] += a * (in.v[3 * j] - vi.x);
    s[1] += a * (in.v[3 * j + 1] - vi.y);
    s[2] += a * (in.v[3 * j + 2] - vi.z);
    if constexpr (Polymer)
      for (int k = 0; k < 6; ++k) s[3 + k] += a * (in.conf[j](kSymmetric[k][0], kSymmetric[k][1]) - ci[k]);
  };
  const std::size_t mutual_begin = from.mutual_begin(list, c);
  for_each_cluster_entry_of(list, from.entries, in.x, c, list.cluster_begin(c), mutual_begin,
                            [&](std::size_t, std::uint32_t j, const Lanes& rx, const Lanes& ry, const Lanes& rz,
                                const Lanes& r2) { own(j, pair_geometry(in.kernel, rx, ry, rz, r2)); });
  if constexpr (Mutual) {
    const Lanes members = member_lanes(list.cluster_size(c));
    const Lanes inv_di_members = inv_di * members;
    for_each_cluster_entry_of(list, from.entries, in.x, c, mutual_begin, from.fluid_end(list, c),
                              [&](std::size_t, std::uint32_t j, const Lanes& rx, const Lanes& ry, const Lanes& rz,
                                  const Lanes& r2) {
      const PairGeometry g = pair_geometry(in.kernel, rx, ry, rz, r2);
      own(j, g);
      // e_ji = −e_ij: the partner's a_j = −W'(e_ij·δx_j)/d_i.
      const Lanes a = -g.dw * (g.ex * in.dx[3 * j] + g.ey * in.dx[3 * j + 1] + g.ez * in.dx[3 * j + 2]) * inv_di_members;
      const std::size_t slot = list.lane_slot(j);
      reactions->of(slot, 0) += a * (vi.x - in.v[3 * j]);
      reactions->of(slot, 1) += a * (vi.y - in.v[3 * j + 1]);
      reactions->of(slot, 2) += a * (vi.z - in.v[3 * j + 2]);
      if constexpr (Polymer)
        for (int k = 0; k < 6; ++k)
          reactions->of(slot, 3 + k) += a * (ci[k] - in.conf[j](kSymmetric[k][0], kSymmetric[k][1]));
    });
  }
  const Lanes3 xi = lane_vectors_of(m, in.x->data());
  for_each_cluster_entry_of(list, from.entries, in.x, c, list.boundary_begin(c), from.boundary_end(list, c),
                            [&](std::size_t k, std::uint32_t j, const Lanes& rx, const Lanes& ry, const Lanes& rz,
                                const Lanes& r2) {
    const PairGeometry g = pair_geometry(in.kernel, rx, ry, rz, r2);
    const Vec3& image = list.shift_of_image()[NeighbourList::image_of(from.entries[k])];
    const NoSlipVelocity no_slip = boundary.velocity<Spheres>(j, image, vi, xi);
    const Lanes a = g.dw * direction_dot(g.ex, g.ey, g.ez, di.x, di.y, di.z) * inv_di;
    s[0] += a * (no_slip.velocity.x - vi.x);
    s[1] += a * (no_slip.velocity.y - vi.y);
    s[2] += a * (no_slip.velocity.z - vi.z);
  });
  return s;
}

template <bool Spheres, bool Polymer>
void corrections(const System& system, const EntrySource from, ParticleShift& out) {
  constexpr std::size_t n = Polymer ? 9 : 3;
  const Particles& p = system.particles;
  const NeighbourList& list = system.neighbours;
  const CorrectionInput in{system.kernel, p.position.data(), p.inverse_density.data(), p.velocity.data()->data(),
                           out.displacement.data()->data(), p.conformation.data()};
  const BoundaryPartner boundary(system);
  over_clusters<n>(list, [&](std::size_t c, MutualReactions<n>* reactions) {
    const std::array<Lanes, n> s =
        reactions ? correction_sums<true, Spheres, Polymer>(list, c, from, in, boundary, reactions)
                  : correction_sums<false, Spheres, Polymer>(list, c, from, in, boundary, reactions);
    const std::uint32_t* m = list.cluster_members(c);
    for (std::size_t lane = 0; lane < list.cluster_size(c); ++lane) {
      const std::uint32_t i = m[lane];
      std::array<double, n> t;
      for (std::size_t q = 0; q < n; ++q) t[q] = s[q][lane] + (reactions ? reactions->sum(list.lane_slot(i), q) : 0.0);
      out.velocity_change[i] = Vec3(t[0], t[1], t[2]);
      if constexpr (Polymer) {
        Mat3& dc = out.conformation_change[i];
        for (int q = 0; q < 6; ++q) dc(kSymmetric[q][0], kSymmetric[q][1]) = dc(kSymmetric[q][1], kSymmetric[q][0]) = t[3 + q];
      }
    }
  });
}

}  // namespace

ParticleShift particle_shift(const System& system, double dt) {
  const Particles& p = system.particles;
  const NeighbourList& list = system.neighbours;
  const ParticleShifting& shifting = *system.shifting;
  // At the step's positions, where the density pass ran at the end of the last step.
  const EntrySource from = entries_at(list, system.pruned, system.time);
  ParticleShift out;
  // Ghost slots too, left at zero: their owners shift them (SlabDomain::exchange_ghost_values
  // brings their δx where a pass reads a partner's).
  out.displacement.assign(p.fluid_slots(), Vec3::Zero());
  const double scale = shifting.displacement_factor(dt, system.equation_of_state.particle_mass);
  const ShiftInput in{system.kernel, p.position.data(), p.inverse_density.data(), shifting.boundary_inverse_density2};
  over_clusters<3>(list, [&](std::size_t c, MutualReactions<3>* reactions) {
    const Lanes3 s = reactions ? shift_sums<true>(list, c, from, in, reactions) : shift_sums<false>(list, c, from, in, reactions);
    const std::uint32_t* m = list.cluster_members(c);
    for (std::size_t lane = 0; lane < list.cluster_size(c); ++lane) {
      const std::uint32_t i = m[lane];
      Vec3 sum(s.x[lane], s.y[lane], s.z[lane]);
      if (reactions) {
        const std::size_t slot = list.lane_slot(i);
        sum += Vec3(reactions->sum(slot, 0), reactions->sum(slot, 1), reactions->sum(slot, 2));
      }
      out.displacement[i] = scale * sum;
    }
  });
  if (!shifting.advects) return out;
  out.velocity_change.assign(p.fluid_count, Vec3::Zero());
  const bool polymer = p.has_polymer();
  if (polymer) out.conformation_change.assign(p.fluid_count, Mat3::Zero());
  if (system.spheres) polymer ? corrections<true, true>(system, from, out) : corrections<true, false>(system, from, out);
  else polymer ? corrections<false, true>(system, from, out) : corrections<false, false>(system, from, out);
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
