#pragma once
// Verlet neighbour list (full: every fluid particle lists all its partners, fluid
// and wall) built from a cell-linked list, periodic in x, y (and z when the box is
// fully periodic). Each entry packs the partner index with the periodic image it
// was found in, so that positions need not be wrapped between rebuilds and the
// pair loop needs no minimum-image arithmetic. The image is two bits per axis
// (0, 1, 2 for −1, 0, +1 periods) so that a vectorised pair loop unpacks it with
// shifts instead of a table lookup. Each particle lists its fluid partners first
// and its boundary partners after them: the fluid–fluid part of a pass is then one
// branch-free loop.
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

  // Periods crossed along `axis` (−1, 0, +1) by a packed entry.
  [[nodiscard]] static int image_along(std::uint32_t entry, int axis) {
    return static_cast<int>((entry >> (index_bits + 2 * axis)) & 3u) - 1;
  }

  // `positions` must already be wrapped into the box; only [0, fluid_count) get lists.
  void build(const std::vector<Vec3>& positions, std::size_t fluid_count, const Box& box,
             double cutoff, double skin);

  // True once a listed pair may have come closer than the cutoff from outside
  // the skin. Displacements are measured from the affine shear flow
  // u_x = γ̇ (z − z_mid) (γ̇ = 0 outside shear), because pair partners differ in
  // z by less than cutoff + skin, so the flow itself only moves them apart by
  // γ̇ (cutoff + skin) t: a sheared sample does not rebuild at the wall speed.
  [[nodiscard]] bool needs_rebuild(const std::vector<Vec3>& positions, double elapsed) const;
  void set_affine_shear(double shear_rate, double z_mid) { shear_rate_ = shear_rate; z_mid_ = z_mid; }

  [[nodiscard]] std::size_t begin(std::size_t i) const { return offsets_[i]; }
  [[nodiscard]] std::size_t end(std::size_t i) const { return offsets_[i + 1]; }
  // Entries [begin(i), boundary_begin(i)) are fluid partners, [boundary_begin(i), end(i)) boundary ones.
  [[nodiscard]] std::size_t boundary_begin(std::size_t i) const { return boundary_begin_[i]; }
  [[nodiscard]] std::uint32_t partner(std::size_t k) const { return entries_[k] & index_mask; }
  [[nodiscard]] const Vec3& image_shift(std::size_t k) const { return shift_of_image_[entries_[k] >> index_bits]; }
  // x_j's periodic shift by image code (entry >> index_bits): a lookup for scalar loops.
  [[nodiscard]] const std::array<Vec3, 64>& shift_of_image() const { return shift_of_image_; }
  [[nodiscard]] const std::uint32_t* entries() const { return entries_.data(); }
  [[nodiscard]] const Vec3& period() const { return period_; }  // box lengths the images shift by
  [[nodiscard]] std::size_t entry_count() const { return entries_.size(); }
  [[nodiscard]] std::size_t builds() const { return builds_; }
  [[nodiscard]] std::size_t bytes() const;

 private:
  std::vector<std::size_t> offsets_;
  std::vector<std::size_t> boundary_begin_;
  std::vector<std::uint32_t> entries_;
  Vec3 period_ = Vec3::Zero();
  std::array<Vec3, 64> shift_of_image_{};
  std::vector<Vec3> reference_positions_;
  double skin_ = 0.0;
  double reach_ = 0.0;
  double shear_rate_ = 0.0, z_mid_ = 0.0;
  std::size_t builds_ = 0;
};

}  // namespace vesph
