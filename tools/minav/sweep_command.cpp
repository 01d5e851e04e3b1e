// minav sweep SWEEP.yaml: many runs (scenarios x seeds x a grid of overrides) on this machine or
// as Slurm job arrays, merged into one report. `minav sweep report DIR` merges a folder again;
// `minav sweep task DIR INDEX` runs one task of a prepared folder (what an array task calls).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "core/error.hpp"
#include "engine/sweep/sweep_report.hpp"
#include "engine/sweep/sweep_spec.hpp"
#include "engine/sweep/sweep_tasks.hpp"
#include "tools/minav/command.hpp"
#include "tools/minav/sweep_backends.hpp"

namespace minav::cli {
namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string file;
  int jobs = 0;
  std::string out;
  bool resume = false;
  std::string backend = "local";
  bool dry_run = false;
  bool no_plots = false;
  bool quiet = false;
  double task_timeout_s = 0.0;
  std::string minav;
  // Slurm
  bool wait = false;
  std::string partition;
  std::string time_limit;
  int cpus_per_task = 0;
  int max_parallel = -1;
  std::vector<std::string> sbatch_args;
  // report / task
  std::string dir;
  int index = -1;
  bool force = false;
};

// One run at a time leaves part of the cores idle (its threads wait on each other), so one run
// per core keeps them busier; more runs than cores only share them out
// (tools/bench/bench_sweep.sh measures it).
int default_jobs() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void print_summary(const engine::SweepSummary& s, const fs::path& dir) {
  std::fprintf(stderr,
               "minav sweep %s: %zu tasks, %d passed, %d failed, %d crashed, %d timed out, %d "
               "refused, %d without a result; success rate %.1f %% (95 %% interval %.1f-%.1f "
               "%%); %s; wrote %s\n",
               s.manifest.name.c_str(), s.rows.size(), s.passed, s.failed, s.crashed, s.timeout,
               s.error, s.pending, 100.0 * s.success_rate, 100.0 * s.interval.low,
               100.0 * s.interval.high, s.pass_holds ? "pass holds" : "pass FAILS",
               (dir / "report.html").string().c_str());
}

int report(const engine::SweepPaths& paths) {
  const engine::SweepSummary summary = engine::summarize_sweep(paths);
  engine::write_sweep_report(paths, summary);
  print_summary(summary, paths.dir);
  return summary.exit_code;
}

int sweep(const SweepOptions& o) {
  engine::SweepSpec spec = engine::load_sweep(o.file);
  // Everything is checked before anything is written: every task loads.
  engine::SweepManifest manifest = engine::expand_sweep(spec);
  if (o.task_timeout_s > 0.0)
    manifest.task_timeout_s = o.task_timeout_s;
  const engine::SweepPaths paths{o.out.empty() ? fs::path("runs") / "sweeps" / spec.name
                                               : fs::path(o.out)};
  if (o.dry_run) {
    for (const engine::SweepTask& t : manifest.tasks)
      std::printf("%d %s\n", t.index, t.id.c_str());
    std::fprintf(stderr, "minav sweep %s: %zu tasks (dry run: nothing written, nothing run)\n",
                 spec.name.c_str(), manifest.tasks.size());
    return kExitOk;
  }
  std::error_code ec;
  if (fs::exists(paths.manifest(), ec) && !o.resume) {
    throw InputError(where_what(paths.dir.string(),
                                "holds a sweep already (expected --resume to go on with it, or "
                                "another --out)"));
  }
  if (fs::exists(paths.dir, ec) && !fs::is_directory(paths.dir, ec))
    throw InputError(where_what(paths.dir.string(), "is not a folder (expected a sweep folder)"));
  fs::create_directories(paths.dir, ec);
  if (ec)
    throw InputError(
        where_what(paths.dir.string(), "cannot create the sweep folder: " + ec.message()));
  engine::write_sweep_manifest(paths, manifest);
  const std::string minav = o.minav.empty() ? this_executable() : o.minav;

  if (o.backend == "slurm") {
    SlurmSweepOptions slurm;
    slurm.slurm = spec.slurm;
    if (!o.partition.empty())
      slurm.slurm.partition = o.partition;
    if (!o.time_limit.empty())
      slurm.slurm.time_limit = o.time_limit;
    if (o.cpus_per_task > 0)
      slurm.slurm.cpus_per_task = o.cpus_per_task;
    if (o.max_parallel >= 0)
      slurm.slurm.max_parallel = o.max_parallel;
    slurm.slurm.extra_args.insert(slurm.slurm.extra_args.end(), o.sbatch_args.begin(),
                                  o.sbatch_args.end());
    slurm.wait = o.wait;
    slurm.minav = minav;
    install_stop_handlers();
    const std::vector<std::string> jobs = submit_slurm_sweep(paths, manifest, slurm);
    std::string ids;
    for (const std::string& j : jobs)
      ids += (ids.empty() ? "" : ", ") + j;
    std::fprintf(stderr, "minav sweep %s: %zu tasks submitted as Slurm job array%s %s\n",
                 spec.name.c_str(), manifest.tasks.size(), jobs.size() > 1 ? "s" : "", ids.c_str());
    if (!o.wait) {
      std::fprintf(stderr, "  merge the results when they are done: minav sweep report %s\n",
                   paths.dir.string().c_str());
      return kExitOk;
    }
    return report(paths);
  }

  LocalSweepOptions local;
  local.jobs = o.jobs > 0 ? o.jobs : default_jobs();
  local.resume = o.resume;
  local.progress = !o.quiet;
  local.run.minav = minav;
  local.run.plots = !o.no_plots;
  local.run.timeout_s = manifest.task_timeout_s;
  install_stop_handlers();
  const bool finished = run_local_sweep(paths, manifest, local);
  const int code = report(paths);
  if (!finished) {
    std::fprintf(stderr, "minav sweep %s: stopped; finished tasks are kept (go on with --resume)\n",
                 spec.name.c_str());
    return 130;
  }
  return code;
}

int task(const SweepOptions& o) {
  const engine::SweepPaths paths{o.dir};
  const engine::SweepManifest manifest = engine::read_sweep_manifest(paths);
  if (o.index < 0 || o.index >= static_cast<int>(manifest.tasks.size())) {
    throw InputError(
        where_what("minav sweep task", "index " + std::to_string(o.index) + " is not a task of " +
                                           o.dir + " (expected 0 to " +
                                           std::to_string(manifest.tasks.size() - 1) + ")"));
  }
  const engine::SweepTask& t = manifest.tasks[static_cast<std::size_t>(o.index)];
  if (engine::content_hash(t.resolved_yaml) != t.hash) {
    throw InputError(where_what(paths.task_file(t.id).string(),
                                "does not hold the task's resolved scenario (its hash is not "
                                "the manifest's; prepare the sweep again)"));
  }
  if (!o.force && engine::task_is_complete(paths, t)) {
    std::fprintf(stderr, "minav sweep task %s: complete already (--force runs it again)\n",
                 t.id.c_str());
    return kExitOk;
  }
  install_stop_handlers();
  TaskRunOptions run;
  run.minav = o.minav.empty() ? this_executable() : o.minav;
  run.plots = !o.no_plots;
  run.timeout_s = o.task_timeout_s > 0.0 ? o.task_timeout_s : manifest.task_timeout_s;
  const engine::TaskResult r = supervise_task(paths, t, run);
  std::fprintf(stderr, "minav sweep task %s: %s (%.1f s)\n", t.id.c_str(),
               engine::to_string(r.status), r.wall_time_s);
  switch (r.status) {
    case engine::TaskStatus::kPassed:
      return kExitOk;
    case engine::TaskStatus::kFailed:
      return kExitFailed;
    case engine::TaskStatus::kPending:
      return 130;
    default:
      return 3;
  }
}

}  // namespace

Command add_sweep_command(CLI::App& root) {
  CLI::App* app = root.add_subcommand(
      "sweep", "Run many scenarios, seeds and overrides (locally or on Slurm) into one report");
  auto o = std::make_shared<SweepOptions>();
  app->add_option("sweep", o->file, "sweep file (YAML)")->check(not_an_option());
  app->add_option("--jobs,-j", o->jobs,
                  "runs at once (local backend; default: the number of cores)")
      ->check(CLI::Range(1, 256));
  app->add_option("--out", o->out, "sweep folder (default: runs/sweeps/<name>)")
      ->check(not_an_option());
  app->add_flag("--resume", o->resume,
                "go on with the folder's sweep: skip the tasks that completed for the same "
                "resolved scenario");
  app->add_option("--backend", o->backend, "local or slurm")
      ->check(CLI::IsMember({"local", "slurm"}));
  app->add_flag("--dry-run", o->dry_run, "check the sweep and list its tasks; run nothing");
  app->add_flag("--no-plots", o->no_plots, "do not draw each run's plots");
  app->add_flag("--quiet", o->quiet, "no progress output");
  app->add_option("--task-timeout", o->task_timeout_s,
                  "wall-clock limit of one task in seconds (default: the file's "
                  "task_timeout_s, else 3600)")
      ->check(CLI::Range(1.0, 7.0 * 86400.0));
  app->add_option("--minav", o->minav,
                  "the executable each task runs as `EXE run ...` (default: this minav; e.g. a "
                  "wrapper script)")
      ->check(not_an_option());
  app->add_flag("--wait", o->wait, "slurm: wait for the arrays to finish, then merge the report");
  app->add_option("--partition", o->partition, "slurm: sbatch --partition");
  app->add_option("--time-limit", o->time_limit, "slurm: sbatch --time of each task");
  app->add_option("--cpus-per-task", o->cpus_per_task, "slurm: sbatch --cpus-per-task (default 2)")
      ->check(CLI::Range(1, 1024));
  app->add_option("--max-parallel", o->max_parallel,
                  "slurm: array tasks at once (the array's %M; 0: no limit)")
      ->check(CLI::Range(0, 1000000));
  app->add_option("--sbatch-arg", o->sbatch_args,
                  "slurm: one more sbatch option, as --sbatch-arg=--qos=low (repeatable)")
      ->allow_extra_args(false);
  app->footer(
      "Exit code 0: every task ran and the sweep's pass rule holds (without one: every task "
      "passed); 1: a task failed its thresholds or the rule fails; 2: bad input; 3: a task "
      "crashed, timed out or was refused; 130: stopped (Ctrl-C).");

  CLI::App* report_app = app->add_subcommand("report", "Merge a sweep folder's results again");
  report_app->add_option("dir", o->dir, "sweep folder")->required();
  CLI::App* task_app =
      app->add_subcommand("task", "Run one task of a prepared sweep folder (a Slurm array task)");
  task_app->add_option("dir", o->dir, "sweep folder")->required();
  task_app->add_option("index", o->index, "task index (0-based)")->required();
  task_app->add_flag("--force", o->force, "run it even when it is complete");
  task_app->add_flag("--no-plots", o->no_plots, "do not draw the run's plots");
  task_app->add_option("--minav", o->minav, "the executable that runs the task")
      ->check(not_an_option());
  task_app->add_option("--task-timeout", o->task_timeout_s, "wall-clock limit in seconds")
      ->check(CLI::Range(1.0, 7.0 * 86400.0));
  app->require_subcommand(0, 1);

  return Command{app, [o, report_app, task_app]() {
                   if (report_app->parsed())
                     return report(engine::SweepPaths{o->dir});
                   if (task_app->parsed())
                     return task(*o);
                   if (o->file.empty())
                     throw InputError(where_what(
                         "minav sweep", "expected a sweep file, or report DIR, or task DIR INDEX"));
                   return sweep(*o);
                 }};
}

}  // namespace minav::cli
