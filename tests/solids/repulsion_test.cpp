// Short-range repulsion: the shifted force law, and a head-on approach that it stops.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/solids/lubrication.hpp"
#include "engine/solids/repulsion.hpp"

namespace vesph {
namespace {

TEST(Repulsion, ShiftedLawVanishesAtFiveRangesAndDivergesLikeOneOverS) {
  RepulsionSpec spec;  // F_rep = 2.115, τ⁻¹ = 0.001a
  const Repulsion rep(spec, 1.0, 1e-5);
  const double tau = 1000.0;
  EXPECT_NEAR(rep.reach(), 5.0 / tau, 1e-15);
  EXPECT_EQ(rep.magnitude(5.0 / tau), 0.0);
  EXPECT_NEAR(rep.magnitude(5.0 / tau * (1 - 1e-9)), 0.0, 1e-6);
  // Written out: F = F_rep τ [e^{−τs}/(1 − e^{−τs}) − e^{−5}/(1 − e^{−5})].
  for (double s : {1e-4, 1e-3, 3e-3}) {
    const double bare = std::exp(-tau * s) / (1.0 - std::exp(-tau * s));
    const double shift = std::exp(-5.0) / (1.0 - std::exp(-5.0));
    EXPECT_NEAR(rep.magnitude(s), 2.115 * tau * (bare - shift), 1e-9 * rep.magnitude(s));
  }
  EXPECT_NEAR(rep.magnitude(1e-6) / rep.magnitude(1e-5), 1.0, 1e-12);  // floored at s_min
}

TEST(Repulsion, WallReactionBalancesTheForceOnTheSphere) {
  const Repulsion rep(RepulsionSpec{}, 1.0, 1e-5);
  std::vector<Vec3> force(1, Vec3::Zero());
  const WallForces walls = rep.apply({}, {Vec3(1.0, 1.0, 1.0 + 2e-3)}, 1.0, true, 10.0, force);
  EXPECT_GT(force[0].z(), 0.0);
  EXPECT_NEAR(walls.bottom.z(), force[0].z(), 1e-12);
  EXPECT_EQ(walls.top.z(), 0.0);
}

TEST(Repulsion, HeadOnApproachUnderAStrongPushNeverOverlaps) {
  // Two spheres pushed together by a constant force 50× the Stokes drag scale
  // 6πηaV (V = 1), integrated as the engine does: explicit repulsion in the
  // kick, lubrication by the splitting after it. The gap must settle where the
  // repulsion balances the push, never below zero.
  const double a = 1.0, eta = 8.46, mass = 4.0 / 3.0 * M_PI, dt = 2e-3;
  const double push = 50.0 * 6.0 * M_PI * eta * a;
  const Repulsion rep(RepulsionSpec{}, a, 1e-5 * a);
  const Lubrication lub(LubricationSpec{}, a, eta);
  std::vector<Vec3> x = {Vec3(-1.2, 0, 0), Vec3(1.2, 0, 0)};
  std::vector<Vec3> v = {Vec3(1.0, 0, 0), Vec3(-1.0, 0, 0)};
  Box box;
  box.length = Vec3(100, 100, 100);
  box.periodic_z = true;
  auto forces = [&](std::vector<SpherePair>& pairs) {
    pairs = find_sphere_pairs(x, a, box, 0.4 * a).close;
    std::vector<Vec3> f = {Vec3(push, 0, 0), Vec3(-push, 0, 0)};
    rep.apply(pairs, x, a, false, 0.0, f);
    return f;
  };
  std::vector<SpherePair> pairs;
  std::vector<Vec3> f = forces(pairs);
  double smallest = 1.0;
  for (int step = 0; step < 20000; ++step) {
    for (int k = 0; k < 2; ++k) v[k] += 0.5 * dt / mass * f[k];
    lub.integrate(pairs, mass, v, 0.5 * dt);
    for (int k = 0; k < 2; ++k) x[k] += dt * v[k];
    f = forces(pairs);
    for (int k = 0; k < 2; ++k) v[k] += 0.5 * dt / mass * f[k];
    lub.integrate(pairs, mass, v, 0.5 * dt);
    smallest = std::min(smallest, (x[1] - x[0]).norm() - 2 * a);
    ASSERT_GT(smallest, 0.0) << "overlap at step " << step;
  }
  // Settled where F_rep(s) = push.
  const double gap = (x[1] - x[0]).norm() - 2 * a;
  EXPECT_NEAR(rep.magnitude(gap) / push, 1.0, 0.02);
}

}  // namespace
}  // namespace vesph
