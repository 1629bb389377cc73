// The discrete energy budget (engine/observe/energy_budget.hpp): at any state its rates
// equal its sources to round-off and its kinetic rate is the power of the forces the
// step applies; along a run, the energies change by the integrated rates, to an error
// that falls with the time step as the integrator's does.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/fluid/polymer_law.hpp"
#include "engine/observe/energy_budget.hpp"
#include "engine/observe/state_averages.hpp"
#include "engine/run/simulation.hpp"
#include "engine/step/sphere_phase.hpp"
#include "tests/engine/sphere_scenes.hpp"

namespace vesph {
namespace {

// Two spheres 0.15a apart in the walled box, Oldroyd-B at De 0.5: every term of the
// budget is live (walls, fluid and boundary pairs, polymer, lubrication, repulsion,
// body pairs between the spheres).
test::SphereCase two_spheres(double strain) {
  test::SphereCase c;
  c.deborah = 0.5;
  c.strain = strain;
  c.spheres = R"({"radius": 1.0, "placement": "explicit", "positions": [[1.3, 1.8, 2.3], [3.45, 1.8, 2.5]]})";
  return c;
}

EnergyBudget budget_of(const System& s) { return observe_fields_and_budget(s).budget; }

// The size of the terms, for relative tolerances.
double scale_of(const EnergyBudget& b) {
  return std::abs(b.boundary_power) + b.total_dissipation() + std::abs(b.mirrored_pressure_power) +
         std::abs(b.mirrored_stress_power) + std::abs(b.kinetic_rate) + std::abs(b.compression_rate) +
         std::abs(b.elastic_rate);
}

TEST(EnergyBudget, RatesEqualSourcesAndTheKineticRateIsThePowerOfTheStepsForces) {
  Simulation sim(parse_scene_text(two_spheres(1.0).json()));
  sim.advance(40);  // c away from I, the flow away from the initial Couette profile
  sim.refresh();    // forces, κ and contacts at the current velocities, as the budget takes them
  const System& s = sim.system();
  const EnergyBudget b = budget_of(s);
  const double scale = scale_of(b);
  ASSERT_GT(b.lubrication_dissipation, 0.0);
  ASSERT_GT(b.elastic_dissipation, 0.0);
  ASSERT_NE(b.body_pair_pressure_power, 0.0);
  EXPECT_NEAR(b.imbalance(), 0.0, 1e-10 * scale);

  // Σ m v·a over the fluid and F·V + T·Ω over the spheres, with the force pass's own
  // accelerations and sphere forces (fluid and body pairs), the repulsion and the lubrication.
  const Particles& p = s.particles;
  const double m = s.spec.particle_mass();
  double power = 0.0;
  for (std::size_t i = 0; i < p.fluid_count; ++i) power += m * p.velocity[i].dot(p.acceleration[i]);
  const RigidSpheres& sp = *s.spheres;
  for (std::size_t k = 0; k < sp.count(); ++k)
    power += sp.velocity[k].dot(sp.force[k] + sp.contact_force[k]) + sp.spin[k].dot(sp.torque[k]);
  for (const SpherePair& pair : sp.close_pairs) {
    const Vec3 relative = sp.velocity[pair.first] - sp.velocity[pair.second];
    power += s.lubrication->force(pair, relative).dot(relative);
  }
  EXPECT_NEAR(b.kinetic_rate * s.box().volume(), power, 1e-10 * scale * s.box().volume());
}

// One averaging volume: ⟨θ^elast⟩, ⟨Tr c + Tr c⁻¹ − 6⟩ and ⟨c⟩ are means over the fluid
// volume V_f = Σ 1/d_i, and the budget's (per box volume V) elastic dissipation is exactly
// V_f/V times the mean, with θ^elast = (η_p/2λ²)(Tr c + Tr c⁻¹ − 6) transcribed here.
TEST(EnergyBudget, MeansAreOverTheFluidVolumeAndTheBudgetOverTheBox) {
  Simulation sim(parse_scene_text(two_spheres(1.0).json()));
  sim.advance(40);
  const System& s = sim.system();
  const StateAverages avg = average_state(s, false);
  const Particles& p = s.particles;
  double fluid_volume = 0.0, excess = 0.0;
  for (std::size_t i = 0; i < p.fluid_count; ++i) {
    const Mat3& c = p.conformation[i];
    fluid_volume += 1.0 / p.number_density[i];
    excess += (c.trace() + c.inverse().trace() - 6.0) / p.number_density[i];
  }
  const double theta_scale = 2.71 / (2.0 * std::pow(s.polymer->relaxation_time, 2));  // η_p/2λ²
  EXPECT_NEAR(avg.fluid_volume, fluid_volume, 1e-12 * fluid_volume);
  EXPECT_NEAR(avg.mean_conformation_excess, excess / fluid_volume, 1e-12 * avg.mean_conformation_excess);
  EXPECT_NEAR(avg.mean_elastic_dissipation, theta_scale * excess / fluid_volume, 1e-12 * avg.mean_elastic_dissipation);
  const EnergyBudget b = budget_of(s);
  const double fraction = fluid_volume / s.box().volume();
  EXPECT_NEAR(b.elastic_dissipation, fraction * avg.mean_elastic_dissipation, 1e-12 * b.elastic_dissipation);
  // Two spheres of a = 1 in 4.8 × 3.6 × 4.8: V_f/V = 1 − φ to the lattice's resolution of the surface.
  EXPECT_NEAR(fraction, 1.0 - 2.0 * 4.0 / 3.0 * M_PI / s.box().volume(), 0.01);
}

// ΔE over `steps` steps of a fixed Δt, less the trapezoidal integral of the sources.
struct Closure {
  double error = 0.0;  // |Δ(K+U+E) − ∫ sources dt|
  double input = 0.0;  // ∫ P_in dt
};

// law_keys: more keys of fluid.polymer (another law than Oldroyd-B).
std::string with_law(std::string json, const std::string& law_keys) {
  if (!law_keys.empty()) json.replace(json.find(R"("polymer": {)"), 12, R"("polymer": {)" + law_keys + ", ");
  return json;
}

Closure closure_over(double dt, int steps, const std::string& law_keys = "") {
  test::SphereCase c = two_spheres(1.0);
  std::string json = with_law(c.json(), law_keys);
  json.replace(json.find(R"("numerics": {)"), 13, R"("numerics": {"time_step": )" + std::to_string(dt) + ", ");
  Simulation sim(parse_scene_text(json));
  auto total = [](const EnergyBudget& b) { return b.kinetic + b.compression + b.elastic; };
  // The dynamics' rates, and the transport form's shift, which moves the particles outside them
  // (P_shift, the energy a step's shift makes per unit time).
  auto rates = [](const EnergyBudget& b) { return b.kinetic_rate + b.compression_rate + b.elastic_rate + b.shifting_power; };
  const double h = sim.time_step();  // the sample interval's whole fraction nearest dt
  sim.advance(1);
  EnergyBudget before = budget_of(sim.system());
  const double start = total(before);
  double integral = 0.0, input = 0.0;
  for (int k = 0; k < steps; ++k) {
    sim.advance(1);
    const EnergyBudget after = budget_of(sim.system());
    integral += 0.5 * h * (rates(before) + rates(after));
    input += 0.5 * h * (before.boundary_power + after.boundary_power);
    before = after;
  }
  return {std::abs(total(before) - start - integral), input};
}

TEST(EnergyBudget, EnergiesChangeByTheIntegratedRatesToTheIntegratorsError) {
  // The kicks take the boundary drag backward-Euler and the conformation with the κ of
  // the half-step velocities, both first order in Δt: the error must halve with Δt (it
  // measured 1.6e-3 and 7.9e-4 of the input at these two; without spheres 2.6e-6).
  const double dt = 2e-4;
  const Closure coarse = closure_over(dt, 100), fine = closure_over(0.5 * dt, 200);
  std::printf("closure error %.3e at dt, %.3e at dt/2, of an input %.3e\n", coarse.error, fine.error, coarse.input);
  EXPECT_LT(coarse.error, 4e-3 * coarse.input);
  EXPECT_LT(fine.error, 0.6 * coarse.error);
}

// Each law beyond Oldroyd-B with its own ψ (docs/model.md §3.8): the rates equal the
// sources, and the energies change by the integrated rates to the integrator's first-order
// error, as for Oldroyd-B. L² = 10 and α = 0.5 make the laws' nonlinearity matter here.
class EnergyBudgetOfEachLaw : public ::testing::TestWithParam<const char*> {};

TEST_P(EnergyBudgetOfEachLaw, RatesEqualSources) {
  Simulation sim(parse_scene_text(with_law(two_spheres(1.0).json(), GetParam())));
  sim.advance(40);
  sim.refresh();
  const EnergyBudget b = budget_of(sim.system());
  ASSERT_GT(b.elastic_dissipation, 0.0);
  EXPECT_NEAR(b.imbalance(), 0.0, 1e-10 * scale_of(b));
}

TEST_P(EnergyBudgetOfEachLaw, EnergiesChangeByTheIntegratedRatesToTheIntegratorsError) {
  const double dt = 2e-4;
  const Closure coarse = closure_over(dt, 100, GetParam()), fine = closure_over(0.5 * dt, 200, GetParam());
  std::printf("%s: closure error %.3e at dt, %.3e at dt/2, of an input %.3e\n", GetParam(), coarse.error, fine.error,
              coarse.input);
  EXPECT_LT(coarse.error, 4e-3 * coarse.input);
  EXPECT_LT(fine.error, 0.6 * coarse.error);
}

INSTANTIATE_TEST_SUITE_P(Laws, EnergyBudgetOfEachLaw,
                         ::testing::Values(R"("model": "giesekus", "mobility": 0.5)",
                                           R"("model": "fene-p", "extensibility": 10)",
                                           R"("model": "fene-cr", "extensibility": 10)"),
                         [](const auto& info) {
                           const std::string k = info.param;
                           return k.find("giesekus") != std::string::npos ? std::string("Giesekus")
                                  : k.find("fene-p") != std::string::npos ? std::string("FeneP")
                                                                          : std::string("FeneCr");
                         });

}  // namespace
}  // namespace vesph
