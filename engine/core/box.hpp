#pragma once
// Periodic simulation box: x and y are always periodic; z is periodic only in
// wall-free scenes. Walls, when present, are the planes z = 0 and z = L_z.
#include <Eigen/Core>
#include <cmath>

namespace vesph {

inline constexpr double kDimensions = 3.0;  // D, the dimension of space in (2.1)

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Box {
  Vec3 length = Vec3::Ones();
  bool periodic_z = false;

  [[nodiscard]] double volume() const { return length.prod(); }

  // Wraps a position into [0, L) along every periodic direction. Idempotent:
  // a coordinate just below 0 would round to exactly L, which is mapped to 0,
  // so wrapping a wrapped position changes no bit (checkpoints rely on it).
  [[nodiscard]] Vec3 wrap(Vec3 x) const {
    for (int d = 0; d < 3; ++d) {
      if (d == 2 && !periodic_z) continue;
      x[d] -= length[d] * std::floor(x[d] / length[d]);
      if (x[d] >= length[d]) x[d] -= length[d];
    }
    return x;
  }

  // Minimum-image separation a − b.
  [[nodiscard]] Vec3 separation(const Vec3& a, const Vec3& b) const {
    Vec3 r = a - b;
    for (int d = 0; d < 3; ++d) {
      if (d == 2 && !periodic_z) continue;
      r[d] -= length[d] * std::round(r[d] / length[d]);
    }
    return r;
  }
};

}  // namespace vesph
