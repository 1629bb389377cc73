// Conservation in a fully periodic box and a fluid at rest between walls.
#include <gtest/gtest.h>

#include <random>

#include "engine/observe/state_averages.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/step/density_phase.hpp"
#include "engine/step/force_phase.hpp"
#include "sphere_scenes.hpp"

namespace vesph {
namespace {

std::string periodic_scene(bool polymer) {
  return std::string(R"({"box": [0.8, 0.8, 0.8], "dx": 0.1, "boundaries": "periodic",
    "fluid": {"density": 1.0, "solvent_viscosity": 0.1, "sound_speed": 10.0)") +
         (polymer ? R"(, "polymer": {"viscosity": 0.1, "relaxation_time": 0.05})" : "") +
         R"(}, "numerics": {"background_pressure_form": "momentum"}, "run": {"time": 0.1}})";
}

// The momentum form: a pair sum, so momentum is conserved to round-off. The transport form's
// velocity correction κδx is not a pair sum (tests/engine/transport_form_test.cpp has what it keeps).
class PeriodicBox : public ::testing::TestWithParam<bool> {};

TEST_P(PeriodicBox, ConservesTotalMomentumAndDissipatesEnergy) {
  Simulation sim(parse_scene_text(periodic_scene(GetParam())));
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.1);
  double scale = 0.0;
  for (auto& v : sim.system().particles.velocity) {
    v = Vec3(noise(rng), noise(rng), noise(rng));
    scale += v.norm() * sim.system().spec.particle_mass();
  }
  sim.refresh();
  const StateAverages before = average_state(sim.system(), false);
  sim.advance(400);
  const StateAverages after = average_state(sim.system(), false);
  // Pair forces are antisymmetric term by term, so momentum is conserved up to
  // the round-off of summing ~10⁵ pair terms.
  EXPECT_LT((after.momentum - before.momentum).norm(), 1e-12 * scale);
  EXPECT_LT(after.kinetic_energy, before.kinetic_energy);
  EXPECT_GT(after.min_density, 0.95 * sim.system().spec.fluid.density);
  EXPECT_LT(after.max_density, 1.05 * sim.system().spec.fluid.density);
}

INSTANTIATE_TEST_SUITE_P(Matrix, PeriodicBox, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "PolymerLaw" : "Newtonian"; });

// Every fluid–boundary pair force is added once to the fluid particle and once, with
// the opposite sign, to the reaction on its wall or sphere, while the fluid–fluid
// forces cancel pairwise. So the fluid's total force equals the wall forces less the
// sphere forces, to round-off, whatever the state: checked on a disordered, moving,
// stressed state of a sheared box with an off-centre sphere near a wall. (It would
// catch a reaction summed over a cluster's unused lanes, or a sphere's run of
// entries summed twice or not at all.)
class ReactionBalance : public ::testing::TestWithParam<double> {};

TEST_P(ReactionBalance, FluidForceEqualsWallForcesLessSphereForces) {
  test::SphereCase scene;
  scene.deborah = GetParam();
  scene.spheres = R"({"radius": 1.0, "placement": "explicit", "positions": [[1.9, 1.7, 1.35]]})";
  Simulation sim(parse_scene_text(scene.json()));
  System& s = sim.system();
  Particles& p = s.particles;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (std::size_t i = 0; i < p.fluid_count; ++i) {
    p.position[i] = s.box().wrap(p.position[i] + 0.05 * s.spec.dx * Vec3(noise(rng), noise(rng), noise(rng)));
    p.velocity[i] += 0.1 * Vec3(noise(rng), noise(rng), noise(rng));
    if (s.polymer) {
      Mat3 a = Mat3::Identity() + 0.2 * Mat3::NullaryExpr([&] { return noise(rng); });
      p.conformation[i] = a * a.transpose();  // symmetric positive definite
    }
  }
  s.spheres->velocity[0] = Vec3(0.3, -0.1, 0.05);
  s.spheres->spin[0] = Vec3(0.2, 0.4, -0.3);
  sim.refresh();
  compute_number_density(s);
  const WallForces walls = compute_forces(s);
  const double m = s.spec.particle_mass();
  Vec3 fluid = Vec3::Zero();
  double scale = 0.0;
  for (std::size_t i = 0; i < p.fluid_count; ++i) {
    fluid += m * p.acceleration[i];
    scale += m * p.acceleration[i].norm();
  }
  ASSERT_GT(walls.top.norm(), 0.0);
  ASSERT_GT(walls.bottom.norm(), 0.0);
  ASSERT_GT(s.spheres->force[0].norm(), 0.0);
  // Round-off of summing ~10⁶ pair terms, relative to the sum of the force magnitudes.
  EXPECT_LT((fluid - (walls.top + walls.bottom - s.spheres->force[0])).norm(), 1e-12 * scale)
      << "fluid " << fluid.transpose() << ", walls " << (walls.top + walls.bottom).transpose() << ", sphere "
      << s.spheres->force[0].transpose();
}

INSTANTIATE_TEST_SUITE_P(Matrix, ReactionBalance, ::testing::Values(0.0, 1.0),
                         [](const auto& info) { return info.param > 0.0 ? "PolymerLaw" : "Newtonian"; });

TEST(RestingFluid, StaysAtRestWithoutDensityDrift) {
  const SceneSpec spec = parse_scene_text(R"({"box": [0.8, 0.8, 1.0], "dx": 0.1,
    "fluid": {"density": 1.0, "solvent_viscosity": 0.5, "sound_speed": 10.0,
              "polymer": {"viscosity": 0.5, "relaxation_time": 0.1}},
    "run": {"time": 0.1}})");
  Simulation sim(spec);
  const auto d0 = sim.system().particles.number_density;
  sim.advance(500);
  const auto& p = sim.system().particles;
  double max_v = 0.0, max_dd = 0.0;
  for (std::size_t i = 0; i < p.fluid_count; ++i) {
    max_v = std::max(max_v, p.velocity[i].norm());
    max_dd = std::max(max_dd, std::abs(p.number_density[i] / d0[i] - 1.0));
  }
  // Wall layers continue the lattice, so a resting fluid has no spurious
  // near-wall pressure: it must stay at rest to round-off.
  EXPECT_LT(max_v, 1e-10 * spec.fluid.sound_speed);
  EXPECT_LT(max_dd, 1e-10);
}

}  // namespace
}  // namespace vesph
