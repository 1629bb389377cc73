#pragma once
// Studies and figures on the command line: running / validating a study file, and `vesph plot`.
#include <nlohmann/json.hpp>

#include "studies/study/study_plan.hpp"
#include "studies/study/study_runner.hpp"

#include <memory>
#include <string>
#include <vector>

namespace vesph::cli {

// The study file's plan, every run's resources checked before any is built (SceneError
// naming the run beyond the limit unless allow_large).
studies::StudyPlan plan_for(const nlohmann::json& document, const std::string& file, bool allow_large);

// allow_large: plan runs estimated to need more than 3/4 of the machine's memory.
// After the runs: study.json and study.h5 from what finished (also after a full disk), the
// table unless quiet, and the exit code (0 done, 1 not written, 3 failures, 4 interrupted).
int finish_study(const studies::StudyPlan& plan, const std::string& out_dir, bool quiet,
                 const studies::RunnerReport& report);
int run_study_file(const nlohmann::json& document, const std::string& file, const std::string& out_dir, bool quiet,
                   bool retry_failed, bool allow_large);
// How one run of a study, run on its own (an array task, a farm rank's run), ended.
enum class SingleRunOutcome {
  done,
  already_done,  // finished earlier (or failed earlier, without retry_failed)
  failed,        // its error.json says why, as does the message
  interrupted,   // stopped by a signal at its checkpoint
  not_written,   // a file could not be written (a full disk); stopped at its checkpoint
  refused,       // its directory is held by another process, or holds another study's run
};
struct SingleRunResult {
  SingleRunOutcome outcome = SingleRunOutcome::done;
  std::string message;  // why it failed, was refused or not written
  double seconds = 0.0;
};
// plan.runs[index] into DIR/runs/<id>/, as the whole study would run it, holding that run
// directory's lock exclusively; the caller holds DIR's lock shared. Never throws for the run's
// own sake: every way it can end is an outcome.
// ranks: the run decomposed over them (a farm's partition; every rank of it calls this,
// rank 0 holds the lock, and rank 0's result is the one with the message); null: this process.
SingleRunResult run_single_of_plan(const studies::StudyPlan& plan, std::size_t index, const std::string& out_dir,
                                   bool retry_failed, const std::shared_ptr<RankTransport>& ranks = nullptr);
// Exactly one run of the study (`--only-run`: its id, e.g. p003-m01, or its index in the
// plan, from 0), into DIR/runs/<id>/ as the whole study would, without aggregating. Exit
// codes as for a single run.
int run_one_of_study(const nlohmann::json& document, const std::string& file, const std::string& out_dir,
                     const std::string& which, bool quiet, bool retry_failed, bool allow_large);
// `vesph aggregate`: study.json, study.h5 and the figures from the finished runs; lists the
// runs missing or failed. 0 when every run finished, 3 when some failed or are missing.
int aggregate_study_file(const nlohmann::json& document, const std::string& file, const std::string& out_dir);
int validate_study_file(const nlohmann::json& document, const std::string& file, bool allow_large);
// What `vesph plot` draws beside a study's own data.
struct PlotOptions {
  std::vector<std::string> with;      // other study directories drawn beside (the single sphere of fig. 1a, plateau points)
  double discretisation_error = 0.0;  // relative error of η_r drawn as a band (a convergence study's); 0: none
};
// DIR is a study (study.h5) or a run (run.h5); draws its figures with Debian's python3.
int plot_directory(const std::string& directory, const PlotOptions& options = {});
// The stability matrix; writes DIR/stability.{json,md}; 1 when a case fails a check or stops.
int stress_test(bool quick, const std::string& out_dir, const std::string& only, const std::vector<std::string>& numerics);

}  // namespace vesph::cli
