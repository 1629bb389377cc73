// The boundary particles' pressure (engine/boundary/boundary_pressure.hpp). With the
// background form the pressure force on a fluid particle is −∂U/∂x_i of
//   U = Σ_i e(d_i) + (P(d_L)/d_L²) Σ_i Σ_b W_ib,   e(d) = c_s²[m ln(d/n0) + ρ_ref(1/d − 1/n0)]
// (e' = P/d², the compression energy of the budget), computed here by brute force over
// every particle and differentiated by central differences, so the force pass can pump no
// energy through the boundaries. The mirrored form is not such a gradient: the same check
// must fail for it, by far more than the tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/run/simulation.hpp"
#include "engine/scene/scene_error.hpp"

namespace vesph {
namespace {

// A walled box at rest with a held sphere and a disordered fluid (P_i ≠ P0 near the
// walls and the sphere, where the two forms differ), Newtonian: with every velocity zero
// the force pass's force is the pressure force alone.
std::string scene(const std::string& form) {
  return R"({"box": [3.2, 3.2, 3.2], "dx": 0.4, "initial_disorder": 0.3,
             "fluid": {"density": 1, "solvent_viscosity": 1, "sound_speed": 10},
             "spheres": {"radius": 0.8, "placement": "center", "motion": "fixed"},
             "numerics": {"background_pressure_form": "momentum", "boundary_pressure": ")" + form + R"("},
             "run": {"time": 0.01}})";
}

struct BruteForceEnergy {
  const System& s;
  std::vector<Vec3> x;  // every particle, the force pass's order

  [[nodiscard]] double number_density(std::size_t i) const {
    double d = 0.0;
    for (const Vec3& y : x) {
      const double r = s.box().separation(x[i], y).norm();
      if (r < s.kernel.cutoff()) d += s.kernel.value(r);
    }
    return d;
  }
  [[nodiscard]] double compression(double d) const {
    const EquationOfState& eos = s.equation_of_state;
    const double n0 = eos.rest_number_density();
    return eos.sound_speed2 * (eos.particle_mass * std::log(d / n0) + eos.reference_density * (1.0 / d - 1.0 / n0));
  }
  // The part of U that depends on x_k: e(d_i) over k and its fluid neighbours, and k's boundary potential.
  [[nodiscard]] double local_energy(std::size_t k) const {
    const std::size_t fluid = s.particles.fluid_count;
    const double reach = 2.0 * s.kernel.cutoff();  // neighbours whose d_i k's move changes, with margin
    const double p0_over_n02 = s.boundary_pressure.background_over_d2;
    double u = 0.0;
    for (std::size_t i = 0; i < fluid; ++i)
      if (s.box().separation(x[i], x[k]).norm() < reach) u += compression(number_density(i));
    for (std::size_t b = fluid; b < x.size(); ++b) {
      const double r = s.box().separation(x[k], x[b]).norm();
      if (r < s.kernel.cutoff()) u += p0_over_n02 * s.kernel.value(r);
    }
    return u;
  }
  [[nodiscard]] Vec3 minus_gradient(std::size_t k, double h) {
    Vec3 f;
    const Vec3 at = x[k];
    for (int a = 0; a < 3; ++a) {
      x[k][a] = at[a] + h;
      const double up = local_energy(k);
      x[k][a] = at[a] - h;
      const double down = local_energy(k);
      x[k][a] = at[a];
      f[a] = -(up - down) / (2.0 * h);
    }
    return f;
  }
};

struct Mismatch {
  double largest = 0.0;  // |F_pass − (−∇U)| over the particles checked
  double scale = 0.0;    // the largest |(P(d_L)/d_L²) Σ_b W' e| among them: the boundary term's size
  int checked = 0;
};

Mismatch check(const std::string& form) {
  Simulation sim(parse_scene_text(scene(form)));
  sim.refresh();
  const System& s = sim.system();
  const Particles& p = s.particles;
  BruteForceEnergy energy{s, p.position};
  const double m = s.equation_of_state.particle_mass, h = 1e-6 * s.spec.dx;
  const double p0_over_n02 = s.boundary_pressure.background_over_d2;
  const Vec3 centre = s.spheres->centre[0];
  Mismatch out;
  for (std::size_t k = 0; k < p.fluid_count; ++k) {
    const double to_wall = std::min(p.position[k].z(), s.box().length.z() - p.position[k].z());
    const double to_sphere = s.box().separation(p.position[k], centre).norm() - s.spheres->radius;
    if (to_wall > 0.5 * s.spec.dx && to_sphere > 0.5 * s.spec.dx) continue;  // the first layers only
    if (k % 3 != 0) continue;  // a third of them: enough, and quick
    const Vec3 pass = m * p.acceleration[k];
    out.largest = std::max(out.largest, (pass - energy.minus_gradient(k, h)).norm());
    Vec3 boundary = Vec3::Zero();
    for (std::size_t b = p.fluid_count; b < p.size(); ++b) {
      const Vec3 r = s.box().separation(p.position[k], p.position[b]);
      if (r.norm() < s.kernel.cutoff()) boundary -= p0_over_n02 * s.kernel.derivative(r.norm()) * r / r.norm();
    }
    out.scale = std::max(out.scale, boundary.norm());
    ++out.checked;
  }
  return out;
}

TEST(BoundaryPressure, BackgroundFormIsTheGradientOfTheCompressionAndBoundaryEnergy) {
  const Mismatch m = check("background");
  ASSERT_GT(m.checked, 20);
  ASSERT_GT(m.scale, 0.0);
  // Central differences at h = 1e-6 dx: truncation ~ h² U''' and round-off ~ ε U/h, both
  // below 1e-6 of the boundary term.
  EXPECT_LT(m.largest, 1e-6 * m.scale) << m.largest << " against " << m.scale;
}

TEST(BoundaryPressure, MirroredFormIsNotAGradient) {
  const Mismatch m = check("mirrored");
  ASSERT_GT(m.checked, 20);
  // The mirror's excess (P_i/d_i² − P(d_L)/d_L²) Σ_b W' e: a disorder of 0.3 dx moves d_i by
  // per cents, so P_i − P(d_L) = c_s² m (d_i − d_L) is of the order of P0 itself.
  EXPECT_GT(m.largest, 1e-2 * m.scale) << m.largest << " against " << m.scale;
}

TEST(BoundaryPressure, TheSceneSaysWhichFormAndTheDefaultIsBackground) {
  const std::string plain = R"({"box": [3.2, 3.2, 3.2], "dx": 0.4,
      "fluid": {"density": 1, "solvent_viscosity": 1, "sound_speed": 10}, "run": {"time": 0.01}})";
  EXPECT_EQ(parse_scene_text(plain).numerics.boundary_pressure, BoundaryPressureForm::background);
  EXPECT_EQ(parse_scene_text(scene("mirrored")).numerics.boundary_pressure, BoundaryPressureForm::mirrored);
  try {
    (void)parse_scene_text(scene("both"));
    FAIL() << "an unknown form was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("numerics.boundary_pressure"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vesph
