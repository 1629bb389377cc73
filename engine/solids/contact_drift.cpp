#include "engine/solids/contact_drift.hpp"

#include <algorithm>
#include <cmath>

namespace vesph {
namespace {

constexpr double kGapFraction = 0.025;      // δu/s

struct SubstepBound {
  double dt = std::numeric_limits<double>::infinity();
  std::size_t sphere = 0;
};

void tighten(SubstepBound& b, double fraction, double stiffness, double reduced_mass, double gap, double closing,
             double floor, std::size_t sphere) {
  double d = std::numeric_limits<double>::infinity();
  if (stiffness > 0.0) d = fraction * std::sqrt(reduced_mass / stiffness);
  if (closing > 0.0) d = std::min(d, kGapFraction * std::max(gap, floor) / closing);
  if (d < b.dt) b = {d, sphere};
}

SubstepBound substep_bound(const ContactDriftInput& in, const std::vector<SpherePair>& pairs,
                           const std::vector<Vec3>& x, const std::vector<Vec3>& v) {
  SubstepBound b;
  const Repulsion& rep = in.repulsion;
  for (const SpherePair& p : pairs) {
    const double closing = -(v[p.first] - v[p.second]).dot(p.normal);
    tighten(b, in.stiffness_fraction, rep.stiffness(p.gap), 0.5 * in.mass, p.gap, closing, rep.floor_gap(), p.first);
  }
  if (in.walls)
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double bottom = x[k].z() - in.radius, top = in.wall_top - x[k].z() - in.radius;
      if (bottom < rep.reach()) tighten(b, in.stiffness_fraction, rep.stiffness(bottom), in.mass, bottom, -v[k].z(), rep.floor_gap(), k);
      if (top < rep.reach()) tighten(b, in.stiffness_fraction, rep.stiffness(top), in.mass, top, v[k].z(), rep.floor_gap(), k);
    }
  return b;
}

void update_pairs(const ContactDriftInput& in, std::vector<SpherePair>& pairs, const std::vector<Vec3>& x,
                  ContactDriftResult& r) {
  for (SpherePair& p : pairs) {
    const Vec3 sep = in.box.separation(x[p.first], x[p.second]);
    const double distance = sep.norm();
    p.normal = sep / distance;
    p.gap = distance - 2.0 * in.radius;
    r.smallest_gap = std::min(r.smallest_gap, p.gap);
  }
  if (in.walls)
    for (const Vec3& c : x)
      r.smallest_wall_gap = std::min({r.smallest_wall_gap, c.z() - in.radius, in.wall_top - c.z() - in.radius});
}

}  // namespace

WallForces repulsion_forces(const ContactDriftInput& in, const std::vector<SpherePair>& pairs,
                            const std::vector<Vec3>& centres, std::vector<Vec3>& contact_force) {
  contact_force.assign(centres.size(), Vec3::Zero());
  return in.repulsion.apply(pairs, centres, in.radius, in.walls, in.wall_top, contact_force);
}

ContactDriftResult drift_with_repulsion(const ContactDriftInput& in, std::vector<SpherePair>& pairs,
                                        std::vector<Vec3>& x, std::vector<Vec3>& v, std::vector<Vec3>& f,
                                        double dt) {
  ContactDriftResult r;
  const double inverse_mass = 1.0 / in.mass;
  double elapsed = 0.0;
  // The walls' reaction at the start: the repulsion `f` holds was evaluated there.
  WallForces start;
  if (in.walls) {
    std::vector<Vec3> scratch;
    start = repulsion_forces(in, {}, x, scratch);
  }
  while (elapsed < dt) {
    const SubstepBound bound = substep_bound(in, pairs, x, v);
    const double remaining = dt - elapsed;
    // A bound just below the remainder would leave a sliver; split evenly instead.
    const double d = bound.dt >= remaining ? remaining : remaining / std::ceil(remaining / bound.dt);
    if (++r.substeps > in.max_substeps) {
      r.exceeded = true;
      r.sphere = bound.sphere;
      r.substep = d;
      return r;
    }
    for (std::size_t k = 0; k < x.size(); ++k) v[k] += (0.5 * d * inverse_mass) * f[k];
    for (std::size_t k = 0; k < x.size(); ++k) x[k] += d * v[k];
    update_pairs(in, pairs, x, r);
    const WallForces end = repulsion_forces(in, pairs, x, f);
    for (std::size_t k = 0; k < x.size(); ++k) v[k] += (0.5 * d * inverse_mass) * f[k];
    // The impulse the sub-step gave, ½d(F_start + F_end): the mean then balances
    // the momentum the spheres took exactly.
    r.wall_reaction.bottom += (0.5 * d / dt) * (start.bottom + end.bottom);
    r.wall_reaction.top += (0.5 * d / dt) * (start.top + end.top);
    start = end;
    elapsed = d >= remaining ? dt : elapsed + d;
  }
  return r;
}

}  // namespace vesph
