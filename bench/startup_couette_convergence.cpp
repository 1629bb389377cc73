// Error against run time for the Oldroyd-B start-up Couette flow at De = 1
// (β = 0.2, E = λη_t/ρL² = 0.5, the elastic-overshoot case of the tests): for
// each resolution and Δt safety factor, the largest layer error of velocity and
// polymer shear stress against the independent 1-D solver over the times
// t = 0.3, 0.6, 1.2, 2.5, and the error of the wall shear stress at the end,
// with the wall time of the run. Writes OUT.h5 and OUT.md.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "engine/io/atomic_file.hpp"
#include "engine/io/hdf5_writer.hpp"
#include "engine/run/simulation.hpp"
#include "tests/engine/scene_helpers.hpp"
#include "studies/reference/couette_startup_1d.hpp"

int main(int argc, char** argv) {
  CLI::App app{"start-up Couette error against run time"};
  std::string out = "results/convergence/startup_couette_de1";
  std::vector<int> layers = {10, 15, 20, 25};
  std::vector<double> safeties = {1.0, 0.5};
  app.add_option("--out", out, "output path without extension");
  app.add_option("--layers", layers, "fluid layers across the gap (L/dx)");
  app.add_option("--safety", safeties, "time-step safety factors");
  CLI11_PARSE(app, argc, argv);

  struct Row {
    double layers, dx, safety, time_step, steps, particles, wall_seconds, velocity_error, stress_error,
        wall_stress_error;
  };
  std::vector<Row> rows;
  for (int n : layers)
    for (double safety : safeties) {
      vesph::test::CouetteCase c;
      c.dx = 1.0 / n;
      c.solvent_viscosity = 0.2;
      c.polymer_viscosity = 0.8;
      c.relaxation_time = 0.5;
      c.shear_rate = 2.0;
      c.sound_speed = 20.0;
      c.time_step_safety = safety;
      c.duration = 2.5;
      c.average_from = 2.0;
      const auto start = std::chrono::steady_clock::now();
      vesph::Simulation sim(c.spec());
      vesph::reference::CouetteStartup1D ref(c.length, c.wall_speed(), c.density, c.solvent_viscosity,
                                             c.polymer_viscosity, c.relaxation_time, 400);
      const double g = c.polymer_viscosity / c.relaxation_time;
      double u_err = 0.0, tau_err = 0.0;
      for (double t : {0.3, 0.6, 1.2, 2.5}) {
        sim.advance(std::llround((t - sim.system().time) / sim.time_step()));
        const vesph::System& s = sim.system();
        ref.advance_to(s.time);
        const auto u = vesph::test::layer_average(s, [&](std::size_t i) { return s.particles.velocity[i].x(); });
        const auto tau =
            vesph::test::layer_average(s, [&](std::size_t i) { return g * s.particles.conformation[i](0, 2); });
        for (std::size_t k = 0; k < u.size(); ++k) {
          const double z = vesph::test::layer_height(s, static_cast<int>(k));
          u_err = std::max(u_err, std::abs(u[k] - ref.velocity(z)) / c.wall_speed());
          tau_err = std::max(tau_err, std::abs(tau[k] - ref.polymer_shear_stress(z)) /
                                          (c.polymer_viscosity * c.shear_rate));
        }
      }
      const auto& f = sim.wall_forces();
      const double area = sim.system().box().length.x() * sim.system().box().length.y();
      const double wall_stress = 0.5 * (f.top.x() - f.bottom.x()) / area;
      const double wall_err = std::abs(wall_stress / ref.wall_shear_stress() - 1.0);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      rows.push_back({double(n), c.dx, safety, sim.time_step(), double(sim.system().step),
                      double(sim.system().particles.fluid_count), seconds, u_err, tau_err, wall_err});
      std::printf("L/dx %3d safety %.2f: dt %.3g, %6.0f steps, %5.1f s, velocity error %.4f V, stress error %.4f, "
                  "wall stress error %.4f\n",
                  n, safety, sim.time_step(), double(sim.system().step), seconds, u_err, tau_err, wall_err);
    }

  vesph::write_atomically(out + ".h5", [&](const std::string& tmp) {
    vesph::Hdf5Writer h5(tmp);
    h5.group("/runs");
    auto column = [&](auto member) {
      std::vector<double> v;
      for (const auto& r : rows) v.push_back(r.*member);
      return v;
    };
    const std::size_t n = rows.size();
    h5.dataset("/runs/layers", column(&Row::layers), {n});
    h5.dataset("/runs/dx", column(&Row::dx), {n});
    h5.dataset("/runs/time_step_safety", column(&Row::safety), {n});
    h5.dataset("/runs/time_step", column(&Row::time_step), {n});
    h5.dataset("/runs/steps", column(&Row::steps), {n});
    h5.dataset("/runs/fluid_particles", column(&Row::particles), {n});
    h5.dataset("/runs/wall_seconds", column(&Row::wall_seconds), {n});
    h5.dataset("/runs/velocity_error", column(&Row::velocity_error), {n});
    h5.dataset("/runs/polymer_stress_error", column(&Row::stress_error), {n});
    h5.dataset("/runs/wall_stress_error", column(&Row::wall_stress_error), {n});
    h5.attribute("/runs", "description",
                 "Oldroyd-B start-up Couette, De = 1, beta = 0.2, vs 1-D finite differences; errors are max over "
                 "layers and t = 0.3, 0.6, 1.2, 2.5, relative to V (velocity) and eta_p*gamma (stress); wall stress "
                 "relative at t = 2.5");
  });
  std::string md =
      "| L/dx | Δt safety | Δt | steps | fluid particles | wall s | velocity error / V | polymer stress error / "
      "η_pγ̇ | wall stress error |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    char line[256];
    std::snprintf(line, sizeof line, "| %.0f | %.2f | %.3g | %.0f | %.0f | %.1f | %.4f | %.4f | %.4f |\n", r.layers,
                  r.safety, r.time_step, r.steps, r.particles, r.wall_seconds, r.velocity_error, r.stress_error,
                  r.wall_stress_error);
    md += line;
  }
  vesph::write_text_atomically(out + ".md", md);
  return 0;
}
