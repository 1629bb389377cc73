#include "engine/solids/repulsion.hpp"

#include <algorithm>
#include <cmath>

namespace vesph {
namespace {
double bare(double tau_s) { return std::exp(-tau_s) / -std::expm1(-tau_s); }  // e^{−x}/(1 − e^{−x})
}  // namespace

Repulsion::Repulsion(const RepulsionSpec& spec, double radius, double floor_gap)
    : strength_(spec.magnitude),
      tau_(1.0 / (spec.range * radius)),
      floor_gap_(floor_gap),
      shift_(bare(5.0)) {}

double Repulsion::magnitude(double gap) const {
  if (gap >= reach()) return 0.0;
  const double s = std::max(gap, floor_gap_);
  return strength_ * tau_ * (bare(tau_ * s) - shift_);
}

double Repulsion::stiffness(double gap) const {
  if (gap >= reach() || gap < floor_gap_) return 0.0;
  const double b = bare(tau_ * gap);  // d/dx [1/(eˣ − 1)] = −b(1 + b)
  return strength_ * tau_ * tau_ * b * (1.0 + b);
}

WallForces Repulsion::apply(const std::vector<SpherePair>& pairs, const std::vector<Vec3>& centres,
                            double radius, bool walls, double wall_top, std::vector<Vec3>& force) const {
  for (const SpherePair& pair : pairs) {
    const Vec3 f = magnitude(pair.gap) * pair.normal;
    force[pair.first] += f;
    force[pair.second] -= f;
  }
  WallForces on_spheres;
  if (!walls) return on_spheres;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const double bottom = magnitude(centres[k].z() - radius);
    const double top = magnitude(wall_top - centres[k].z() - radius);
    force[k].z() += bottom - top;
    on_spheres.bottom.z() += bottom;
    on_spheres.top.z() -= top;
  }
  return on_spheres;
}

}  // namespace vesph
