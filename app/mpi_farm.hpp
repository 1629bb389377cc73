#pragma once
// `mpirun -np P vesph run STUDY --out DIR` (a build configured with -DVESPH_MPI=ON): the
// study's runs as a task farm over the ranks. Rank 0 hands the runs out longest first (the
// plan's cost estimate; a run whose matrix companion another rank is computing yields to the
// next), one at a time, to whichever rank asks next, itself included (a
// thread of its own runs rank 0's share while its main thread answers the others); each rank
// runs its run with its TBB threads into DIR/runs/<id>/ exactly as `--only-run` would, holding
// that run directory's lock, and DIR's shared. A run that fails is recorded (its error.json)
// and the rank takes the next; a stop signal (mpirun forwards SIGTERM, SIGUSR1) stops every
// run at its checkpoint and hands out no more. At the end rank 0 writes DIR/farm.json (which
// rank ran what, how long it took and waited for it) and aggregates the finished runs into
// study.json and study.h5, as the TBB path does. Exit codes as for the TBB path.
// With --ranks-per-run R, the runners are partitions of R ranks instead of single ranks.
#include <nlohmann/json.hpp>

#include <memory>
#include <string>

namespace vesph::cli {

// Whether an MPI launcher started this process (Open MPI's mpirun, a PMIx or PMI launcher
// such as srun --mpi=pmix): only then does vesph initialise MPI, so that the MPI build run
// on its own behaves as the single-machine build.
bool started_by_mpi_launcher();

// MPI for this object's life (MPI_THREAD_FUNNELED: only main threads call MPI), for a scene
// run decomposed over the ranks (`mpirun -np P vesph run SCENE`). threads: the --threads cap
// given; 0: each rank takes the cores its launcher bound it to, as a farm's rank does.
class MpiSession {
 public:
  explicit MpiSession(int threads);
  ~MpiSession();
  // Ends every rank of the job (MPI_Abort): for an error this rank met alone, which would
  // leave the others waiting in their next exchange.
  [[noreturn]] void abort_job(int code) const;
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

 private:
  std::shared_ptr<void> thread_cap_;
};

// threads: the --threads cap given (0: none; then each rank takes the cores its launcher
// bound it to, or, unbound, its node's cores divided by the ranks on that node).
// ranks_per_run (`--ranks-per-run R`): the world cut into partitions of R consecutive ranks,
// each running its runs decomposed over its R ranks (slabs along y, as `mpirun -np R vesph
// run SCENE`); the partition's first rank asks for its runs and writes. A world that is not a
// multiple of R, or a run whose box cannot take R slabs, is refused before any run starts.
int run_study_farm(const nlohmann::json& document, const std::string& file, const std::string& out_dir, bool quiet,
                   bool retry_failed, bool allow_large, int threads, int ranks_per_run = 1);

}  // namespace vesph::cli
