#include "engine/observe/plane_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vesph {

PlaneMap::PlaneMap(const Box& box, double bin, std::vector<std::string> fields)
    : box_(box),
      nx_(std::max<std::size_t>(1, std::lround(box.length.x() / bin))),
      nz_(std::max<std::size_t>(1, std::lround(box.length.z() / bin))),
      names_(std::move(fields)),
      count_(nx_ * nz_, 0.0),
      sum_(names_.size(), std::vector<double>(nx_ * nz_, 0.0)) {}

void PlaneMap::add(const std::vector<Vec3>& x, const std::vector<const std::vector<double>*>& values) {
  const std::size_t n = values.empty() ? 0 : values[0]->size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 w = box_.wrap(x[i]);
    const auto bx = std::min<std::size_t>(nx_ - 1, static_cast<std::size_t>(std::max(0.0, w.x() / box_.length.x() * nx_)));
    const auto bz = std::min<std::size_t>(nz_ - 1, static_cast<std::size_t>(std::max(0.0, w.z() / box_.length.z() * nz_)));
    const std::size_t b = bz * nx_ + bx;
    count_[b] += 1.0;
    for (std::size_t f = 0; f < values.size(); ++f) sum_[f][b] += (*values[f])[i];
  }
  ++samples_;
}

std::vector<double> PlaneMap::mean(std::size_t f) const {
  std::vector<double> m(count_.size());
  for (std::size_t b = 0; b < m.size(); ++b)
    m[b] = count_[b] > 0 ? sum_[f][b] / count_[b] : std::numeric_limits<double>::quiet_NaN();
  return m;
}

void PlaneMap::merge(const PlaneMap& other) {
  if (other.count_.size() != count_.size() || other.sum_.size() != sum_.size())
    throw std::logic_error("PlaneMap::merge: maps of different bins");
  for (std::size_t b = 0; b < count_.size(); ++b) count_[b] += other.count_[b];
  for (std::size_t f = 0; f < sum_.size(); ++f)
    for (std::size_t b = 0; b < sum_[f].size(); ++b) sum_[f][b] += other.sum_[f][b];
}

}  // namespace vesph
