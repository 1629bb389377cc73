#pragma once
// Fixed-bin histogram normalised to a probability density; values outside the
// range are counted apart so the density over the range stays honest.
#include <cmath>
#include <concepts>
#include <cstdint>
#include <type_traits>
#include <stdexcept>
#include <vector>

namespace vesph {

class Histogram {
 public:
  Histogram() = default;
  Histogram(double lo, double hi, std::size_t bins) : lo_(lo), hi_(hi), counts_(bins, 0) {}

  void add(double x) {
    if (!(x >= lo_)) { ++below_; return; }
    if (!(x < hi_)) { ++above_; return; }
    const auto b = static_cast<std::size_t>((x - lo_) / (hi_ - lo_) * counts_.size());
    ++counts_[b < counts_.size() ? b : counts_.size() - 1];
  }
  [[nodiscard]] std::vector<double> edges() const {
    std::vector<double> e(counts_.size() + 1);
    for (std::size_t k = 0; k < e.size(); ++k) e[k] = lo_ + (hi_ - lo_) * k / counts_.size();
    return e;
  }
  // Density over all samples (including those outside the range), so ∫ over the range ≤ 1.
  [[nodiscard]] std::vector<double> density() const {
    const double total = static_cast<double>(samples());
    const double width = (hi_ - lo_) / counts_.size();
    std::vector<double> d(counts_.size(), 0.0);
    if (total > 0)
      for (std::size_t k = 0; k < d.size(); ++k) d[k] = counts_[k] / (total * width);
    return d;
  }
  [[nodiscard]] std::uint64_t samples() const {
    std::uint64_t n = below_ + above_;
    for (auto c : counts_) n += c;
    return n;
  }
  [[nodiscard]] std::uint64_t below() const { return below_; }
  [[nodiscard]] const std::vector<std::uint64_t>& counts() const { return counts_; }
  [[nodiscard]] std::uint64_t above() const { return above_; }

  // Adds another histogram's counts over the same bins (another rank's share).
  void merge(const Histogram& other) {
    if (other.counts_.size() != counts_.size()) throw std::logic_error("Histogram::merge: different bins");
    for (std::size_t k = 0; k < counts_.size(); ++k) counts_[k] += other.counts_[k];
    below_ += other.below_;
    above_ += other.above_;
  }

  // The counts a checkpoint carries (io/binary_stream.hpp's archives); the bins are the scene's.
  template <class Archive, class Self>
    requires std::same_as<std::remove_const_t<Self>, Histogram>
  friend void checkpoint_fields(Archive& a, Self& h) {
    a(h.counts_)(h.below_)(h.above_);
  }

 private:
  double lo_ = 0.0, hi_ = 1.0;
  std::vector<std::uint64_t> counts_;
  std::uint64_t below_ = 0, above_ = 0;
};

}  // namespace vesph
