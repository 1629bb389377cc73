#pragma once
// Verlet neighbour lists built from cell-linked lists, periodic in x, y (and z when
// the box is fully periodic), as cluster-pair lists: the fluid particles are grouped
// into clusters of `cluster_width` spatially close particles (columns in x–y sorted by
// z, the clusters numbered along a Morton curve; the step stores the fluid in that
// order, spatial_order), and each cluster lists every fluid particle within the reach
// of its bounding box, its own members included, then the boundary particles (walls,
// sphere shells) within that reach, sorted by index (so by wall and by sphere). A pair
// pass evaluates one listed partner against all of a cluster's members at once with
// contiguous vector arithmetic: the partner's data is read once per cluster instead of
// gathered once per particle.
// Each entry packs the partner index with the periodic image it was found in, so that
// positions need not be wrapped between rebuilds and no pair loop does minimum-image
// arithmetic. The image is two bits per axis (0, 1, 2 for −1, 0, +1 periods).
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "engine/core/box.hpp"

namespace vesph {

class NeighbourList {
 public:
  static constexpr int image_bits = 6;  // two bits per axis
  static constexpr int index_bits = 32 - image_bits;
  static constexpr std::uint32_t index_mask = (1u << index_bits) - 1u;
  static constexpr std::uint32_t unshifted_image = 1u | 1u << 2 | 1u << 4;  // no period crossed
  static constexpr std::size_t cluster_width = 8;  // one AVX-512 register of doubles

  // Periods crossed along `axis` (−1, 0, +1) by a packed entry.
  [[nodiscard]] static int image_along(std::uint32_t entry, int axis) {
    return static_cast<int>((entry >> (index_bits + 2 * axis)) & 3u) - 1;
  }
  [[nodiscard]] static std::uint32_t index_of(std::uint32_t entry) { return entry & index_mask; }
  [[nodiscard]] static std::uint32_t image_of(std::uint32_t entry) { return entry >> index_bits; }

  // Which slots hold fluid: clusters are formed of [0, owned); [owned, owned + ghosts) are
  // fluid partners only (a decomposed run's copies of other ranks' fluid), listed like the
  // rest; the slots after them are boundary particles. The owned fluid fills a slab
  // `slab_width` thick in y (0: the whole box), which sets the clusters' spacing.
  struct FluidSlots {
    std::size_t owned = 0, ghosts = 0;
    double slab_width = 0.0;
  };

  // `positions` must already be wrapped into the box; [0, fluid_count) are fluid
  // particles, the rest boundary particles. Throws if the reach exceeds a period.
  void build(const std::vector<Vec3>& positions, std::size_t fluid_count, const Box& box,
             double cutoff, double skin) {
    build(positions, FluidSlots{fluid_count, 0, 0.0}, box, cutoff, skin);
  }
  void build(const std::vector<Vec3>& positions, const FluidSlots& fluid, const Box& box, double cutoff, double skin);

  // The fluid particles [0, fluid_count) cluster by cluster in the order build() numbers
  // the clusters: order[new slot] = current slot. Stored in this order, each cluster's
  // members are consecutive and nearby clusters are near in memory; it is a function of
  // the positions only, so particles already in it get the identity.
  [[nodiscard]] static std::vector<std::uint32_t> spatial_order(const std::vector<Vec3>& positions,
                                                                std::size_t fluid_count, const Box& box,
                                                                double slab_width = 0.0);

  // Mutual pairs (the passes write a pair's share to both sides):
  // the clusters are taken in blocks of block_clusters() consecutive clusters, and each
  // cluster's fluid entries are listed in three groups, each in the search's order:
  //   one-sided  [cluster_begin, mutual_begin): the cluster's own members (every image),
  //              owned fluid of another block, and ghosts; a pass adds their terms to the
  //              members alone, as every entry without mutual pairs;
  //   mutual     [mutual_begin, mirrored_begin): owned fluid of a later cluster of the same
  //              block; a pass adds each term to the member and its reaction to the partner;
  //   mirrored   [mirrored_begin, boundary_begin): owned fluid of an earlier cluster of the
  //              block, whose mutual entries hold the same pairs; the passes skip them.
  // A pair within the cutoff is then evaluated once if both lie in one block (about
  // half of a cluster's listed pairs in blocks of 256 clusters), and from each side as before
  // otherwise. A block's reactions stay in the block, so a pass runs each block's clusters
  // in order on one thread, and its sums do not depend on the thread count. Off (the
  // default): every fluid entry is one-sided, in the search's order.
  // For the next build (refused: a largest block of 0 clusters).
  void set_mutual_pairs(bool on, std::size_t largest_block = 256);
  // Whether the list as built has them (what the passes follow).
  [[nodiscard]] bool mutual_pairs() const { return built_mutual_; }
  // `largest` clusters, fewer where that would leave fewer than 16 blocks to share among
  // threads, but at least 8. A function of the cluster count alone, so that the bits are
  // the same for any thread count.
  [[nodiscard]] static std::size_t block_clusters_for(std::size_t clusters, std::size_t largest) {
    return std::clamp<std::size_t>(clusters / 16, std::min<std::size_t>(8, largest), largest);
  }
  [[nodiscard]] std::size_t block_clusters() const { return block_clusters_; }
  [[nodiscard]] std::size_t block_count() const { return (cluster_count() + block_clusters_ - 1) / block_clusters_; }
  [[nodiscard]] std::size_t block_begin(std::size_t b) const { return b * block_clusters_; }
  [[nodiscard]] std::size_t block_end(std::size_t b) const {
    return std::min(cluster_count(), (b + 1) * block_clusters_);
  }
  [[nodiscard]] std::size_t mutual_begin(std::size_t c) const { return mutual_begin_[c]; }
  [[nodiscard]] std::size_t mirrored_begin(std::size_t c) const { return mirrored_begin_[c]; }

  // True once a listed pair may have come closer than the cutoff from outside
  // the skin. Displacements are measured from the affine shear flow
  // u_x = γ̇ (z − z_mid) (γ̇ = 0 outside shear): the flow moves a pair along x only, so a
  // pair farther apart in z than the reach stays beyond it, and one nearer in z is moved
  // by at most γ̇ (cutoff + skin) t, which the budget discounts: a sheared sample does
  // not rebuild at the wall speed.
  [[nodiscard]] bool needs_rebuild(const std::vector<Vec3>& positions, double elapsed) const;
  // The same test against other reference positions, taken `elapsed` ago, and another
  // margin than the skin: true once a pair may have come closer by more than `margin`.
  [[nodiscard]] bool moved_beyond(const std::vector<Vec3>& positions, const std::vector<Vec3>& reference,
                                  double margin, double elapsed) const;
  void set_affine_shear(double shear_rate, double z_mid) { shear_rate_ = shear_rate; z_mid_ = z_mid; }
  // The positions the list was built from (what a checkpoint keeps, so that a resumed run
  // rebuilds exactly this list and continues bit for bit).
  [[nodiscard]] const std::vector<Vec3>& reference_positions() const { return reference_positions_; }

  // Cluster c has cluster_size(c) ≤ cluster_width fluid particles as members; its
  // member array always holds cluster_width indices, the unused lanes repeating the
  // last member (a pass computes them and discards the result).
  [[nodiscard]] std::size_t cluster_count() const { return cluster_size_.size(); }
  [[nodiscard]] std::size_t cluster_size(std::size_t c) const { return cluster_size_[c]; }
  [[nodiscard]] const std::uint32_t* cluster_members(std::size_t c) const { return &members_[c * cluster_width]; }
  [[nodiscard]] std::size_t cluster_of(std::size_t i) const { return cluster_of_[i]; }
  // cluster_of(i)·cluster_width + i's lane: where a pass keeps i's lanes of mutual reactions.
  [[nodiscard]] std::size_t lane_slot(std::size_t i) const { return lane_slot_[i]; }
  // Entries [cluster_begin(c), boundary_begin(c)): fluid partners within the reach of
  // the cluster's bounding box, each member itself (unshifted) among them;
  // [boundary_begin(c), cluster_end(c)): boundary partners within that reach, by index.
  [[nodiscard]] std::size_t cluster_begin(std::size_t c) const { return cluster_offsets_[c]; }
  [[nodiscard]] std::size_t boundary_begin(std::size_t c) const { return boundary_begin_[c]; }
  [[nodiscard]] std::size_t cluster_end(std::size_t c) const { return cluster_offsets_[c + 1]; }

  [[nodiscard]] std::uint32_t partner(std::size_t k) const { return index_of(entries_[k]); }
  // x_j's periodic shift by image code (entry >> index_bits).
  [[nodiscard]] const std::array<Vec3, 64>& shift_of_image() const { return shift_of_image_; }
  [[nodiscard]] const std::uint32_t* entries() const { return entries_.data(); }
  [[nodiscard]] const Vec3& period() const { return period_; }  // box lengths the images shift by
  [[nodiscard]] std::size_t entry_count() const { return entries_.size(); }
  // Pair evaluations per pass: every cluster entry against cluster_width lanes.
  [[nodiscard]] std::size_t pair_evaluations() const { return cluster_offsets_.back() * cluster_width; }
  [[nodiscard]] std::size_t builds() const { return builds_; }
  [[nodiscard]] std::size_t bytes() const;

 private:
  struct ClusterLayout {
    std::vector<std::uint32_t> members;  // cluster_width per cluster, unused lanes repeating the last member
    std::vector<std::uint8_t> size;
  };
  [[nodiscard]] static ClusterLayout layout_clusters(const std::vector<Vec3>& positions, std::size_t fluid_count,
                                                     const Box& box, double slab_width);
  void form_clusters(const std::vector<Vec3>& positions, std::size_t fluid_count, const Box& box, double slab_width);

  std::vector<std::uint32_t> members_;       // cluster_width per cluster
  std::vector<std::uint8_t> cluster_size_;
  std::vector<std::uint32_t> cluster_of_;    // per fluid particle
  std::vector<std::uint32_t> lane_slot_;     // per fluid particle
  std::vector<std::size_t> cluster_offsets_{0};  // into entries_, per cluster
  std::vector<std::size_t> boundary_begin_;      // into entries_, per cluster
  std::vector<std::size_t> mutual_begin_, mirrored_begin_;  // into entries_, per cluster
  std::vector<std::uint32_t> entries_;
  Vec3 period_ = Vec3::Zero();
  std::array<Vec3, 64> shift_of_image_{};
  std::vector<Vec3> reference_positions_;
  double skin_ = 0.0;
  double reach_ = 0.0;
  double shear_rate_ = 0.0, z_mid_ = 0.0;
  std::size_t builds_ = 0;
  bool mutual_ = false, built_mutual_ = false;
  std::size_t largest_block_ = 256, block_clusters_ = 1;
};

}  // namespace vesph
