#pragma once
// Time-averaged maps projected on the shearing (x–z) plane: fluid particles are
// binned by (x, z) on the lattice spacing and averaged over y and over samples.
#include <concepts>
#include <string>
#include <type_traits>
#include <vector>

#include "engine/core/box.hpp"

namespace vesph {

class PlaneMap {
 public:
  PlaneMap() = default;
  PlaneMap(const Box& box, double bin, std::vector<std::string> fields);

  // values[f][i] is field f at fluid particle i.
  void add(const std::vector<Vec3>& positions, const std::vector<const std::vector<double>*>& values);

  [[nodiscard]] std::size_t nx() const { return nx_; }
  [[nodiscard]] std::size_t nz() const { return nz_; }
  [[nodiscard]] const std::vector<std::string>& fields() const { return names_; }
  // Mean of field f per bin, row-major [z][x]; NaN where no particle fell.
  [[nodiscard]] std::vector<double> mean(std::size_t f) const;
  [[nodiscard]] std::size_t samples() const { return samples_; }
  [[nodiscard]] const Box& box() const { return box_; }

  // Adds another map's bins of the same scene (another rank's share of the same samples).
  void merge(const PlaneMap& other);

  // The sums a checkpoint carries (io/binary_stream.hpp's archives); the bins are the scene's.
  template <class Archive, class Self>
    requires std::same_as<std::remove_const_t<Self>, PlaneMap>
  friend void checkpoint_fields(Archive& a, Self& m) {
    a(m.samples_)(m.count_);
    for (auto& sum : m.sum_) a(sum);
  }

 private:
  Box box_;
  std::size_t nx_ = 0, nz_ = 0, samples_ = 0;
  std::vector<std::string> names_;
  std::vector<double> count_;
  std::vector<std::vector<double>> sum_;
};

}  // namespace vesph
