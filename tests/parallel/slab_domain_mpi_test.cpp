// A run decomposed into slabs over the ranks of MPI_COMM_WORLD (mpirun -np 1, 2, 3, 4)
// against the same scene stepped whole in this process, which every rank also runs.
// One rank must give the whole box's bits exactly (the decomposition adds nothing but
// its exchanges); more ranks add each particle's partners and the spheres' and walls'
// reactions in other orders, so they agree to round-off: 1e-12 relative after 50 steps,
// where a missed or doubled partner, a stale ghost or a lost migrant moves a particle's
// velocity by 1e-3 or more of the wall speed within one step. Three and four ranks
// matter: with two, both neighbours of a slab are the same rank, and with three every
// rank neighbours every other.
#include <gtest/gtest.h>
#include <mpi.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "engine/run/checkpoint.hpp"
#include "engine/io/write_error.hpp"
#include "engine/parallel/agreed_error.hpp"
#include "engine/parallel/mpi_transport.hpp"
#include "engine/parallel/slab_domain.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/core/instability_error.hpp"

namespace vesph {
namespace {

int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// What a run is compared by: every step's sphere state and wall forces, and the fluid
// at the end in stable-id order.
struct Record {
  std::vector<double> spheres;  // per step: X, V, Ω of each sphere
  std::vector<double> walls;    // per step: bottom and top wall force
  std::vector<Vec3> position, velocity;
  std::vector<Mat3> conformation;
  std::size_t rebuilds = 0, fluid = 0, ghosts = 0;
};

void append_vectors(std::vector<double>& out, const std::vector<Vec3>& v) {
  for (const Vec3& x : v) out.insert(out.end(), x.data(), x.data() + 3);
}

Record run(const SceneSpec& spec, int steps, bool decomposed) {
  Simulation sim = decomposed ? Simulation(spec, mpi_world_transport()) : Simulation(spec);
  Record r;
  for (int k = 0; k < steps; ++k) {
    sim.advance(1);
    const System& s = sim.system();
    if (s.spheres) {
      append_vectors(r.spheres, s.spheres->centre);
      append_vectors(r.spheres, s.spheres->velocity);
      append_vectors(r.spheres, s.spheres->spin);
    }
    append_vectors(r.walls, {sim.wall_forces().bottom, sim.wall_forces().top});
  }
  System& s = sim.system();
  r.rebuilds = s.neighbours.builds();
  r.fluid = s.particles.fluid_count;
  r.ghosts = s.particles.ghost_fluid_count;
  const Particles whole = decomposed ? s.domain->gather_fluid(s.particles) : s.particles;
  const std::vector<std::size_t> slot = slot_of_id(whole);
  for (std::size_t id = 0; id < whole.fluid_count; ++id) {
    r.position.push_back(whole.position[slot[id]]);
    r.velocity.push_back(whole.velocity[slot[id]]);
    if (whole.has_polymer()) r.conformation.push_back(whole.conformation[slot[id]]);
  }
  return r;
}

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

// The measured differences, for the record (rank 0 prints them).
void report(const char* what, double difference) {
  if (world_rank() == 0) std::printf("  %d ranks, %s: %.3g relative\n", world_size(), what, difference);
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool same_bits(const Record& a, const Record& b) {
  return same_bits(a.spheres, b.spheres) && same_bits(a.walls, b.walls) && same_bits(a.position, b.position) &&
         same_bits(a.velocity, b.velocity) && same_bits(a.conformation, b.conformation);
}

// Largest difference relative to the largest magnitude of the reference.
template <class T>
double relative_difference(const std::vector<T>& got, const std::vector<T>& want, const char* what = nullptr) {
  EXPECT_EQ(got.size(), want.size());
  double diff = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < std::min(got.size(), want.size()); ++k) {
    if constexpr (std::is_same_v<T, double>) {
      diff = std::max(diff, std::abs(got[k] - want[k]));
      scale = std::max(scale, std::abs(want[k]));
    } else {
      diff = std::max(diff, (got[k] - want[k]).cwiseAbs().maxCoeff());
      scale = std::max(scale, want[k].cwiseAbs().maxCoeff());
    }
  }
  const double relative = scale > 0.0 ? diff / scale : diff;
  if (what) report(what, relative);
  return relative;
}

// The paper's matrix (η_s = 5.75, η_p = 2.71, De = 1, log scheme) between walls, a
// = 1 spheres at dx = 0.4 (cutoff 1.6, skin 0.16: L_y = 8 gives slabs of 2.0 at four
// ranks, thicker than the reach 1.76). Sphere 0 straddles y = 4 (a face of two and of
// four slabs), sphere 1 y = 8/3 (a face of three). At four ranks a slab's two
// neighbours are not each other's, so a ghost sent to a non-neighbour would show.
SceneSpec walled_oldroyd_b() {
  return parse_scene_text(R"({
    "box": [4.8, 8.0, 4.8], "dx": 0.4,
    "fluid": {"density": 1.0, "solvent_viscosity": 5.75, "sound_speed": 20.3,
              "polymer": {"viscosity": 2.71, "deborah": 1.0}},
    "shear_rate": 1.692, "initial_velocity": "couette",
    "spheres": {"radius": 1.0, "placement": "explicit", "positions": [[1.2, 4.0, 2.4], [3.6, 2.6667, 2.4]]},
    "numerics": {"conformation": "log", "background_pressure_form": "momentum"},
    "run": {"strain": 1.0, "sample_every_strain": 0.1}})");
}

// A Newtonian box between walls at rest, and a sphere carried across the periodic face y
// = L_y = 0 at a prescribed velocity (the slabs of rank 0 and the last rank meet there):
// the sphere wraps at a rebuild, and the fluid it pushes migrates across that face.
SceneSpec sphere_crossing_the_periodic_face() {
  return parse_scene_text(R"({
    "box": [4.8, 8.0, 4.8], "dx": 0.4,
    "fluid": {"density": 1.0, "solvent_viscosity": 1.0, "sound_speed": 20.0},
    "shear_rate": 0.0,
    "spheres": {"radius": 1.0, "placement": "explicit", "positions": [[2.4, 7.85, 2.4]],
                "motion": "translating", "velocities": [[0.0, 1.5, 0.0]]},
    "run": {"time": 1.0, "sample_every_time": 0.1}})");
}

constexpr int kSteps = 50;

TEST(SlabDomain, WalledOldroydBWithSpheresMatchesTheWholeBox) {
  const SceneSpec spec = walled_oldroyd_b();
  const Record whole = run(spec, kSteps, false);
  const Record slabs = run(spec, kSteps, true);
  EXPECT_GT(slabs.rebuilds, 1u);
  if (world_size() == 1) {
    EXPECT_TRUE(same_bits(slabs, whole)) << "one rank must give the whole box's bits";
    EXPECT_EQ(slabs.ghosts, 0u);
  } else {
    EXPECT_GT(slabs.ghosts, 0u);
    EXPECT_LT(slabs.fluid, whole.fluid);
  }
  EXPECT_LE(relative_difference(slabs.position, whole.position, "position"), 1e-12);
  EXPECT_LE(relative_difference(slabs.velocity, whole.velocity, "velocity"), 1e-12);
  EXPECT_LE(relative_difference(slabs.conformation, whole.conformation, "conformation"), 1e-12);
  EXPECT_LE(relative_difference(slabs.spheres, whole.spheres, "spheres"), 1e-12);
  EXPECT_LE(relative_difference(slabs.walls, whole.walls, "walls"), 1e-12);
  EXPECT_GT(relative_difference(whole.velocity, run(spec, 0, false).velocity), 1e-3) << "the run must move the fluid";
}

TEST(SlabDomain, SphereCrossingThePeriodicFaceMatchesTheWholeBox) {
  const SceneSpec spec = sphere_crossing_the_periodic_face();
  const Record whole = run(spec, kSteps, false);
  const Record slabs = run(spec, kSteps, true);
  ASSERT_FALSE(whole.spheres.empty());
  const double start_y = spec.spheres->positions[0].y();
  const double end_y = whole.spheres[whole.spheres.size() - 9 + 1];  // the last step's centre
  EXPECT_LT(end_y, start_y) << "the sphere must have wrapped through y = L_y during the run";
  if (world_size() == 1) {
    EXPECT_TRUE(same_bits(slabs, whole));
  }
  EXPECT_LE(relative_difference(slabs.position, whole.position, "position"), 1e-12);
  EXPECT_LE(relative_difference(slabs.velocity, whole.velocity, "velocity"), 1e-12);
  EXPECT_LE(relative_difference(slabs.spheres, whole.spheres, "spheres"), 1e-12);
  EXPECT_LE(relative_difference(slabs.walls, whole.walls, "walls"), 1e-12);
}

TEST(SlabDomain, TwoRunsOnTheSameRanksAreBitIdentical) {
  const SceneSpec spec = walled_oldroyd_b();
  EXPECT_TRUE(same_bits(run(spec, kSteps, true), run(spec, kSteps, true)));
}

// The walled scene's whole run with its observers: strain 0.2 in ten samples.
SceneSpec walled_run() {
  SceneSpec spec = walled_oldroyd_b();
  spec.run.duration = 0.2 / spec.shear_rate;
  spec.run.sample_interval = 0.02 / spec.shear_rate;
  spec.run.average_from = 0.0;
  return spec;
}

// Every column of a run's time series against the whole box's, each relative to the
// largest magnitude in that column; the worst reported.
void expect_same_series(const RunResult& got, const RunResult& want, double tolerance, const std::string& what) {
  ASSERT_EQ(got.series.names(), want.series.names());
  double worst = 0.0;
  std::string worst_column;
  for (const std::string& name : want.series.names()) {
    const double d = relative_difference(got.series.column(name), want.series.column(name));
    if (d > worst || worst_column.empty()) worst = d, worst_column = name;
    EXPECT_LE(d, tolerance) << name;
  }
  report((what + ", worst column " + worst_column).c_str(), worst);
}

TEST(SlabDomain, RunObserversMatchTheWholeBox) {
  const SceneSpec spec = walled_run();
  const RunResult whole = Simulation(spec).run();
  const RunResult slabs = Simulation(spec, mpi_world_transport()).run();
  EXPECT_EQ(slabs.fluid_particles, whole.fluid_particles);
  EXPECT_EQ(slabs.particles, whole.particles);
  expect_same_series(slabs, whole, world_size() == 1 ? 0.0 : 1e-12, "series");
  // All-gathers split into rounds of 1 000 bytes (as 2 GiB ones are): the same bits, and the
  // gathered fluid the same.
  Simulation split(spec, mpi_world_transport(1000));
  const RunResult in_rounds = split.run();
  expect_same_series(in_rounds, slabs, 0.0, "all-gathers in rounds of 1000 bytes");
  Simulation plain(spec, mpi_world_transport());
  (void)plain.run();
  const Particles a = split.system().domain->gather_fluid(split.system().particles);
  const Particles b = plain.system().domain->gather_fluid(plain.system().particles);
  EXPECT_TRUE(same_bits(a.position, b.position) && same_bits(a.velocity, b.velocity) &&
              same_bits(a.conformation, b.conformation) && same_bits(a.fluid_id, b.fluid_id));
  // Gathered to rank 0 alone (checkpoints, outputs), in rounds too: the same there, nothing elsewhere.
  const Particles c = split.system().domain->gather_fluid(split.system().particles, SlabDomain::GatherOrder::stable_id,
                                                          SlabDomain::GatherTo::rank_zero);
  if (world_rank() == 0) {
    EXPECT_TRUE(same_bits(c.position, b.position) && same_bits(c.velocity, b.velocity) &&
                same_bits(c.conformation, b.conformation) && same_bits(c.fluid_id, b.fluid_id));
  } else {
    EXPECT_EQ(c.fluid_count, 0u);
  }
}

// The transport form (docs/model.md §10.4) decomposed: the shift reads a ghost's 1/d, and
// its corrections the ghosts' v and c a half kick after their last exchange, and the energy
// budget's density change their δx. A stale ghost velocity moves its partner's correction
// by the kick, a missed δx the shift's power by a partner's share; either is far above
// round-off.
TEST(SlabDomain, TransportFormMatchesTheWholeBox) {
  SceneSpec spec = walled_oldroyd_b();
  spec.numerics.background_pressure_form = BackgroundPressureForm::transport;
  const Record whole = run(spec, kSteps, false);
  const Record slabs = run(spec, kSteps, true);
  if (world_size() == 1) {
    EXPECT_TRUE(same_bits(slabs, whole)) << "one rank must give the whole box's bits";
  }
  EXPECT_LE(relative_difference(slabs.position, whole.position, "transport form, position"), 1e-12);
  EXPECT_LE(relative_difference(slabs.velocity, whole.velocity, "transport form, velocity"), 1e-12);
  EXPECT_LE(relative_difference(slabs.conformation, whole.conformation, "transport form, conformation"), 1e-12);
  EXPECT_LE(relative_difference(slabs.spheres, whole.spheres, "transport form, spheres"), 1e-12);
  EXPECT_LE(relative_difference(slabs.walls, whole.walls, "transport form, walls"), 1e-12);
  EXPECT_GT(relative_difference(whole.position, run(walled_oldroyd_b(), kSteps, false).position), 1e-9)
      << "the transport form must move the particles otherwise than the momentum form";
  // The default: the shift at a rate, no P0 (its factor is the rank's own; the exchanges the same).
  SceneSpec by_rate = spec;
  by_rate.numerics.shift_rate = kDefaultShiftRate;
  by_rate.fluid.reference_density = by_rate.fluid.density;
  const Record whole_rate = run(by_rate, kSteps, false), slabs_rate = run(by_rate, kSteps, true);
  EXPECT_LE(relative_difference(slabs_rate.position, whole_rate.position, "shift rate, position"), 1e-12);
  EXPECT_LE(relative_difference(slabs_rate.velocity, whole_rate.velocity, "shift rate, velocity"), 1e-12);
  EXPECT_LE(relative_difference(slabs_rate.conformation, whole_rate.conformation, "shift rate, conformation"), 1e-12);
  EXPECT_GT(relative_difference(whole_rate.position, whole.position), 1e-9) << "the rate must shift otherwise than P0";

  SceneSpec observed = walled_run();
  observed.numerics.background_pressure_form = BackgroundPressureForm::transport;
  const RunResult whole_run = Simulation(observed).run();
  const RunResult slabs_run = Simulation(observed, mpi_world_transport()).run();
  const std::vector<double>& power = whole_run.series.column("power_shifting");
  double largest_power = 0.0;
  for (const double w : power) largest_power = std::max(largest_power, std::abs(w));
  EXPECT_GT(largest_power, 0.0) << "the shift must do work for the budget's exchange to matter";
  expect_same_series(slabs_run, whole_run, world_size() == 1 ? 0.0 : 1e-12, "transport form, series");
}

// An instability one rank meets (a non-finite velocity in its slab) stops every rank at
// the same step with that rank's error, naming the particle; none waits for the others.
// The velocity is set between two steps, where no step leaves one (the check ends every
// step): drifted and binned at the next list build before the check sees it, it can reach
// other particles within that step, and the check names the lowest id that failed. So the
// particle poisoned is the one of id 0, on whichever rank holds it.
TEST(SlabDomain, InstabilityOnOneRankStopsEveryRankNamingTheParticle) {
  Simulation sim(walled_oldroyd_b(), mpi_world_transport());
  sim.advance(2);
  Particles& p = sim.system().particles;
  const std::uint32_t poisoned = 0;
  int holder = -1;
  for (std::size_t i = 0; i < p.fluid_count; ++i)
    if (p.fluid_id[i] == poisoned) {
      p.velocity[i] = Vec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
      holder = world_rank();
    }
  struct Largest {
    int value;
    Largest& operator+=(const Largest& o) {
      value = std::max(value, o.value);
      return *this;
    }
  };
  ASSERT_GE(reduce_in_rank_order(*sim.system().domain, Largest{holder}).value, 0);  // some rank holds it
  std::string message;
  try {
    sim.advance(1);
  } catch (const InstabilityError& e) {
    message = e.what();
    EXPECT_EQ(e.particle(), poisoned);
    EXPECT_EQ(e.step(), 3);
  }
  EXPECT_NE(message.find("fluid particle " + std::to_string(poisoned)), std::string::npos) << message;
}

// A checkpoint path every rank of this job agrees on (the ranks share mpirun as parent).
std::string checkpoint_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("vesph_slab_" + name + "_" + std::to_string(::getppid()) + "_" + std::to_string(world_size()) + ".bin"))
      .string();
}

// Stops the run (as SIGTERM would) at the given call of stop_requested, which the run polls
// after every step; on rank 0 only, so the ranks must agree on it.
RunControl stopping_after(const std::string& file, int steps) {
  RunControl control;
  control.checkpoint_file = file;
  auto calls = std::make_shared<int>(0);
  control.stop_requested = [calls, steps] { return ++*calls == steps && world_rank() == 0 ? 15 : 0; };
  return control;
}

TEST(SlabDomain, InterruptedRunResumesBitForBitOnAsManyRanks) {
  const SceneSpec spec = walled_run();
  const RunResult uninterrupted = Simulation(spec, mpi_world_transport()).run();
  const std::string file = checkpoint_path("resume");
  ASSERT_GT(uninterrupted.steps, 10);  // stopped inside samples, and between list rebuilds
  if (world_rank() == 0)
    std::printf("  %lld steps, %zu list builds uninterrupted\n", static_cast<long long>(uninterrupted.steps),
                uninterrupted.neighbour_builds);
  for (const int stop : {3, 7, 11, 16}) {
    MPI_Barrier(MPI_COMM_WORLD);
    if (world_rank() == 0) std::filesystem::remove(file);  // the last one's, which a run would resume
    MPI_Barrier(MPI_COMM_WORLD);
    EXPECT_THROW(Simulation(spec, mpi_world_transport()).run(stopping_after(file, stop)), RunInterrupted);
    RunControl resume;
    resume.checkpoint_file = file;
    const RunResult resumed = Simulation(spec, mpi_world_transport()).run(resume);
    EXPECT_GE(resumed.resumed_from_sample, 0);
    expect_same_series(resumed, uninterrupted, 0.0, "resumed after step " + std::to_string(stop) + " on as many ranks");
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (world_rank() == 0) std::filesystem::remove(file);
}

// What one rank meets alone reaches every rank as an AgreedError of its kind, so that every
// rank of a study's partition treats it as one process would (a full disk stops the study,
// a damaged checkpoint is set aside): named by the lowest failing rank.
TEST(SlabDomain, AnErrorOneRankMeetsKeepsItsKindOnEveryRank) {
  const std::shared_ptr<RankTransport> ranks = mpi_world_transport();
  const int last = world_size() - 1;
  struct Case {
    const char* name;
    void (*raise)();
    AgreedError::Kind kind;
  };
  const Case cases[] = {
      {"write", [] { throw WriteError("out/run.h5", ENOSPC); }, AgreedError::Kind::write},
      {"damaged checkpoint", [] { throw DamagedCheckpoint("checkpoint.bin: CRC mismatch"); },
       AgreedError::Kind::damaged_checkpoint},
      {"other", [] { throw std::runtime_error("no such key"); }, AgreedError::Kind::error},
  };
  for (const Case& c : cases) {
    RankFailure failure;
    try {
      if (world_rank() == last) c.raise();
    } catch (const std::exception& e) {
      failure = RankFailure::of(e);
    }
    try {
      throw_if_any_rank_failed(*ranks, failure);
      ADD_FAILURE() << c.name << ": not thrown on rank " << world_rank();
    } catch (const AgreedError& e) {
      EXPECT_EQ(e.kind(), c.kind) << c.name;
      EXPECT_EQ(std::string(e.what()).rfind("rank " + std::to_string(last) + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(SlabDomain, DamagedCheckpointIsEveryRanksDamagedCheckpoint) {
  const SceneSpec spec = walled_run();
  const std::string file = checkpoint_path("damaged");
  EXPECT_THROW(Simulation(spec, mpi_world_transport()).run(stopping_after(file, 5)), RunInterrupted);
  MPI_Barrier(MPI_COMM_WORLD);
  if (world_rank() == 0) {  // one byte flipped in the middle: the CRC no longer holds
    std::FILE* f = std::fopen(file.c_str(), "r+b");
    ASSERT_NE(f, nullptr);
    std::fseek(f, static_cast<long>(std::filesystem::file_size(file) / 2), SEEK_SET);
    const int byte = std::fgetc(f);
    std::fseek(f, -1, SEEK_CUR);
    std::fputc(byte ^ 0xFF, f);
    std::fclose(f);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  RunControl resume;
  resume.checkpoint_file = file;
  try {
    (void)Simulation(spec, mpi_world_transport()).run(resume);
    ADD_FAILURE() << "the damaged checkpoint was trusted on rank " << world_rank();
  } catch (const AgreedError& e) {
    EXPECT_EQ(e.kind(), AgreedError::Kind::damaged_checkpoint) << e.what();
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (world_rank() == 0) std::filesystem::remove(file);
}

// Across rank counts (two mpirun jobs, ctest's fixture): the job named by
// VESPH_SLAB_CHECKPOINT_WRITE stops the run into that file; the job named by
// VESPH_SLAB_CHECKPOINT_RESUME resumes it on its own rank count and must end as the
// whole box's uninterrupted run does.
TEST(SlabDomain, CheckpointWrittenOnSomeRanks) {
  const char* file = std::getenv("VESPH_SLAB_CHECKPOINT_WRITE");
  if (!file) GTEST_SKIP() << "only as the first job of the checkpoint fixture";
  EXPECT_THROW(Simulation(walled_run(), mpi_world_transport()).run(stopping_after(file, 9)), RunInterrupted);
  EXPECT_TRUE(std::filesystem::exists(file));
}

TEST(SlabDomain, CheckpointResumedOnOtherRanksMatchesTheWholeBox) {
  const char* file = std::getenv("VESPH_SLAB_CHECKPOINT_RESUME");
  if (!file) GTEST_SKIP() << "only as the second job of the checkpoint fixture";
  ASSERT_TRUE(std::filesystem::exists(file));
  const SceneSpec spec = walled_run();
  RunControl resume;
  resume.checkpoint_file = file;
  const RunResult resumed = Simulation(spec, mpi_world_transport()).run(resume);
  EXPECT_GE(resumed.resumed_from_sample, 0);
  expect_same_series(resumed, Simulation(spec).run(), 1e-12, "resumed on other ranks");
  MPI_Barrier(MPI_COMM_WORLD);
  if (world_rank() == 0) std::filesystem::remove(file);
}

}  // namespace
}  // namespace vesph

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  ::testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) {  // one report, rank 0's; every rank checks the same gathered data
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  int failed = 0;
  {
    // Ranks oversubscribe the CI's two cores: one thread each.
    const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
    failed = RUN_ALL_TESTS();
  }
  int any_failed = 0;
  MPI_Allreduce(&failed, &any_failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return any_failed;
}
