// Whole-step timing of a run decomposed into slabs over MPI ranks against the same scene
// whole on one process (VESPH_MPI builds). Under `mpirun -np R` it steps the scene on R
// ranks; run without mpirun (or with one rank) and --threads T it steps it whole. Prints
// seconds per step, per particle-step and core, the share of the step each rank spent in
// its exchanges and reductions (waiting included), and the bytes each rank sent per step.
//
//   slab_domain_timing --side 46 --steps 30 --threads 2          (one process, two threads)
//   mpirun -np 2 slab_domain_timing --side 46 --steps 30         (two ranks, one thread each)
#include <mpi.h>
#include <tbb/global_control.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "engine/parallel/mpi_transport.hpp"
#include "engine/parallel/slab_domain.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_spec.hpp"

namespace {

// A cube of side³ fluid particles (dx = 1, cutoff 4 dx) of the paper's Oldroyd-B matrix
// (η_s = 5.75, η_p = 2.71, De 1, log scheme) sheared between walls.
std::string scene(int side) {
  const double l = side;
  return R"({"box": [)" + std::to_string(l) + ", " + std::to_string(l) + ", " + std::to_string(l) +
         R"(], "dx": 1.0, "fluid": {"density": 1.0, "solvent_viscosity": 5.75, "sound_speed": )" +
         std::to_string(0.1 * l) + R"(, "polymer": {"viscosity": 2.71, "deborah": 1.0}},
         "shear_rate": 0.01, "initial_velocity": "couette", "numerics": {"conformation": "log", "background_pressure_form": "momentum"},
         "run": {"strain": 1.0}})";
}

}  // namespace

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int ranks = 1, rank = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  CLI::App app("whole-step timing of a slab-decomposed run");
  int side = 46, steps = 30, threads = 1;
  app.add_option("--side", side, "particles along each edge (the box holds side³ fluid particles)")->check(CLI::Range(12, 400));
  app.add_option("--steps", steps, "steps timed (after one untimed step)")->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "TBB threads per rank")->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    MPI_Finalize();
    return code;
  }
  const tbb::global_control control(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  const vesph::SceneSpec spec = vesph::parse_scene_text(scene(side));
  vesph::Simulation sim = ranks > 1 ? vesph::Simulation(spec, vesph::mpi_world_transport()) : vesph::Simulation(spec);
  sim.advance(1);
  vesph::SlabDomain* domain = sim.system().domain.get();
  const double comm_before = domain ? domain->communication_seconds() : 0.0;
  const std::size_t bytes_before = domain ? domain->bytes_sent() : 0;
  const std::size_t builds_before = sim.system().neighbours.builds();
  MPI_Barrier(MPI_COMM_WORLD);
  const auto start = std::chrono::steady_clock::now();
  sim.advance(steps);
  MPI_Barrier(MPI_COMM_WORLD);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double comm = domain ? domain->communication_seconds() - comm_before : 0.0;
  const double bytes = domain ? static_cast<double>(domain->bytes_sent() - bytes_before) : 0.0;
  double comm_most = 0.0, comm_least = 0.0, bytes_most = 0.0;
  MPI_Allreduce(&comm, &comm_most, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(&comm, &comm_least, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(&bytes, &bytes_most, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  unsigned long long ghosts = sim.system().particles.ghost_fluid_count, ghosts_most = 0;
  MPI_Allreduce(&ghosts, &ghosts_most, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
  if (rank == 0) {
    const double particles = static_cast<double>(side) * side * side;
    const double per_step = seconds / steps;
    std::printf("ranks %d x threads %d, %.0f fluid particles, %d steps (%zu list rebuilds)\n", ranks, threads, particles,
                steps, sim.system().neighbours.builds() - builds_before);
    std::printf("  %.4f s per step, %.0f ns per particle-step and core\n", per_step,
                per_step * ranks * threads / particles * 1e9);
    if (domain)
      std::printf("  communication %.1f-%.1f %% of the step; %.2f MB sent per step by the busiest rank; at most %llu "
                  "ghosts on a rank (%.1f %% of its own fluid)\n",
                  100.0 * comm_least / seconds, 100.0 * comm_most / seconds, bytes_most / steps / 1e6, ghosts_most,
                  100.0 * static_cast<double>(ghosts_most) * ranks / particles);
  }
  MPI_Finalize();
  return 0;
}
