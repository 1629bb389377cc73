// Particle shifting (engine/step/shifting_phase.hpp): no shift on the lattice, and a
// disordered fluid in shear is driven to uniform number density, which it does not reach
// without it (a disordered SPH packing in shear keeps its density noise: results/sound_speed/).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/run/simulation.hpp"
#include "engine/step/shifting_phase.hpp"

namespace vesph {
namespace {

std::string scene(double disorder, double shifting, double shear_rate = 0.0, double sound_speed = 10.0) {
  return R"({"box": [1.6, 1.6, 1.6], "dx": 0.2, "shear_rate": )" + std::to_string(shear_rate) + "," +
         (disorder > 0.0 ? R"( "initial_disorder": )" + std::to_string(disorder) + "," : std::string()) +
         R"( "fluid": {"density": 1, "solvent_viscosity": 1, "sound_speed": )" + std::to_string(sound_speed) + R"(},
             "numerics": {"background_pressure_form": "momentum", "particle_shifting": )" + std::to_string(shifting) + R"(},
             "run": {"time": 0.1}})";
}

// The spread of the fluid's number density, relative to its mean.
double density_spread(const System& s) {
  const Particles& p = s.particles;
  double mean = 0.0, square = 0.0;
  for (std::size_t i = 0; i < p.fluid_count; ++i) mean += p.number_density[i];
  mean /= p.fluid_count;
  for (std::size_t i = 0; i < p.fluid_count; ++i) square += std::pow(p.number_density[i] - mean, 2);
  return std::sqrt(square / p.fluid_count) / mean;
}

TEST(ParticleShifting, TheLatticeBetweenWallsIsNotShifted) {
  Simulation sim(parse_scene_text(scene(0.0, 1.0)));
  sim.refresh();
  const ParticleShift shift = particle_shift(sim.system(), sim.time_step());
  double largest = 0.0;
  for (const Vec3& d : shift.displacement) largest = std::max(largest, d.norm());
  // Round-off of the pair sums: the kernel gradients cancel by the lattice's symmetry, also
  // against the walls, which continue it.
  EXPECT_LT(largest, 1e-12 * 0.2);
}

TEST(ParticleShifting, ADisorderedFluidInShearBecomesUniform) {
  // ρ0c_s²/(ηγ̇) = 800, where a disordered fluid's viscosity is 1.5–2 % above the lattice's.
  Simulation plain(parse_scene_text(scene(0.3, 0.0, 2.0, 40.0))), shifted(parse_scene_text(scene(0.3, 1.0, 2.0, 40.0)));
  plain.refresh();
  const double start = density_spread(plain.system());
  ASSERT_GT(start, 0.01);
  const auto steps = static_cast<std::int64_t>(std::lround(10.0 / plain.time_step()));  // strain 20
  plain.advance(steps);
  shifted.advance(steps);
  const double without = density_spread(plain.system()), with = density_spread(shifted.system());
  std::printf("density spread %.3e at the start, %.3e without shifting, %.3e with\n", start, without, with);
  // Measured 6.5e-4 against 3.2e-3 (and 3.2e-2 at the start): a fifth.
  EXPECT_LT(with, 0.3 * without);
}

}  // namespace
}  // namespace vesph
