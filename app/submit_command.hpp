#pragma once
// `vesph submit STUDY --out DIR --scheduler slurm`: a Slurm job array with one task per
// unfinished run (`vesph run STUDY --only-run K`), throttled, each task asking for SIGTERM
// before its wall-time limit so that it checkpoints and exits (resubmitting resumes it),
// and an aggregation job that runs after the array whatever its tasks' outcome. The
// scripts go to DIR/slurm/; sbatch submits them unless --dry-run.
#include <nlohmann/json.hpp>

#include <string>

namespace vesph::cli {

struct SubmitOptions {
  std::string scheduler = "slurm";
  std::size_t max_parallel = 0;   // array tasks at once (%K); 0: the scheduler's limit
  std::string time = "24:00:00";  // wall-time limit per task
  std::size_t cpus_per_task = 1;  // the task's threads
  std::string account, partition;
  std::size_t signal_seconds = 120;  // SIGTERM this long before the limit
  bool dry_run = false;
  bool retry_failed = false;         // include the runs recorded as failed
};

int submit_study(const nlohmann::json& document, const std::string& file, const std::string& out_dir,
                 const SubmitOptions& options);

}  // namespace vesph::cli
