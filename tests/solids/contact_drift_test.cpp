// The repulsion sub-stepped inside the drift: a head-on collision through the
// repulsion alone is elastic and turns where the potential energy equals the
// kinetic energy, and a sphere pushed against a wall far harder than the fluid
// step could resolve explicitly never touches it and, on average, is held by the
// wall with exactly the push.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/solids/contact_drift.hpp"

namespace vesph {
namespace {

constexpr double kRadius = 1.0;
const double kMass = 4.0 / 3.0 * M_PI;

Box open_box() {
  Box box;
  box.length = Vec3(100, 100, 100);
  box.periodic_z = true;
  return box;
}

// U(s) = ∫_s^{5/τ} F ds' = F_rep [ln((1 − e^{−5})/(1 − e^{−τs})) − τ(5/τ − s) e^{−5}/(1 − e^{−5})].
double potential(double s, double strength, double tau) {
  const double shift = std::exp(-5.0) / (1.0 - std::exp(-5.0));
  return strength * (std::log((1.0 - std::exp(-5.0)) / -std::expm1(-tau * s)) - shift * (5.0 - tau * s));
}

struct Collision {
  double outgoing_speed_error = 0.0;  // |u_out/u_in − 1|
  double turning_gap_error = 0.0;     // sampled closest gap / exact s* − 1
  std::size_t most_substeps = 0;
};

Collision head_on_collision(double stiffness_fraction) {
  const RepulsionSpec spec;  // F_rep = 2.115, τ⁻¹ = 0.001a
  const Repulsion rep(spec, kRadius, 1e-5 * kRadius);
  const Box box = open_box();
  ContactDriftInput in{rep, box, kRadius, kMass, false, 0.0, 100000};
  in.stiffness_fraction = stiffness_fraction;
  const double speed = 0.5;  // each; closing speed 1
  std::vector<Vec3> x = {Vec3(50.0 - 1.01, 50, 50), Vec3(50.0 + 1.01, 50, 50)};
  std::vector<Vec3> v = {Vec3(speed, 0, 0), Vec3(-speed, 0, 0)};
  std::vector<Vec3> f;
  // The fluid step of the paper's set-up is ≈ 1.5e-3; take ten times that, far
  // above the contact's explicit limit 2/ω ≈ 2e-3 at the turning gap.
  const double dt = 1.5e-2;
  Collision c;
  double smallest = 1.0;
  for (int step = 0; step < 200; ++step) {
    std::vector<SpherePair> pairs = find_sphere_pairs(x, kRadius, box, 0.4).close;
    repulsion_forces(in, pairs, x, f);
    const ContactDriftResult r = drift_with_repulsion(in, pairs, x, v, f, dt);
    EXPECT_FALSE(r.exceeded);
    smallest = std::min(smallest, r.smallest_gap);
    c.most_substeps = std::max(c.most_substeps, r.substeps);
  }
  EXPECT_NEAR(v[0].y(), 0.0, 1e-12);
  EXPECT_NEAR(v[0].x() + v[1].x(), 0.0, 1e-12);  // momentum
  c.outgoing_speed_error = std::abs(v[1].x() / speed - 1.0);
  // Turning gap s*: U(s*) = ½ μ u², μ = M/2, found by bisection on the exact potential.
  const double kinetic = 0.5 * (0.5 * kMass) * 1.0;
  double lo = 1e-9, hi = 5e-3;
  for (int k = 0; k < 200; ++k) {
    const double mid = std::sqrt(lo * hi);
    (potential(mid, spec.magnitude, 1000.0) > kinetic ? lo : hi) = mid;
  }
  c.turning_gap_error = smallest / lo - 1.0;
  return c;
}

TEST(ContactDrift, HeadOnCollisionIsElasticAndTurnsWhereTheEnergyRunsOut) {
  // The sub-step shrinks as the spheres close, so the scheme is not
  // time-reversible and its energy error is first order in δω rather than
  // velocity Verlet's (δω)². What that order implies is tested: the errors fall
  // at least twice when δω falls four times, and at the engine's δω = 0.05 they
  // stay below δω/50 (measured: speed 0.06 %, turning gap 0.003 %).
  const Collision coarse = head_on_collision(0.1), engine = head_on_collision(0.05), fine = head_on_collision(0.025);
  EXPECT_GT(engine.most_substeps, 10u);  // the contact was resolved in sub-steps
  EXPECT_LT(engine.outgoing_speed_error, 1e-3);
  EXPECT_LT(std::abs(engine.turning_gap_error), 1e-3);
  EXPECT_LT(fine.outgoing_speed_error, 0.5 * coarse.outgoing_speed_error);
}

TEST(ContactDrift, SpherePushedIntoAWallIsHeldByTheWallWithThePush) {
  const Repulsion rep(RepulsionSpec{}, kRadius, 1e-5 * kRadius);
  const Box box = open_box();
  const ContactDriftInput in{rep, box, kRadius, kMass, true, 10.0, 100000};
  // 5 Stokes drags 6πηaV (η = 8.46, V = 1) pressing down, kicked at the outer step.
  const double push = 5.0 * 6.0 * M_PI * 8.46 * kRadius;
  const double dt = 5e-3;
  // Released at rest at twice the gap s_eq where F(s) = push (F ≈ F_rep/s there),
  // just outside the reach: it bounces on the wall for ever, turning near
  // s_eq/2 where the stiffness F_rep/s² gives ω ≈ 1.4e3 — explicit Verlet at
  // this dt (dtω ≈ 7 > 2) would be unstable.
  const double equilibrium = RepulsionSpec{}.magnitude / push;
  std::vector<Vec3> x = {Vec3(5, 5, 1.0 + 2.0 * equilibrium)};
  std::vector<Vec3> v = {Vec3(0.3, 0, 0.0)};
  std::vector<Vec3> f;
  std::vector<SpherePair> none;
  repulsion_forces(in, none, x, f);
  const Vec3 external(0, 0, -push);
  double smallest = 1.0, held = 0.0;
  const int steps = 4000, settle = 1000;
  for (int step = 0; step < steps; ++step) {
    v[0] += (0.5 * dt / kMass) * external;
    const ContactDriftResult r = drift_with_repulsion(in, none, x, v, f, dt);
    ASSERT_FALSE(r.exceeded);
    v[0] += (0.5 * dt / kMass) * external;
    smallest = std::min(smallest, r.smallest_wall_gap);
    if (step >= settle) held += r.wall_reaction.bottom.z();
    ASSERT_GT(smallest, 0.0) << "touched the wall at step " << step;
  }
  // With no dissipation the sphere bounces on the wall for ever; its momentum is
  // bounded, so over many bounces the wall's mean reaction equals the push.
  // The bound: momentum change ≤ 2M|v|max over the window, |v|max ≈ the entry speed.
  const double window = (steps - settle) * dt;
  const double bound = 2.0 * kMass * 1.0 / window / push;
  EXPECT_NEAR(held / (steps - settle) / push, 1.0, bound);
  EXPECT_NEAR(v[0].x(), 0.3, 1e-12);  // the repulsion is normal to the wall
}

}  // namespace
}  // namespace vesph
