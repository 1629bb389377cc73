#pragma once
// Verlet neighbour list (full: every fluid particle lists all its partners, fluid
// and wall) built from a cell-linked list, periodic in x, y (and z when the box is
// fully periodic). Each entry packs the partner index with the periodic image it
// was found in, so that positions need not be wrapped between rebuilds and the
// pair loop needs no minimum-image arithmetic.
#include <array>
#include <cstdint>
#include <vector>

#include "engine/core/box.hpp"

namespace vesph {

class NeighbourList {
 public:
  static constexpr int image_bits = 5;  // 27 periodic images
  static constexpr int index_bits = 32 - image_bits;
  static constexpr std::uint32_t index_mask = (1u << index_bits) - 1u;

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
  [[nodiscard]] std::uint32_t partner(std::size_t k) const { return entries_[k] & index_mask; }
  [[nodiscard]] const Vec3& image_shift(std::size_t k) const { return shifts_[entries_[k] >> index_bits]; }
  [[nodiscard]] std::size_t entry_count() const { return entries_.size(); }
  [[nodiscard]] std::size_t builds() const { return builds_; }
  [[nodiscard]] std::size_t bytes() const;

 private:
  std::vector<std::size_t> offsets_;
  std::vector<std::uint32_t> entries_;
  std::array<Vec3, 27> shifts_{};
  std::vector<Vec3> reference_positions_;
  double skin_ = 0.0;
  double reach_ = 0.0;
  double shear_rate_ = 0.0, z_mid_ = 0.0;
  std::size_t builds_ = 0;
};

}  // namespace vesph
