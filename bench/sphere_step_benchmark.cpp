// Cost of one full step of sheared, wall-bounded scenes with and without
// spheres: the paper's single-sphere box (4.8 × 3.6 × 4.8, a = 1, dx = 0.2) with
// 0 and 1 sphere, and a 9.6 × 9.6 × 9.6 box with 0 … 64 spheres on a lattice, to
// show what spheres cost per step and how that grows with their number; the φ = 0.3
// scene also without the pairs between bodies' boundary particles, to show what they cost.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <string>

#include "engine/run/simulation.hpp"

namespace {

vesph::SceneSpec scene(double side_xz, double side_y, int spheres, bool body_pairs) {
  auto num = [](double v) { return std::to_string(v); };
  std::string json = "{\"box\": [" + num(side_xz) + ", " + num(side_y) + ", " + num(side_xz) +
                     "], \"dx\": 0.2, \"fluid\": {\"density\": 1, \"solvent_viscosity\": 5.75, \"sound_speed\": 40,"
                     " \"polymer\": {\"viscosity\": 2.71, \"deborah\": 1}}, \"shear_rate\": 1.0,"
                     " \"initial_velocity\": \"couette\", \"numerics\": {\"background_pressure_form\": \"momentum\"},"
                     " \"run\": {\"strain\": 1}";
  if (spheres > 0)
    json += ", \"spheres\": {\"radius\": 1, \"count\": " + std::to_string(spheres) +
            ", \"placement\": \"" + (spheres == 1 ? "center" : "lattice") + "\", \"body_pairs\": " +
            (body_pairs ? "true" : "false") + "}";
  return vesph::parse_scene_text(json + "}");
}

void sheared_step(benchmark::State& state) {
  const int spheres = static_cast<int>(state.range(0));
  const bool big = state.range(1) != 0;
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, static_cast<int>(state.range(2)));
  const bool body_pairs = state.range(3) != 0;
  vesph::Simulation sim(big ? scene(9.6, 9.6, spheres, body_pairs) : scene(4.8, 3.6, spheres, body_pairs));
  sim.advance(2);
  for (auto _ : state) sim.advance(1);
  const auto& p = sim.system().particles;
  const double n = static_cast<double>(p.fluid_count);
  state.counters["fluid_particles"] = n;
  state.counters["sphere_boundary_particles"] = static_cast<double>(p.sphere_boundary_count);
  state.counters["ns_per_fluid_particle_step"] =
      benchmark::Counter(n * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  const double sphere_bytes = sim.system().spheres ? static_cast<double>(sim.system().spheres->bytes()) : 0.0;
  state.counters["bytes_per_fluid_particle"] = (static_cast<double>(p.bytes()) + sphere_bytes) / n;
  state.counters["sphere_bytes"] = sphere_bytes;
}

BENCHMARK(sheared_step)
    ->ArgNames({"spheres", "big_box", "threads", "body_pairs"})
    ->Args({0, 0, 2, 1})->Args({1, 0, 2, 1})->Args({0, 0, 1, 1})->Args({1, 0, 1, 1})
    ->Args({0, 1, 2, 1})->Args({1, 1, 2, 1})->Args({8, 1, 2, 1})->Args({27, 1, 2, 1})->Args({64, 1, 2, 1})
    ->Args({64, 1, 2, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
