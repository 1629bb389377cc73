// vesph command line: a thin layer over the engine.
#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <unistd.h>

#include "app/cli_checks.hpp"
#include "engine/core/number_text.hpp"
#include "app/exit_codes.hpp"
#include "app/run_directory.hpp"
#include "app/fit_commands.hpp"
#ifdef VESPH_MPI
#include "app/mpi_farm.hpp"
#endif
#include "app/schema_command.hpp"
#include "app/submit_command.hpp"
#include "app/usage_error.hpp"
#include "app/stop_signals.hpp"
#include "app/study_commands.hpp"
#include "engine/fluid/steady_shear.hpp"
#include "engine/scene/json_reader.hpp"
#include "studies/study/study_spec.hpp"
#include "engine/output/run_file.hpp"
#include "engine/observe/mean_error_json.hpp"
#include "fitting/data/csv_table.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_error.hpp"
#include "engine/output/snapshot.hpp"
#include "engine/parallel/agreed_error.hpp"
#include "engine/output/decomposed_output.hpp"
#include "engine/parallel/rank_transport.hpp"
#include "engine/parallel/slab_domain.hpp"
#ifdef VESPH_MPI
#include "engine/parallel/mpi_transport.hpp"
#endif
#include "engine/io/write_error.hpp"
#include "engine/scene/resource_estimate.hpp"
#include "engine/scene/scene_warnings.hpp"
#include "engine/scene/sound_speed_choice.hpp"
#include "engine/core/instability_error.hpp"
#include "engine/system/system.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/directory_lock.hpp"
#include "engine/observe/block_average.hpp"
#include "studies/matrix/matrix_companion.hpp"

namespace {

void print_scene(const vesph::SceneSpec& spec, bool allow_large) {
  const auto t = vesph::automatic_time_step(spec);
  const vesph::ResourceEstimate estimate = vesph::estimate_resources(spec);
  std::printf("resources: about %.3g particles, %.3g MB of memory, %.3g steps, %.0f samples, %.3g MB of output\n",
              estimate.particles(), estimate.memory_bytes / 1e6, estimate.steps, estimate.samples,
              estimate.output_bytes / 1e6);
  vesph::check_resources(estimate, allow_large, "--allow-large");  // before anything is built
  const vesph::System system = vesph::make_system(spec);
  const auto& p = system.particles;
  const double steps = estimate.steps;  // the run's own schedule (sampling may force Δt down)
  std::printf("scene: box %g x %g x %g, dx %g, cutoff %g (%s)\n", spec.box.length.x(), spec.box.length.y(),
              spec.box.length.z(), spec.dx, spec.cutoff,
              spec.boundaries == vesph::Boundaries::walls ? "walls" : "periodic");
  std::printf("  particles: %zu fluid + %zu wall + %zu sphere boundary\n", p.fluid_count,
              p.first_sphere_boundary() - p.fluid_count, p.sphere_boundary_count);
  const double eta_t = spec.fluid.total_viscosity();
  if (spec.shear_rate > 0)
    std::printf("  shear rate %g, Ma = V_w/c_s = %.3g\n", spec.shear_rate, spec.wall_speed() / spec.fluid.sound_speed);
  if (const auto& s = spec.spheres)
    std::printf("  spheres: %zu of radius %g (a/dx = %.3g, %zu boundary particles each), phi = %.4g, Re_p = %.3g\n",
                s->count, s->radius, s->radius / spec.dx, system.spheres->per_sphere, spec.volume_fraction(),
                spec.fluid.density * s->radius * s->radius * spec.shear_rate / eta_t);
  std::printf("  matrix: %s, eta_s %g%s\n", spec.fluid.polymer ? "Oldroyd-B" : "Newtonian",
              spec.fluid.solvent_viscosity,
              spec.fluid.polymer ? (", eta_p " + vesph::significant(spec.fluid.polymer->viscosity) +
                                    ", lambda " + vesph::significant(spec.fluid.polymer->relaxation_time) +
                                    ", De " + vesph::significant(spec.deborah()))
                                       .c_str()
                                 : "");
  std::printf("  %s\n", vesph::sound_speed_account(spec).c_str());
  std::printf("  time step %.4g (%s; acoustic %.4g, viscous %.4g), %.0f steps, cost %.3g particle-steps\n",
              estimate.time_step, estimate.time_step_limited_by.c_str(), t.acoustic, t.viscous, steps,
              steps * p.fluid_count);
  for (const auto& w : vesph::scene_warnings(spec)) std::printf("  warning: %s\n", w.c_str());
  if (const double limit = std::min(t.acoustic, t.viscous); spec.numerics.time_step && t.chosen > limit)
    std::printf("  warning: numerics.time_step = %.3g is %.3g times the automatic limit %.3g; the run is likely to "
                "go unstable or be inaccurate\n",
                t.chosen, t.chosen / limit, limit);
}

// A standard error for printing; too few samples for a block-averaging error say "n/a"
// rather than "0".
std::string error_text(double error, std::size_t samples) {
  if (samples < vesph::kMinErrorBlocks || !std::isfinite(error)) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", error);
  return text;
}

void print_value(const vesph::RunResult& r, const char* name, const char* label, double exact, bool has_exact) {
  const auto it = r.steady.find(name);
  if (it == r.steady.end()) return;
  std::printf("  %-34s %12.6g +/- %-10s", label, it->second.mean, error_text(it->second.stderr_, it->second.samples).c_str());
  if (has_exact) std::printf("  exact %-12.6g (%+.2f %%)", exact, 100.0 * (it->second.mean / exact - 1.0));
  std::printf("\n");
}

// ranks: the ranks of `mpirun -np P vesph run SCENE` the run is decomposed over (rank 0
// locks the directory, prints and writes; every rank computes), null for one process.
int run_scene(const std::string& scene_file, const std::string& out_dir, bool quiet_asked, bool allow_large,
              const std::shared_ptr<vesph::RankTransport>& ranks) {
  const vesph::SceneSpec spec = vesph::parse_scene_file(scene_file);
  const bool lead = !ranks || ranks->rank() == 0;
  const bool quiet = quiet_asked || !lead;
  if (!quiet) print_scene(spec, allow_large);
  else vesph::check_resources(vesph::estimate_resources(spec), allow_large, "--allow-large");
  if (ranks) {  // before the matrix companion: a rank count the suspension's box refuses
    vesph::SlabDomain::check_ranks(spec.box, vesph::neighbour_reach(spec), ranks->size());
    if (!quiet) std::printf("decomposed into %d slabs along y over %d MPI ranks\n", ranks->size(), ranks->size());
  }
  std::optional<vesph::DirectoryLock> lock;  // one writer per run directory
  {
    std::string refused;
    if (lead) {
      try {
        lock.emplace(out_dir);
        vesph::cli::claim_run_directory(out_dir, spec);
      } catch (const std::exception& e) {
        refused = e.what();
      }
    }
    // The other ranks stop with rank 0 when it could not lock the directory.
    if (ranks) vesph::throw_if_any_rank_failed(*ranks, refused);
    else if (!refused.empty()) throw std::runtime_error(refused);
  }
  // The pure-matrix companion first (cached under DIR/matrix/<key>/): a failure stops here,
  // before the suspension's run, and names it.
  std::optional<nlohmann::json> matrix;
  std::string matrix_run;
  if (const auto companion = vesph::studies::matrix_companion(spec)) {
    matrix_run = "matrix/" + vesph::studies::companion_key(*companion);
    if (!quiet) std::printf("matrix companion (the pure matrix at this dx, L_z, shear rate): %s/%s\n", out_dir.c_str(), matrix_run.c_str());
    try {
      matrix = vesph::studies::run_matrix_companion(*companion, out_dir + "/" + matrix_run, vesph::cli::stop_signal, ranks);
    } catch (const vesph::RunInterrupted&) {
      throw;  // stopped at its checkpoint: the same command resumes it
    } catch (const vesph::WriteError&) {
      throw;
    } catch (const std::exception& e) {
      throw std::runtime_error("the matrix companion " + out_dir + "/" + matrix_run + " failed: " + e.what());
    }
  }
  vesph::Simulation sim = ranks ? vesph::Simulation(spec, ranks) : vesph::Simulation(spec);
  const bool tty = !quiet && ::isatty(STDERR_FILENO);
  vesph::RunControl control;
  control.checkpoint_file = out_dir + "/checkpoint.bin";
  control.stop_requested = vesph::cli::stop_signal;
  // Progress with an ETA: redrawn in place on a terminal, a plain line every 10 % otherwise
  // (a batch job's log). The ETA counts from this invocation's own start and fraction.
  const auto started = std::chrono::steady_clock::now();
  double first_fraction = -1.0, next_line = 0.1;
  control.progress = [&](double f, double strain) {
    if (quiet) return;
    if (first_fraction < 0.0) first_fraction = f;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const double eta = f > first_fraction ? elapsed * (1.0 - f) / (f - first_fraction) : 0.0;
    if (tty) {
      std::fprintf(stderr, "\r  running: %5.1f %% (strain %.3g), %.0f s left   ", 100.0 * f, strain, eta);
    } else if (f >= next_line - 1e-12 || f >= 1.0) {
      std::fprintf(stderr, "vesph: %.0f %% done (strain %.3g), %.0f s elapsed, about %.0f s left\n", 100.0 * f, strain,
                   elapsed, eta);
      while (next_line <= f + 1e-12) next_line += 0.1;
    }
  };
  control.snapshot = [&](const vesph::System& s, const vesph::Microstructure& m, std::size_t index) {
    // DIR/snapshots/ and DIR/snapshots.xdmf, as a study run's
    vesph::write_whole_snapshot(s, m.last_fields(), [&](const vesph::System& whole, const vesph::FlowFields& fields) {
      vesph::write_snapshot(out_dir, whole, fields, index);
    });
  };
  auto result = sim.run(control);
  if (tty) std::fprintf(stderr, "\n");
  nlohmann::json summary;
  vesph::write_whole_run(sim.system(), result, [&](const vesph::System& whole, const vesph::RunResult& r) {
    vesph::write_run_file(out_dir + "/run.h5", whole, r);
    summary = nlohmann::json::parse(vesph::summary_json(whole, r));
    if (matrix) vesph::studies::normalise_by_matrix(summary, *matrix, matrix_run);
    vesph::write_text_atomically(out_dir + "/summary.json", summary.dump(2) + "\n");
    std::filesystem::remove(control.checkpoint_file);
  });
  if (lead)
    for (const std::string& w : vesph::run_end_warnings(result, sim.system().spec))
      std::fprintf(stderr, "vesph: warning: %s\n", w.c_str());
  if (!result.steady.empty() && !result.steady.begin()->second.has_error() && lead)
    std::fprintf(stderr,
                 "vesph: warning: the averaging window holds %zu samples, fewer than %zu: no standard error is "
                 "estimated (null in summary.json); lengthen the window (run.strain, run.average_from_strain) or "
                 "sample more often (run.sample_every_strain)\n",
                 result.steady.begin()->second.samples, vesph::kMinErrorBlocks);
  if (!quiet && result.resumed_from_sample >= 0)
    std::printf("resumed from the checkpoint at sample %lld\n", static_cast<long long>(result.resumed_from_sample));

  if (quiet) return 0;
  const double eta_t = spec.fluid.total_viscosity();
  std::printf("steady state over strain %.3g..%.3g (%lld steps, dt %.4g, %.1f s wall):\n",
              result.window_begin * spec.shear_rate, result.window_end * spec.shear_rate,
              static_cast<long long>(result.steps), result.time_step, result.wall_seconds);
  const bool pure_fluid = !spec.spheres;
  print_value(result, "viscosity", "viscosity eta", eta_t, spec.shear_rate > 0 && pure_fluid);
  if (matrix) {
    auto line = [](const char* label, const nlohmann::json& v) {
      std::printf("  %-34s %12.6g +/- %-10s", label, v["mean"].get<double>(),
                  error_text(vesph::stderr_of(v), v.value("samples", std::size_t{0})).c_str());
    };
    line("relative viscosity eta_r", summary["relative_viscosity"]);
    std::printf("\n");
    line("  eta / eta_t (raw)", summary["relative_viscosity_raw"]);
    std::printf("\n");
    line("  matrix companion's eta", (*matrix)["viscosity"]);
    std::printf("  (eta_t %g)\n", eta_t);
  } else {
    // A pure fluid's exact η/η_t: 1, less its law's shear thinning.
    double exact_relative = 1.0;
    if (const auto& p = spec.fluid.polymer)
      exact_relative = (spec.fluid.solvent_viscosity +
                        p->viscosity * vesph::steady_shear(p->model, p->mobility, p->extensibility.value_or(0.0),
                                                           spec.deborah()).polymer_viscosity) /
                       spec.fluid.total_viscosity();
    print_value(result, "relative_viscosity", "relative viscosity eta_r", exact_relative,
                spec.shear_rate > 0 && pure_fluid);
  }
  print_value(result, "dissipation_relative_viscosity", "eta_r from dissipation (3.3)", 1.0, false);
  print_value(result, "elastic_relative_viscosity", "elastic part eta_r^elast (3.4)", 0.0, false);
  print_value(result, "mean_spin_over_shear_rate", "<omega_y>/shear rate", 0.5, false);
  if (const auto& p = spec.fluid.polymer) {
    // The pure fluid's exact steady shear in its own law.
    const vesph::SteadyShear exact =
        vesph::steady_shear(p->model, p->mobility, p->extensibility.value_or(0.0), spec.deborah());
    const double scale = p->viscosity * p->relaxation_time * spec.shear_rate * spec.shear_rate;  // η_pλγ̇²
    const bool sheared_fluid = spec.shear_rate > 0 && pure_fluid;
    print_value(result, "first_normal_stress_difference", "N1", 2.0 * scale * exact.first_normal, sheared_fluid);
    print_value(result, "second_normal_stress_difference", "N2", scale * exact.second_normal,
                sheared_fluid && exact.second_normal != 0.0);
    print_value(result, "mean_trace_c", "<Tr c>", exact.trace_c, pure_fluid);
  }
  if (const auto& s = sim.system().spheres; s && s->count() > 1)
    std::printf("  smallest sphere gap seen %.4g, most contact sub-steps in one step %zu\n", s->smallest_gap_seen,
                s->contact_substeps_most);
  std::printf("wrote %s/summary.json and %s/run.h5\n", out_dir.c_str(), out_dir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vesph: SPH rheology of suspensions in viscoelastic (Boger) fluids"};
  app.require_subcommand(1);
  int threads = 0;
  app.add_option("--threads", threads, "cap the number of TBB threads (default: all cores)")->check(vesph::cli::kPositive);

  std::string scene_file, out_dir = "out";
  bool quiet = false;
  auto* run = app.add_subcommand("run", "run a scene and write DIR/summary.json and DIR/run.h5");
  run->add_option("scene", scene_file, "scene JSON file")->required();
  run->add_option("--out", out_dir, "output directory")->required();
  run->add_flag("--quiet", quiet, "print nothing but errors");
  run->add_option("--threads", threads, "cap the number of TBB threads")->check(vesph::cli::kPositive);

  bool retry_failed = false, allow_large = false;
  run->add_flag("--retry-failed", retry_failed, "study: run again the runs recorded as failed");
  run->add_flag("--allow-large", allow_large, "run a scene estimated to need more than 3/4 of this machine's memory");
  std::string only_run;
  run->add_option("--only-run", only_run,
                  "study: run only this run (its id, e.g. p003-m01, or its index from 0), as a Slurm array task "
                  "would; no aggregation (vesph aggregate does it)");
  int ranks_per_run = 1;
  run->add_option("--ranks-per-run", ranks_per_run,
                  "study under mpirun: cut the ranks into partitions of R, each running its runs decomposed over "
                  "its R ranks (slabs along y); default 1, a run per rank")
      ->check(vesph::cli::kPositive);
  run->description("run a scene (writes DIR/summary.json, DIR/run.h5) or a study (DIR/study.json, DIR/study.h5, DIR/runs/); "
                   "an interrupted run or study resumes when the same command is given again");

  auto* validate = app.add_subcommand("validate", "check a scene or study file and print what it would run");
  validate->add_option("scene", scene_file, "scene or study JSON file")->required();
  validate->add_flag("--allow-large", allow_large, "check a scene estimated to need more than 3/4 of this machine's memory");

  bool stress_quick = false;
  std::string stress_out, stress_case;
  auto* stress = app.add_subcommand("stress-test", "run the stability matrix of stiff and extreme scenes");
  stress->add_flag("--quick", stress_quick, "the CI subset (about a minute)");
  stress->add_option("--out", stress_out, "write DIR/stability.json and DIR/stability.md");
  stress->add_option("--case", stress_case, "run one case by name");
  std::vector<std::string> stress_numerics;
  stress->add_option("--numerics", stress_numerics,
                     "KEY=VALUE merged into every case's numerics, e.g. background_pressure_form=transport (repeatable)");

  std::string plot_dir;
  auto* plot = app.add_subcommand("plot", "draw the figures of a study or run directory (matplotlib, /usr/bin/python3)");
  plot->add_option("directory", plot_dir, "a study output (study.h5) or a run output (run.h5)")->required();
  vesph::cli::PlotOptions plot_options;
  plot->add_option("--with", plot_options.with, "another study directory drawn beside (repeatable)");
  plot->add_option("--discretisation-error", plot_options.discretisation_error,
                   "relative discretisation error of eta_r, drawn as a band (from a convergence study)")
      ->check(CLI::Range(0.0, 1.0));

  std::string aggregate_out;
  auto* aggregate = app.add_subcommand("aggregate", "write study.json, study.h5 and the figures from a study's finished runs");
  aggregate->add_option("study", scene_file, "study JSON file")->required();
  aggregate->add_option("--out", aggregate_out, "the study's output directory")->required();

  std::string submit_out;
  vesph::cli::SubmitOptions submit_options;
  auto* submit = app.add_subcommand("submit", "submit a study's unfinished runs as a Slurm job array, then its aggregation");
  submit->add_option("study", scene_file, "study JSON file")->required();
  submit->add_option("--out", submit_out, "the study's output directory (DIR/slurm/ gets the scripts)")->required();
  submit->add_option("--scheduler", submit_options.scheduler, "the batch system")->check(CLI::IsMember({"slurm"}));
  submit->add_option("--max-parallel", submit_options.max_parallel, "array tasks at once (%K)")->check(vesph::cli::kPositive);
  submit->add_option("--time", submit_options.time, "wall-time limit per task, as Slurm takes it (default 24:00:00)")
      ->check(vesph::cli::kSlurmTime);
  submit->add_option("--cpus-per-task", submit_options.cpus_per_task, "threads per run")->check(vesph::cli::kPositive);
  submit->add_option("--account", submit_options.account, "Slurm account")->check(vesph::cli::kSchedulerName);
  submit->add_option("--partition", submit_options.partition, "Slurm partition")->check(vesph::cli::kSchedulerName);
  submit->add_option("--signal-seconds", submit_options.signal_seconds,
                     "SIGTERM this long before the limit, so that the run checkpoints (default 120)")
      ->check(vesph::cli::kPositive);
  submit->add_flag("--retry-failed", submit_options.retry_failed, "submit the runs recorded as failed too");
  submit->add_flag("--dry-run", submit_options.dry_run, "write and print the scripts, submit nothing");

  std::string schema_kind, schema_out;
  auto* schema = app.add_subcommand("schema", "print the JSON Schema of scene or study files (for editors)");
  schema->add_option("kind", schema_kind, "scene or study")->required()->check(CLI::IsMember({"scene", "study"}));
  schema->add_option("--out", schema_out, "write it to this file instead of printing it");
  bool schema_markdown = false;
  schema->add_flag("--markdown", schema_markdown, "the Markdown reference of the keys instead (docs/reference/)");

  const auto run_fit = vesph::cli::add_fit_commands(app);

  // CLI11's own codes (105, 106, 109, …) are not the documented ones: --help is success,
  // any other command-line error is invalid input (2).
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == static_cast<int>(CLI::ExitCodes::Success) ? vesph::cli::kExitSuccess : vesph::cli::kExitBadInput;
  }
  std::unique_ptr<tbb::global_control> cap;
  if (threads > 0) cap = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);

  if (*run) vesph::cli::install_stop_signals();  // a run or study stops at a checkpoint on SIGINT/SIGTERM/SIGUSR1
  try {
    if (run_fit()) return 0;
    if (*plot) return vesph::cli::plot_directory(plot_dir, plot_options);
    if (*schema) return vesph::cli::print_schema(schema_kind, schema_markdown, schema_out);
    if (*stress) return vesph::cli::stress_test(stress_quick, stress_out, stress_case, stress_numerics);
    const nlohmann::json document = vesph::read_json_file(scene_file);
    // A "study" name without its base scene is a study file missing a key, not a scene file.
    if (document.is_object() && document.contains("study") && !document.contains("scene"))
      throw vesph::SceneError("scene", "'" + scene_file + "' names a study but has no 'scene': the base scene its sweep, "
                                       "ensemble or convergence section changes");
    if (*submit && !vesph::studies::is_study(document))
      throw vesph::cli::UsageError("", "'" + scene_file + "' is a scene, not a study: submit runs a study's runs as array tasks");
    if (*aggregate && !vesph::studies::is_study(document))
      throw vesph::cli::UsageError("", "'" + scene_file + "' is a scene, not a study: there is nothing to aggregate");
    if (!only_run.empty() && !vesph::studies::is_study(document))
      throw vesph::cli::UsageError("--only-run", "applies to a study file; '" + scene_file + "' is a scene");
    if (ranks_per_run > 1) {
      if (!vesph::studies::is_study(document))
        throw vesph::cli::UsageError("--ranks-per-run", "applies to a study file; a scene under mpirun -np P is cut over all P ranks");
      if (!only_run.empty())
        throw vesph::cli::UsageError("--ranks-per-run", "applies to a farm of the whole study, not to --only-run");
#ifdef VESPH_MPI
      if (!vesph::cli::started_by_mpi_launcher())
        throw vesph::cli::UsageError("--ranks-per-run", "needs mpirun (or srun): this process was not started by an MPI launcher");
#else
      throw vesph::cli::UsageError("--ranks-per-run", "this vesph was built without MPI (configure with -DVESPH_MPI=ON)");
#endif
    }
    if (vesph::studies::is_study(document)) {
      if (*aggregate) return vesph::cli::aggregate_study_file(document, scene_file, aggregate_out);
      if (*submit) return vesph::cli::submit_study(document, scene_file, submit_out, submit_options);
      if (*validate) return vesph::cli::validate_study_file(document, scene_file, allow_large);
      if (!only_run.empty())
        return vesph::cli::run_one_of_study(document, scene_file, out_dir, only_run, quiet, retry_failed, allow_large);
#ifdef VESPH_MPI
      if (vesph::cli::started_by_mpi_launcher())
        return vesph::cli::run_study_farm(document, scene_file, out_dir, quiet, retry_failed, allow_large, threads,
                                          ranks_per_run);
#endif
      return vesph::cli::run_study_file(document, scene_file, out_dir, quiet, retry_failed, allow_large);
    }
    if (*validate) {
      print_scene(vesph::parse_scene_file(scene_file), allow_large);
      std::printf("valid\n");
      return 0;
    }
#ifdef VESPH_MPI
    if (vesph::cli::started_by_mpi_launcher()) {  // one scene over the ranks
      const vesph::cli::MpiSession mpi(threads);
      try {
        return run_scene(scene_file, out_dir, quiet, allow_large, vesph::mpi_world_transport());
      } catch (const vesph::SceneError&) {  // these every rank meets alike: they end it as one process
        throw;
      } catch (const vesph::InstabilityError&) {
        throw;
      } catch (const vesph::RunInterrupted&) {
        throw;
      } catch (const vesph::AgreedError&) {
        throw;
      } catch (const std::exception& e) {  // this rank's alone: the others would wait for it
        std::fprintf(stderr, "vesph: error on this rank alone, ending every rank: %s\n", e.what());
        mpi.abort_job(vesph::cli::kExitError);
      }
    }
#endif
    return run_scene(scene_file, out_dir, quiet, allow_large, nullptr);
  } catch (const vesph::cli::UsageError& e) {
    std::fprintf(stderr, "vesph: invalid command: %s\n", e.what());
    return vesph::cli::kExitBadInput;
  } catch (const vesph::SceneError& e) {
    std::fprintf(stderr, "vesph: invalid scene %s: %s\n", scene_file.c_str(), e.what());
    return vesph::cli::kExitBadInput;
  } catch (const vesph::fitting::DataError& e) {
    std::fprintf(stderr, "vesph: bad data: %s\n", e.what());
    return vesph::cli::kExitBadInput;
  } catch (const vesph::InstabilityError& e) {
    std::fprintf(stderr, "vesph: run stopped, %s\n", e.what());
    return vesph::cli::kExitRunFailed;
  } catch (const vesph::RunInterrupted& e) {
    std::fprintf(stderr, "\nvesph: %s; give the same command to resume\n", e.what());
    return vesph::cli::kExitInterrupted;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vesph: error: %s\n", e.what());
    return vesph::cli::kExitError;
  }
}
