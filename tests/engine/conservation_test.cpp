// Conservation in a fully periodic box and a fluid at rest between walls.
#include <gtest/gtest.h>

#include <random>

#include "engine/observe/state_averages.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_spec.hpp"

namespace vesph {
namespace {

std::string periodic_scene(bool polymer) {
  return std::string(R"({"box": [0.8, 0.8, 0.8], "dx": 0.1, "boundaries": "periodic",
    "fluid": {"density": 1.0, "solvent_viscosity": 0.1, "sound_speed": 10.0)") +
         (polymer ? R"(, "polymer": {"viscosity": 0.1, "relaxation_time": 0.05})" : "") +
         R"(}, "run": {"time": 0.1}})";
}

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
                         [](const auto& info) { return info.param ? "OldroydB" : "Newtonian"; });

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
