// SPH pairs between boundary particles of different bodies (docs/model.md §5): the pass
// sums exactly the pairs a brute-force double loop finds, conserves momentum, and keeps
// the background pressure from pushing a sphere into a wall.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/run/simulation.hpp"
#include "engine/step/body_pair_phase.hpp"
#include "tests/engine/sphere_scenes.hpp"

namespace vesph {
namespace {

// Two spheres 0.3 dx apart across the periodic boundary in x, out of reach of the walls,
// and a third 0.25 dx above the bottom wall, out of reach of the other two.
test::SphereCase three_bodies() {
  test::SphereCase c;
  c.dx = 0.25;
  c.box = "[8.0, 4.0, 5.0]";
  c.box_height = 5.0;
  c.spheres = R"({"radius": 1.0, "placement": "explicit", "positions": [[0.9, 2.0, 2.6], [6.825, 2.1, 2.6], [4.0, 2.0, 1.0625]]})";
  return c;
}

Vec3 viscous_force(const System& s, const Vec3& r, const Vec3& v);

// docs/model.md §5 and (2.1) transcribed for one pair: both particles at n0 = 1/dx³ and
// P0 = c_s²(ρ0 − ρ_ref); F_b = −W'(2P0/n0²) e + 2(D+2)η_op W' (e·v_bb')/(r n0²) e, η_op the
// calibrated operator's η_s/M (M checked against its own transcription in no_slip_couette_test).
Vec3 transcribed_force(const System& s, const Vec3& r, const Vec3& v) {
  const double n0 = 1.0 / std::pow(s.spec.dx, 3);
  const double c2 = s.spec.fluid.sound_speed * s.spec.fluid.sound_speed;
  // P(n0) of the built equation of state: P0 in the momentum form, c_s²(ρ0 − m d_b) in the transport form.
  const double p0 = c2 * (s.spec.fluid.density - s.equation_of_state.reference_density);
  const double rr = r.norm();
  const Vec3 e = r / rr;
  const double dw = s.kernel.derivative(rr);
  return -dw * 2.0 * p0 / (n0 * n0) * e + viscous_force(s, r, v);
}

Vec3 viscous_force(const System& s, const Vec3& r, const Vec3& v) {
  const double n0 = 1.0 / std::pow(s.spec.dx, 3);
  const double rr = r.norm();
  const Vec3 e = r / rr;
  const double eta_op = s.spec.fluid.solvent_viscosity / s.solvent.operator_factor;
  return 2.0 * 5.0 * eta_op * s.kernel.derivative(rr) * e.dot(v) / (rr * n0 * n0) * e;
}

TEST(BodyPairs, SumExactlyThePairsOfDifferentBodiesAndConserveMomentum) {
  Simulation sim(parse_scene_text(three_bodies().json()));
  System& s = sim.system();
  RigidSpheres& sp = *s.spheres;
  ASSERT_EQ(sp.count(), 3u);
  sp.velocity = {Vec3(0.3, -0.1, 0.05), Vec3(-0.2, 0.1, 0.0), Vec3(0.1, 0.2, -0.3)};
  sp.spin = {Vec3(0.2, 0.4, -0.3), Vec3(-0.1, 0.0, 0.5), Vec3(0.3, -0.2, 0.1)};
  for (std::size_t k = 0; k < 3; ++k) sp.force[k] = sp.torque[k] = Vec3::Zero();
  const WallForces walls = add_body_pair_forces(s);

  // Brute force over every boundary particle of every body.
  const Particles& p = s.particles;
  const std::size_t first = p.first_sphere_boundary();
  auto body = [&](std::size_t j) -> long {  // −1 bottom wall, −2 top wall, k sphere k
    if (j >= first) return static_cast<long>(sp.body_of(j - first));
    return j >= p.first_top_wall() ? -2 : -1;
  };
  auto velocity = [&](std::size_t j) -> Vec3 {
    const long b = body(j);
    if (b == -1) return s.walls.bottom_velocity();
    if (b == -2) return s.walls.top_velocity();
    return sp.velocity[b] + sp.spin[b].cross(sp.offset[j - first]);
  };
  std::vector<Vec3> force(3, Vec3::Zero()), torque(3, Vec3::Zero());
  Vec3 on_walls = Vec3::Zero();
  double dissipation = 0.0;
  std::size_t pairs = 0, wall_pairs = 0;
  const double cutoff = s.spec.cutoff;
  for (std::size_t b = first; b < p.position.size(); ++b)
    for (std::size_t j = p.first_bottom_wall(); j < p.position.size(); ++j) {
      if (body(j) == body(b) || (j >= first && j <= b)) continue;  // each sphere–sphere pair once
      const Vec3 r = s.box().separation(p.position[b], p.position[j]);
      if (r.norm() >= cutoff) continue;
      const Vec3 v = velocity(b) - velocity(j);
      const Vec3 f = transcribed_force(s, r, v);
      dissipation -= viscous_force(s, r, v).dot(v);
      const std::size_t k = sp.body_of(b - first);
      force[k] += f;
      torque[k] += sp.offset[b - first].cross(f);
      if (j >= first) {
        force[body(j)] -= f;
        torque[body(j)] -= sp.offset[j - first].cross(f);
        ++pairs;
      } else {
        on_walls += f;
        ++wall_pairs;
      }
    }
  ASSERT_GT(pairs, 50u);
  ASSERT_GT(wall_pairs, 50u);
  double scale = 0.0;
  for (std::size_t k = 0; k < 3; ++k) scale = std::max(scale, force[k].norm());
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_LT((sp.force[k] - force[k]).norm(), 1e-12 * scale) << "sphere " << k;
    EXPECT_LT((sp.torque[k] - torque[k]).norm(), 1e-12 * scale) << "sphere " << k;
  }
  EXPECT_LT((walls.bottom + walls.top - on_walls).norm(), 1e-12 * scale);
  // Momentum: what the spheres gain the walls lose; the pairs are central, so the two
  // spheres' angular momentum is conserved too (about any point; R the centres' image separation).
  EXPECT_LT((sp.force[0] + sp.force[1] + sp.force[2] - walls.bottom - walls.top).norm(), 1e-12 * scale);
  const Vec3 R = s.box().separation(sp.centre[0], sp.centre[1]);
  EXPECT_LT((R.cross(sp.force[0]) + sp.torque[0] + sp.torque[1]).norm(), 1e-11 * scale);
  // The viscous power the observer adds to the dissipation.
  EXPECT_GT(dissipation, 0.0);
  EXPECT_NEAR(body_pair_power(s).viscous_dissipation, dissipation, 1e-12 * dissipation);
}

// The sign of the reaction: a sphere at rest next to the bottom wall, which moves in −x,
// is dragged in −x by the pairs' viscous term, and the wall's reaction (what it exerts on
// the sphere) points the same way, lowering the bottom wall's x force as fluid there would.
TEST(BodyPairs, AMovingWallDragsARestingSphereAlong) {
  Simulation sim(parse_scene_text(three_bodies().json()));
  System& s = sim.system();
  RigidSpheres& sp = *s.spheres;
  auto drag = [&](double wall_speed) {
    s.walls.speed = wall_speed;
    for (std::size_t k = 0; k < 3; ++k) {
      sp.velocity[k] = sp.spin[k] = Vec3::Zero();
      sp.force[k] = sp.torque[k] = Vec3::Zero();
    }
    const WallForces walls = add_body_pair_forces(s);
    return std::pair{sp.force[2].x(), walls.bottom.x()};
  };
  const double speed = s.walls.speed;
  ASSERT_GT(speed, 0.0);
  const auto [at_rest, at_rest_wall] = drag(0.0);
  const auto [moving, moving_wall] = drag(speed);
  EXPECT_LT(moving - at_rest, 0.0);
  EXPECT_LT(moving_wall - at_rest_wall, 0.0);
  EXPECT_DOUBLE_EQ(moving - at_rest, moving_wall - at_rest_wall);
}

TEST(BodyPairs, OffByChoiceLeaveNoLawAndNoForce) {
  test::SphereCase c = three_bodies();
  c.spheres.insert(c.spheres.size() - 1, R"(, "body_pairs": false)");
  Simulation sim(parse_scene_text(c.json()));
  EXPECT_FALSE(sim.system().body_pairs.has_value());
  EXPECT_EQ((add_body_pair_forces(sim.system()).bottom).norm(), 0.0);
}

// The walled 3.2³ box with one sphere of a = 2dx (dx 0.4, Oldroyd-B, Re_p 0.13) started
// 0.25 dx above the bottom wall. Without the pairs, the fluid squeezed from the gap
// leaves the background pressure unbalanced and it drives the sphere onto the wall,
// into the repulsion's range (gap 0.1 → 0.004 by strain 12 at De 0.5 and 1). With them
// the sphere must run to strain 12 and never close its gap below half its start.
class NearWallSphere : public ::testing::TestWithParam<double> {};

TEST_P(NearWallSphere, RunsToStrainTwelveWithoutBeingPushedIntoTheWall) {
  test::SphereCase c;
  c.dx = 0.4;
  c.re_p = 0.2;
  c.deborah = GetParam();
  c.box = "[3.2, 3.2, 3.2]";
  c.box_height = 3.2;
  c.strain = 12.0;
  c.spheres = R"({"radius": 0.8, "placement": "explicit", "positions": [[1.6, 1.6, 0.9]]})";
  Simulation sim(parse_scene_text(c.json()));
  const double start_gap = 0.9 - 0.8;
  ASSERT_NO_THROW(sim.run());
  EXPECT_GT(sim.system().spheres->smallest_wall_gap_seen, 0.5 * start_gap);
}

INSTANTIATE_TEST_SUITE_P(Deborah, NearWallSphere, ::testing::Values(0.5, 1.0),
                         [](const auto& info) { return info.param == 0.5 ? "DeHalf" : "DeOne"; });

}  // namespace
}  // namespace vesph
