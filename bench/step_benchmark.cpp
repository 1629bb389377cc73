// Cost of one full step (velocity Verlet: two pair passes, kicks, checks) for a
// fully periodic fluid box with cutoff 4dx (≈ 268 neighbours), Newtonian and
// Oldroyd-B, at 1 and 2 threads and 10⁴–10⁶ particles.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "engine/run/simulation.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/step/density_phase.hpp"
#include "engine/step/force_phase.hpp"
#include "engine/step/velocity_verlet.hpp"
#include "engine/neighbour/partner_traversal.hpp"

namespace {

// The benchmarks' `polymer` argument: the matrix, and for Oldroyd-B its conformation scheme.
enum Matrix : int { newtonian = 0, oldroyd_b_direct = 1, oldroyd_b_log = 2 };

const char* label_of(int matrix) {
  return matrix == newtonian ? "Newtonian" : matrix == oldroyd_b_direct ? "Oldroyd-B" : "Oldroyd-B, log";
}

vesph::SceneSpec periodic_box(int side, int matrix) {
  const double dx = 0.1, l = side * dx;
  const std::string L = std::to_string(l);
  const std::string scheme = matrix == oldroyd_b_log ? "log" : "direct";
  return vesph::parse_scene_text(
      "{\"box\": [" + L + ", " + L + ", " + L + "], \"dx\": 0.1, \"cutoff\": 0.4, \"boundaries\": \"periodic\"," +
      "\"fluid\": {\"density\": 1.0, \"solvent_viscosity\": 1.0, \"sound_speed\": 10.0" +
      (matrix != newtonian ? ", \"polymer\": {\"viscosity\": 0.5, \"relaxation_time\": 1.0}" : "") + "}," +
      "\"numerics\": {\"background_pressure_form\": \"momentum\", \"conformation\": \"" + scheme + "\"}, \"run\": {\"time\": 1.0}}");
}

// Unique pairs (i < j counted once) within the cutoff, as a half-list code counts them.
double pairs_within_cutoff(const vesph::System& s) {
  const double rc2 = s.spec.cutoff * s.spec.cutoff;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.particles.fluid_count; ++i)
    vesph::for_each_partner(s.neighbours, s.particles.position.data(), i, rc2,
                            [&](std::uint32_t, const vesph::Vec3&, double) { ++n; });
  return 0.5 * static_cast<double>(n);
}

void full_step(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const int matrix = static_cast<int>(state.range(2));
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, threads);
  vesph::Simulation sim(periodic_box(side, matrix));
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (auto& v : sim.system().particles.velocity) v = vesph::Vec3(noise(rng), noise(rng), noise(rng));
  sim.refresh();
  sim.advance(2);  // warm caches and the neighbour list
  const std::size_t builds_before = sim.system().neighbours.builds(), prunes_before = sim.system().pruned.prunes;
  for (auto _ : state) sim.advance(1);
  const std::size_t builds = sim.system().neighbours.builds() - builds_before;
  const std::size_t prunes = sim.system().pruned.prunes - prunes_before;
  const double n = static_cast<double>(sim.system().particles.fluid_count);
  const double pairs = pairs_within_cutoff(sim.system());
  state.counters["particles"] = n;
  state.counters["neighbours"] = 2.0 * pairs / n;
  state.counters["ns_per_particle_step"] =
      benchmark::Counter(n * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["pair_interactions_per_s"] =
      benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps_per_list_build"] =
      builds == 0 ? 0.0 : static_cast<double>(state.iterations()) / static_cast<double>(builds);
  // The density pass's prunes (a list build prunes too): steps per full pass over the list.
  state.counters["steps_per_density_prune"] =
      prunes == 0 ? 0.0 : static_cast<double>(state.iterations()) / static_cast<double>(prunes);
  state.counters["bytes_per_particle"] = static_cast<double>(sim.system().particles.bytes()) / n;
  state.counters["list_bytes_per_particle"] =
      static_cast<double>(sim.system().neighbours.bytes() + sim.system().pruned.bytes()) / n;
  state.SetLabel(label_of(matrix));
}

// The pieces of a step on their own (one thread, 97 336 particles, and 10⁶ for the pair
// passes, where the per-particle cost grows with the size): the density pass
// over the whole list (as when it prunes) and over its pruned copy (between prunes), the
// force pass (+ κ for Oldroyd-B), a neighbour-list build, a whole refresh at a
// rebuild (wrap, the spatial order, the list; the particles already in order, as after
// a few steps) and the renumbering of every fluid array by a random permutation, each
// per fluid particle, so that a change to one is measured without the others' noise.
enum class Piece { density, density_between_prunes, forces, neighbour_build, neighbour_refresh, fluid_reorder };

void step_piece(benchmark::State& state, Piece piece) {
  const int side = static_cast<int>(state.range(0));
  const int matrix = static_cast<int>(state.range(1));
  tbb::global_control cap(tbb::global_control::max_allowed_parallelism, 1);
  vesph::Simulation sim(periodic_box(side, matrix));
  sim.refresh();
  vesph::System& s = sim.system();
  std::vector<std::uint32_t> shuffled(s.particles.fluid_count);
  std::iota(shuffled.begin(), shuffled.end(), 0u);
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(2));
  for (auto _ : state) {
    switch (piece) {
      case Piece::density:  // over the whole list, pruning as at a list build
        s.pruned.kept.list_build = 0;
        vesph::compute_number_density(s);
        break;
      case Piece::density_between_prunes: vesph::compute_number_density(s); break;  // the pruned copy
      case Piece::forces: benchmark::DoNotOptimize(vesph::compute_forces(s)); break;
      case Piece::neighbour_build: vesph::build_neighbour_list(s, s.particles.position); break;
      case Piece::neighbour_refresh: vesph::VelocityVerlet::refresh_neighbours(s); break;
      case Piece::fluid_reorder: vesph::reorder_fluid(s.particles, shuffled); break;
    }
  }
  const double n = static_cast<double>(s.particles.fluid_count);
  state.counters["ns_per_particle"] =
      benchmark::Counter(n * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["list_entries_per_particle"] = static_cast<double>(s.neighbours.entry_count()) / n;
  state.counters["pair_evaluations_per_particle"] = static_cast<double>(s.neighbours.pair_evaluations()) / n;
  // Between prunes both passes evaluate the entries of the pruned copy (pruned_entries.hpp).
  std::size_t pruned = 0;
  for (std::size_t c = 0; c < s.neighbours.cluster_count(); ++c) pruned += s.pruned.kept.fluid[c] + s.pruned.kept.boundary[c];
  state.counters["pass_evaluations_per_particle"] =
      static_cast<double>(pruned * vesph::NeighbourList::cluster_width) / n;
  // Mutual pairs: the fluid entries listed as mutual, and as mirrored (which no pass reads).
  std::size_t fluid = 0, mutual = 0, mirrored = 0;
  for (std::size_t c = 0; c < s.neighbours.cluster_count(); ++c) {
    fluid += s.neighbours.boundary_begin(c) - s.neighbours.cluster_begin(c);
    mutual += s.neighbours.mirrored_begin(c) - s.neighbours.mutual_begin(c);
    mirrored += s.neighbours.boundary_begin(c) - s.neighbours.mirrored_begin(c);
  }
  state.counters["mutual_entries"] = static_cast<double>(mutual) / static_cast<double>(fluid);
  state.counters["mirrored_entries"] = static_cast<double>(mirrored) / static_cast<double>(fluid);
  state.SetLabel(label_of(matrix));
}
// (side, polymer) for each piece.
void pieces_at(benchmark::internal::Benchmark* b, std::vector<std::vector<int64_t>> side_matrix) {
  b->ArgNames({"side", "polymer"})->Unit(benchmark::kMillisecond);
  for (const auto& args : side_matrix) b->Args(args);
}
const std::vector<std::vector<int64_t>> pair_pass_sizes{{46, 0}, {46, 1}, {100, 0}};
BENCHMARK_CAPTURE(step_piece, density, Piece::density)->Apply([](auto* b) { pieces_at(b, pair_pass_sizes); });
BENCHMARK_CAPTURE(step_piece, density_between_prunes, Piece::density_between_prunes)
    ->Apply([](auto* b) { pieces_at(b, {{46, 0}, {100, 0}}); });
BENCHMARK_CAPTURE(step_piece, forces, Piece::forces)->Apply([](auto* b) { pieces_at(b, pair_pass_sizes); });
BENCHMARK_CAPTURE(step_piece, neighbour_build, Piece::neighbour_build)->Apply([](auto* b) { pieces_at(b, {{46, 0}}); });
BENCHMARK_CAPTURE(step_piece, neighbour_refresh, Piece::neighbour_refresh)
    ->Apply([](auto* b) { pieces_at(b, {{46, 0}}); });
BENCHMARK_CAPTURE(step_piece, fluid_reorder, Piece::fluid_reorder)
    ->Apply([](auto* b) { pieces_at(b, {{46, 0}, {46, 1}, {46, 2}}); });

BENCHMARK(full_step)
    ->ArgNames({"side", "threads", "polymer"})
    ->ArgsProduct({{22, 46}, {1, 2}, {newtonian, oldroyd_b_direct, oldroyd_b_log}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(full_step)
    ->ArgNames({"side", "threads", "polymer"})
    ->ArgsProduct({{100}, {2}, {0, 1}})
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
