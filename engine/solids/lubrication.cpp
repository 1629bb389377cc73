#include "engine/solids/lubrication.hpp"

#include <algorithm>
#include <cmath>

namespace vesph {

Lubrication::Lubrication(const LubricationSpec& spec, double radius, double viscosity)
    : radius_(radius),
      viscosity_(viscosity),
      normal_cutoff_(spec.normal_cutoff * radius),
      tangential_cutoff_(spec.tangential_cutoff * radius),
      min_gap_(spec.min_gap * radius),
      tolerance_(spec.sweep_tolerance) {}

double Lubrication::normal(double gap) const {
  if (gap >= normal_cutoff_) return 0.0;
  const double s = std::max(gap, min_gap_);
  const double a = radius_;
  return -6.0 * M_PI * viscosity_ *
         (0.25 * a * a * (1.0 / s - 1.0 / normal_cutoff_) + 0.225 * a * std::log(normal_cutoff_ / s));
}

double Lubrication::tangential(double gap) const {
  if (gap >= tangential_cutoff_) return 0.0;
  const double s = std::max(gap, min_gap_);
  return -M_PI * viscosity_ * radius_ * std::log(tangential_cutoff_ / s);
}

Vec3 Lubrication::force(const SpherePair& pair, const Vec3& v) const {
  const Vec3& e = pair.normal;
  const Vec3 vn = v.dot(e) * e;
  return normal(pair.gap) * vn + tangential(pair.gap) * (v - vn);
}

void Lubrication::sweep(const std::vector<SpherePair>& pairs, double mass, std::vector<Vec3>& velocity,
                        double h) const {
  const double mu = 2.0 / mass;  // 1/M_α + 1/M_β
  for (const SpherePair& pair : pairs) {
    const double f = normal(pair.gap), g = tangential(pair.gap);
    if (f == 0.0 && g == 0.0) continue;
    Vec3& va = velocity[pair.first];
    Vec3& vb = velocity[pair.second];
    const Vec3 v = va - vb;
    const Vec3 vn = v.dot(pair.normal) * pair.normal;
    const Vec3 vt = v - vn;
    // Backward Euler of the linear relative-velocity equation, exact for it:
    // f, g ≤ 0, so each denominator ≥ 1 and the update is unconditionally stable.
    const Vec3 updated = vn / (1.0 - mu * f * h) + vt / (1.0 - mu * g * h);
    const Vec3 impulse = (updated - v) / mu;  // J: +J/M on the first, −J/M on the second
    va += impulse / mass;
    vb -= impulse / mass;
  }
}

int Lubrication::integrate(const std::vector<SpherePair>& pairs, double mass, std::vector<Vec3>& velocity,
                           double h) const {
  if (pairs.empty()) return 0;
  const std::vector<Vec3> start = velocity;
  double speed = 0.0;
  for (const Vec3& v : start) speed = std::max(speed, v.norm());
  std::vector<Vec3> previous = start;
  sweep(pairs, mass, previous, h);
  constexpr int max_substeps = 1024;
  for (int n = 2; n <= max_substeps; n *= 2) {
    std::vector<Vec3> current = start;
    for (int k = 0; k < n; ++k) sweep(pairs, mass, current, h / n);
    double change = 0.0;
    for (std::size_t i = 0; i < current.size(); ++i) change = std::max(change, (current[i] - previous[i]).norm());
    previous = std::move(current);
    if (change <= tolerance_ * speed || speed == 0.0) {
      velocity = std::move(previous);
      return n;
    }
  }
  velocity = std::move(previous);
  return max_substeps;
}

}  // namespace vesph
