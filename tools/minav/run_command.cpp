// minav run SCENARIO.yaml: teach the path in the simulator, select the key images, repeat the
// path in closed loop with the navigation stack, score the lateral drift, write the run folder
// and its plots. Exit code 0 when the run passed its thresholds, 1 when it failed them.
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "engine/io/tum.hpp"
#include "engine/render/gl_context.hpp"
#include "engine/scenario/drift.hpp"
#include "engine/scenario/run_outputs.hpp"
#include "engine/scenario/run_plan.hpp"
#include "engine/scenario/runner.hpp"
#include "engine/scenario/scenario_io.hpp"
#include "navigation/memory/map_io.hpp"
#include "tools/minav/command.hpp"
#include "tools/minav/plotting.hpp"
#include "tools/minav/run_clients.hpp"

namespace minav::cli {
namespace {

namespace fs = std::filesystem;

struct RunOptions {
  std::string scenario;
  std::vector<std::string> sets;
  std::string out;
  bool no_plots = false;
  bool quiet = false;
};

// A progress line on stderr, redrawn in place, only when stderr is a terminal.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO) == 1) {}
  ~ProgressLine() { done(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  engine::ProgressCallback callback() {
    if (!enabled_)
      return {};
    return [this](engine::RunPhase phase, int frames, double sim_s, double wall_s) {
      std::fprintf(stderr, "\r%-7s frames %6d   simulated %8.1f s   wall %7.1f s   (%.1fx)  ",
                   engine::to_string(phase), frames, sim_s, wall_s,
                   wall_s > 0.0 ? sim_s / wall_s : 0.0);
      shown_ = true;
    };
  }

  void done() {
    if (shown_)
      std::fputc('\n', stderr);
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
};

std::vector<engine::KeyImageRecord> key_image_records(const navigation::KeyImageMap& map) {
  std::vector<engine::KeyImageRecord> records;
  for (std::size_t k = 0; k < map.key_images.size(); ++k) {
    const navigation::KeyImage& key = map.key_images[k];
    engine::KeyImageRecord record;
    record.index = static_cast<int>(k);
    record.frame = static_cast<int>(key.source_frame);
    if (key.pose) {
      record.t_s = key.pose->time_s;
      record.pose.x_m = key.pose->x_m;
      record.pose.y_m = key.pose->y_m;
      const Eigen::Quaterniond q(key.pose->qw, key.pose->qx, key.pose->qy, key.pose->qz);
      record.pose.yaw_rad = std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                                       1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
    }
    record.image = engine::RunPaths::key_image_file(static_cast<int>(k)).string();
    records.push_back(record);
  }
  return records;
}

// CPU time of the process so far, every thread, user and system (seconds).
double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Runs `job` on a thread of its own that only takes a core the run leaves idle (SCHED_IDLE: the
// repeat's physics steps leave one idle on every frame), for output files nothing waits for
// until the end. The future's destructor waits for the job, so a run that throws loses no file.
std::future<void> write_when_idle(std::function<void()> job) {
  return std::async(std::launch::async, [job = std::move(job)] {
#ifdef SCHED_IDLE
    const sched_param none{};
    (void)sched_setscheduler(0, SCHED_IDLE, &none);  // this thread only
#endif
    job();
  });
}

// The files a run writes in its folder (the key images aside).
std::vector<fs::path> run_files(const engine::RunPaths& out) {
  return {out.metrics(),
          out.resolved_scenario(),
          out.teach_tum(),
          out.repeat_tum(),
          out.repeat_odom_tum(),
          out.events(),
          out.keyimages_csv(),
          out.localization(),
          out.navigation(),
          out.walkers(),
          out.drift(),
          out.dir / "trajectory.png",
          out.dir / "lateral_drift.png",
          out.dir / "localization_mi.png"};
}

// The key images' files in keyimages/ (map.yaml and key_*.png); none when it is no folder.
std::vector<fs::path> key_image_files(const engine::RunPaths& out) {
  std::vector<fs::path> files;
  std::error_code error;
  fs::directory_iterator it(out.keyimages_dir(), error);
  for (; !error && it != fs::directory_iterator(); it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name == navigation::kMapFileName ||
        (name.starts_with("key_") && it->path().extension() == ".png"))
      files.push_back(it->path());
  }
  return files;
}

// Removes what an earlier run left in the folder, once this run's input is known good: a run
// that ends early (a teach that times out) writes fewer files, and the earlier run's would
// otherwise sit beside its metrics.json as if they were its own. Only a folder that holds a run
// (its metrics.json or scenario.resolved.yaml) is cleared: other files of a folder given as
// --out are not the run's.
void remove_earlier_outputs(const engine::RunPaths& out) {
  std::error_code error;
  if (!fs::exists(out.metrics(), error) && !fs::exists(out.resolved_scenario(), error))
    return;
  for (const fs::path& file : run_files(out))
    fs::remove(file, error);
  for (const fs::path& file : key_image_files(out))
    fs::remove(file, error);
}

// Makes the run folder and checks that it takes the run's files before anything runs: a probe
// file is created there and removed, and no output's name is a folder. Nothing of an earlier
// run in the folder changes.
void check_run_folder(const engine::RunPaths& out) {
  std::error_code error;
  fs::create_directories(out.dir, error);
  if (error) {
    throw InputError(
        where_what(out.dir.string(), "cannot create the run folder: " + error.message()));
  }
  for (const fs::path& file : run_files(out)) {
    if (fs::is_directory(file, error))
      throw InputError(
          where_what(file.string(), "is a folder (expected a file of the run or none)"));
  }
  const fs::file_status keys = fs::symlink_status(out.keyimages_dir(), error);
  if (fs::exists(keys) && !fs::is_directory(out.keyimages_dir(), error)) {
    throw InputError(where_what(out.keyimages_dir().string(),
                                "is not a folder (expected the key images' folder or none)"));
  }
  for (const fs::path& file : key_image_files(out)) {
    if (fs::is_directory(file, error))
      throw InputError(
          where_what(file.string(), "is a folder (expected a key image file of the run or none)"));
  }
  const fs::path probe = out.dir / ".minav-write-probe";
  {
    errno = 0;
    std::ofstream file(probe, std::ios::binary | std::ios::trunc);
    if (!file) {
      const int why = errno;
      throw InputError(where_what(
          out.dir.string(), "cannot write in the run folder (" + probe.filename().string() + ": " +
                                (why != 0 ? std::strerror(why) : "cannot be created") + ")"));
    }
  }
  fs::remove(probe, error);
}

void append(std::vector<engine::RunEvent>& to, const std::vector<engine::RunEvent>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

// What makes a scene unfit for appearance-based navigation, for the warnings below.
constexpr const char* kLikelyCauses =
    "likely causes: the mesh's up axis or scale (world: {file, up_axis, scale}), no light "
    "reaching the camera (lights), or the camera inside geometry (teach.waypoints, "
    "camera.height_m)";

// Warnings about teach frames that cannot carry a path: mostly flat views, or a key image on
// almost every frame (MI between consecutive frames near zero; `key_images` is 0 when the teach
// did not finish and nothing was mapped). Each goes to stderr and to events.csv.
std::vector<engine::RunEvent> teach_warnings(const engine::PhaseResult& teach, int key_images) {
  std::vector<std::string> texts;
  const engine::FrameStats& images = teach.images;
  if (images.frames > 0 && images.flat_fraction() >= 0.5) {
    texts.push_back(std::to_string(images.flat_frames) + " of " + std::to_string(images.frames) +
                    " teach frames are nearly flat (two gray levels hold 90 % of their pixels); " +
                    kLikelyCauses);
  }
  if (key_images > 0 && teach.frames >= 20 && key_images >= teach.frames / 2) {
    texts.push_back(
        std::to_string(key_images) + " key images from " + std::to_string(teach.frames) +
        " teach frames (consecutive frames share almost no information); " + kLikelyCauses);
  }
  if (images.frames > 0 && images.saturated_fraction() >= 0.3) {
    texts.push_back("on average " +
                    std::to_string(static_cast<int>(100 * images.saturated_fraction())) +
                    " % of the teach frames' pixels are at 255 (overexposed: lower the lights or "
                    "teach.lighting)");
  }
  std::vector<engine::RunEvent> events;
  const double end_s = teach.ground_truth.empty() ? 0.0 : teach.ground_truth.back().t_s;
  for (const std::string& text : texts) {
    std::fprintf(stderr, "minav run: warning: %s\n", text.c_str());
    engine::RunEvent e;
    e.t_s = end_s;
    e.phase = engine::RunPhase::kTeach;
    e.kind = engine::RunEventKind::kWarning;
    e.frame = teach.frames;
    e.detail = text;
    events.push_back(e);
  }
  return events;
}

int run_scenario(const RunOptions& options) {
  const auto run_start = std::chrono::steady_clock::now();
  const double cpu_start_s = process_cpu_s();
  // The renderer's library loads while the scenario is read and the world loaded.
  const render::GlPreload gl_preload;
  // Everything that can be wrong with the input is checked before anything is written.
  std::vector<engine::ScenarioOverride> overrides;
  for (const std::string& text : options.sets)
    overrides.push_back(engine::parse_override(text));
  const engine::Scenario scenario = engine::load_scenario(options.scenario, overrides);
  engine::check_scenario_files(scenario);
  (void)mapping_parameters(scenario);
  (void)navigator_parameters(scenario);
  const engine::RunPaths out = engine::run_paths(scenario, options.out);
  check_run_folder(out);

  std::mt19937_64 rng(scenario.seed);
  ProgressLine progress(!options.quiet);

  // Teach, with the key-image selection running on every frame.
  MappingSink mapping(scenario);
  // One scene (world, renderer) for both phases; building it is part of the teach's setup.
  const auto teach_start = std::chrono::steady_clock::now();
  engine::SimulationScene scene(scenario);
  const engine::PhaseResult teach =
      engine::run_teach(scenario, scene, mapping, rng, progress.callback(), teach_start);
  progress.done();
  if (teach.end_reason == "finished" && teach.frames < 2) {
    throw InputError(where_what(
        options.scenario,
        "teach: " + std::to_string(teach.frames) +
            " camera frame before the driver reached the end; the mapping needs at least 2 "
            "(expected a longer teach.waypoints path or a higher teach.camera_rate_hz)"));
  }
  // The input is good: from here on the run replaces the folder's files (an earlier run's
  // stayed as they were until now).
  remove_earlier_outputs(out);
  engine::write_resolved_scenario(out.resolved_scenario(), scenario);
  std::future<void> teach_written =
      write_when_idle([&] { engine::write_tum(out.teach_tum(), teach.ground_truth); });
  std::vector<engine::RunEvent> events = teach.events;

  engine::RunMetrics metrics;
  engine::PhaseResult repeat;
  double teach_waits_s = mapping.wait_time_s();
  std::vector<std::string> run_failures;
  if (teach.end_reason == "finished") {
    const auto mapping_start = std::chrono::steady_clock::now();
    teach_waits_s = mapping.wait_time_s();
    const navigation::KeyImageMap map = mapping.finish();
    // The key images are written while the repeat runs, in its idle time. A failed write is
    // reported after the repeat; if the repeat throws, the future's destructor still waits for
    // the files.
    std::future<void> saved = write_when_idle([&map, &out] {
      navigation::save_map(map, out.keyimages_dir());
      engine::write_keyimages_csv(out.keyimages_csv(), key_image_records(map));
    });
    metrics.key_images = static_cast<int>(map.key_images.size());
    append(events, mapping.events());
    append(events, teach_warnings(teach, metrics.key_images));
    // The navigator takes the key images as the mapping prepared them.
    NavigatorController controller(map, scenario, mapping.take_prepared());
    // The mapping runs alongside the teach loop: its phase is the time the run waited for it
    // and handed the memory to the navigator (the memory is saved during the repeat).
    metrics.mapping.wall_time_s =
        teach_waits_s +
        std::chrono::duration<double>(std::chrono::steady_clock::now() - mapping_start).count();
    repeat = engine::run_repeat(scenario, scene, controller, rng, progress.callback());
    progress.done();
    saved.get();
    append(events, controller.events());
    append(events, repeat.events);
    engine::write_localization_csv(out.localization(), controller.localization());
    engine::write_navigation_csv(out.navigation(), controller.frames());
    if (repeat.end_reason != "finished") {
      run_failures.push_back("the repeat ended on " + repeat.end_reason +
                             " before the navigator reached the end of the memory");
    }
  } else {
    append(events, teach_warnings(teach, 0));
    run_failures.push_back("the teach phase ended on " + teach.end_reason +
                           " before the end of the taught path");
  }
  // The trajectories on a second thread while this one scores the run (both cores are free).
  std::future<void> trajectories = std::async(std::launch::async, [&] {
    engine::write_tum(out.repeat_tum(), repeat.ground_truth);
    engine::write_tum(out.repeat_odom_tum(), repeat.odometry);
    engine::write_walkers_csv(out.walkers(), repeat.walkers);
  });
  engine::write_events_csv(out.events(), events);

  const int collisions = teach.collisions + repeat.collisions;
  if (!repeat.ground_truth.empty()) {
    const engine::RunScore score =
        engine::score_run(scenario, teach.ground_truth, repeat.ground_truth, collisions);
    engine::write_drift_csv(out.drift(), score.drift.samples);
    engine::fill_metrics(metrics, scenario, score, collisions);
  } else {
    engine::fill_metrics(metrics, scenario, engine::RunScore{}, collisions);
  }
  // A run that did not end where the navigator says it has arrived fails whatever its drift.
  if (!run_failures.empty()) {
    metrics.passed = false;
    metrics.failures.insert(metrics.failures.begin(), run_failures.begin(), run_failures.end());
  }
  metrics.end_reason =
      teach.end_reason == "finished" ? repeat.end_reason : "teach " + teach.end_reason;
  metrics.teach_frames = teach.frames;
  metrics.repeat_frames = repeat.frames;
  metrics.lost_frames = repeat.lost_frames;
  metrics.teach_images = teach.images;
  metrics.repeat_images = repeat.images;
  metrics.faults = repeat.faults;
  metrics.teach.sim_time_s = teach.timing.sim_time_s;
  metrics.teach.wall_time_s = teach.timing.wall_time_s - teach_waits_s;
  metrics.mapping_thread_s = mapping.busy_time_s();
  metrics.repeat = repeat.timing;
  metrics.teach_profile = teach.profile;
  metrics.repeat_profile = repeat.profile;
  trajectories.get();
  teach_written.get();
  metrics.run_wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
  metrics.run_cpu_time_s = process_cpu_s() - cpu_start_s;
  engine::write_metrics_json(out.metrics(), metrics);

  if (!options.no_plots)
    plot_run(out.dir);

  std::fprintf(stderr,
               "minav run: %s %s: max |lateral drift| %.3f m, rms %.3f m, %d key images, "
               "end: %s; wrote %s\n",
               scenario.name.c_str(), metrics.passed ? "passed" : "FAILED",
               metrics.lateral_drift.max_m, metrics.lateral_drift.rms_m, metrics.key_images,
               metrics.end_reason.c_str(), out.dir.string().c_str());
  for (const std::string& failure : metrics.failures) {
    std::fprintf(stderr, "  - %s\n", failure.c_str());
  }
  return metrics.passed ? kExitOk : kExitFailed;
}

}  // namespace

Command add_run_command(CLI::App& root) {
  CLI::App* app = root.add_subcommand(
      "run", "Teach a scenario's path, map it, repeat it in closed loop and score the drift");
  auto options = std::make_shared<RunOptions>();
  app->add_option("scenario", options->scenario, "scenario file (YAML)")->required();
  app->add_option("--set", options->sets, "override a field: key.path=value (repeatable)")
      ->take_all();
  app->add_option("--out", options->out, "run folder (default: runs/<scenario name>)")
      ->check(not_an_option());
  app->add_flag("--no-plots", options->no_plots, "do not draw the plots");
  app->add_flag("--quiet", options->quiet, "no progress line");
  app->footer(
      "Exit code 0: the run passed its thresholds; 1: it ran and failed them; 2: bad input.");
  return Command{app, [options]() { return run_scenario(*options); }};
}

}  // namespace minav::cli
