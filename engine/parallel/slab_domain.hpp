#pragma once
// One run over several ranks: the box cut into slabs along y (the vorticity direction:
// the walls move along x, so their particles never change slab, and the fluid crosses a
// y face only by its fluctuations). Each rank integrates the fluid particles of its
// slab. The fluid of the neighbouring slabs within the neighbour list's reach (cutoff +
// skin) is copied after them as ghosts (Particles::ghost_fluid_count): the cluster lists
// are full lists, so a rank only reads its ghosts and no force travels back. Between
// list rebuilds the ghosts' slots stay fixed; two exchanges per step refresh them, their
// positions and velocities before the density pass and 1/d with P/d² or Π/d² before the
// force pass. At a rebuild the fluid that left a slab moves to its owner and the ghosts
// are chosen again.
//
// The boundary particles (walls, sphere shells) and the spheres' rigid state are held
// whole by every rank and moved identically by each: the fluid's forces and torques on
// them are summed over the ranks' own fluid and reduced (sum), after which lubrication,
// repulsion and the rigid update run alike everywhere (LAMMPS's fix rigid does the same).
// Reductions add the ranks' shares in rank order, so every rank holds the same bits and
// a fixed rank count repeats its run bit for bit; different rank counts add the same
// terms in a different order and agree to round-off.
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "engine/core/box.hpp"
#include "engine/parallel/agreed_error.hpp"
#include "engine/parallel/rank_transport.hpp"
#include "engine/solids/wall_forces.hpp"
#include "engine/particles/particles.hpp"

namespace vesph {

struct RigidSpheres;
class InstabilityError;

class SlabDomain {
 public:
  // Refuses (AgreedError, naming the numbers: every rank refuses alike) slabs thinner than
  // `reach`: a slab's ghosts must come from its two neighbours only.
  SlabDomain(std::shared_ptr<RankTransport> transport, const Box& box, double reach);

  // The most slabs a box can be cut into along y for this reach (at least 1), and the
  // refusal of more (as the constructor's).
  [[nodiscard]] static int most_ranks(const Box& box, double reach);
  static void check_ranks(const Box& box, double reach, int ranks);

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int ranks() const { return ranks_; }
  [[nodiscard]] double slab_width() const { return width_; }
  // The rank whose slab holds the wrapped height y.
  [[nodiscard]] int owner_of(double y) const;

  // Keeps this rank's fluid only, of a Particles built whole from the scene (which also
  // tells the domain which per-particle arrays the scene carries).
  void keep_own_fluid(Particles& p);
  // At a list rebuild, positions wrapped: drops the ghosts, sends the fluid that left the
  // slab to its owner (every per-particle array) and appends what arrived, peer by peer in
  // the sender's slot order (the renumbering that follows puts it in spatial order).
  // Throws on every rank (AgreedError) when a particle skipped a slab or is not finite.
  void migrate(Particles& p);
  // After migrate and the renumbering: ghosts of the neighbours' fluid within reach of
  // this slab, with their positions and velocities.
  void make_ghosts(Particles& p);
  // The ghosts' positions and velocities (before the density pass).
  void exchange_kinematics(Particles& p);
  // The ghosts' 1/d and P/d² (Newtonian) or Π/d² (Oldroyd-B), after the density pass.
  void exchange_pair_fields(Particles& p);
  // What the observers' pair sums read of a ghost at a sample, after the step's last
  // half kick: velocity, number density and, for Oldroyd-B, c. The transport form's shift
  // reads the same at the start of each step (engine/step/shifting_phase.hpp).
  void exchange_sample_fields(Particles& p);
  // The ghosts' slots of a per-fluid-slot array (size Particles::fluid_slots()) from their
  // owners: the shift's δx, which the energy budget's density change reads of a partner.
  void exchange_ghost_values(std::vector<Vec3>& values);

  // Sums `values` element by element over the ranks, in rank order; every rank gets the result.
  void sum(std::span<double> values);
  // Throws everywhere (AgreedError) when any rank's `error` is not empty, naming the rank.
  void throw_if_any(const std::string& error);
  void throw_if_any(const RankFailure& failure);
  // Runs work() on rank 0 alone (what writes the files); what it throws is thrown on every
  // rank, an AgreedError of its kind (agreed_error.hpp).
  void on_rank_zero(const std::function<void()>& work);
  // True on every rank when `flag` is true on any.
  [[nodiscard]] bool any(bool flag);

  // Every rank's fluid (all per-particle arrays, ghosts left out) in one Particles on every
  // rank, boundary positions as this rank holds them: in stable-id order (outputs, tests),
  // or rank by rank in each rank's slot order (checkpoints: resumed on as many ranks, each
  // takes its particles back in the order it had them).
  // To rank 0 alone, the others get an empty Particles (what only rank 0 writes: a whole
  // copy on every rank would multiply the memory of a node's ranks).
  enum class GatherOrder { stable_id, rank_then_slot };
  enum class GatherTo { every_rank, rank_zero };
  [[nodiscard]] Particles gather_fluid(const Particles& p, GatherOrder order = GatherOrder::stable_id,
                                       GatherTo to = GatherTo::every_rank);
  // Every rank's bytes, in rank order (on rank 0 alone with GatherTo::rank_zero).
  [[nodiscard]] std::vector<RankTransport::Buffer> all_gather(const RankTransport::Buffer& mine);
  [[nodiscard]] std::vector<RankTransport::Buffer> gather(const RankTransport::Buffer& mine, GatherTo to);
  // Each rank's `own` (one value per own fluid slot) concatenated in rank order.
  [[nodiscard]] std::vector<Vec3> gather_own(const std::vector<Vec3>& own, GatherTo to = GatherTo::every_rank);
  // Replaces p's fluid by the fluid of `whole` (the whole scene, as a checkpoint holds it)
  // whose position at the list's last build, reference[i], lies in this slab, in whole's
  // order, with every array and the boundary positions. Returns the positions the list was
  // built from, of p's slots (the own fluid's reference, then the boundary's).
  [[nodiscard]] std::vector<Vec3> adopt_own_fluid(Particles& p, const Particles& whole,
                                                  const std::vector<Vec3>& reference);

  // Bytes this rank has sent to its peers (ghosts and migrating fluid), since it was made.
  [[nodiscard]] std::size_t bytes_sent() const { return bytes_sent_; }
  // Wall-clock seconds this rank has spent in its transport's calls (waiting for the
  // others included), since it was made.
  [[nodiscard]] double communication_seconds() const { return communication_seconds_; }

 private:
  std::shared_ptr<RankTransport> transport_;
  int rank_ = 0, ranks_ = 1;
  double length_ = 0.0, width_ = 0.0, reach_ = 0.0;
  std::vector<int> peers_;                          // the neighbouring slabs' ranks, ascending, each once
  std::vector<std::vector<std::uint32_t>> send_;    // per peer: the own slots it holds ghosts of
  std::vector<std::size_t> ghost_begin_, ghost_count_;  // per peer: where its ghosts lie here
  std::vector<bool> carried_;  // per array of for_each_fluid_array: whether the scene has it
  bool polymer_ = false;
  std::size_t bytes_sent_ = 0;
  double communication_seconds_ = 0.0;

  [[nodiscard]] double gap_to_slab(double y, int q) const;
  [[nodiscard]] std::vector<RankTransport::Buffer> exchange(const std::vector<RankTransport::Buffer>& out);

  // Sends pack(slot, buffer) of each peer's ghost slots and hands the bytes of each ghost
  // to unpack(ghost slot, bytes); bytes_each is what pack appends per particle.
  template <class Pack, class Unpack>
  void refresh_ghosts(std::size_t bytes_each, Pack&& pack, Unpack&& unpack);
};

// Every rank's `mine` folded with += in rank order (rank 0's first), the same bits on every
// rank; one rank gets its own back. T is a plain aggregate of numbers (Eigen's fixed
// sizes among them), as the observers' partial sums are.
template <class T>
[[nodiscard]] T reduce_in_rank_order(SlabDomain& domain, const T& mine) {
  RankTransport::Buffer bytes(sizeof(T));
  std::memcpy(static_cast<void*>(bytes.data()), static_cast<const void*>(&mine), sizeof(T));
  const std::vector<RankTransport::Buffer> all = domain.all_gather(bytes);
  T out = mine;
  for (std::size_t r = 0; r < all.size(); ++r) {
    T share = mine;
    std::memcpy(static_cast<void*>(&share), all[r].data(), sizeof(T));
    if (r == 0) out = share;
    else out += share;
  }
  return out;
}

// The fluid's reactions on the walls and on each sphere (its force and torque), each rank's
// over its own fluid, summed over the ranks in one reduction.
void sum_fluid_reactions(SlabDomain& domain, WallForces& walls, RigidSpheres* spheres);

// Collective, once after each step, in one all-gather: when any rank met an instability
// (`local`, null where none), every rank throws it, the lowest such rank's, naming its
// quantity, particle and step; else returns the largest stop signal any rank saw (0: none),
// so that every rank stops at the same step.
int agree_after_step(SlabDomain& domain, const InstabilityError* local, int signal = 0);

}  // namespace vesph
