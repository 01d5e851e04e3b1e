// The local backend of minav sweep: worker threads, each supervising one run at a time.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

#include "tools/minav/sweep_backends.hpp"

namespace minav::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct Progress {
  std::mutex mutex;
  int total = 0;
  int skipped = 0;
  int done = 0;
  int passed = 0;
  int failed = 0;
  int crashed = 0;
  int running = 0;
};

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

}  // namespace

bool run_local_sweep(const engine::SweepPaths& paths, const engine::SweepManifest& manifest,
                     const LocalSweepOptions& options) {
  std::vector<const engine::SweepTask*> todo;
  Progress progress;
  progress.total = static_cast<int>(manifest.tasks.size());
  for (const engine::SweepTask& task : manifest.tasks) {
    if (options.resume && engine::task_is_complete(paths, task))
      ++progress.skipped;
    else
      todo.push_back(&task);
  }
  const bool terminal = options.progress && isatty(STDERR_FILENO) == 1;
  const auto start = Clock::now();
  std::atomic<std::size_t> next{0};
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const auto line = [&]() {
    // Called with the mutex held.
    const int ran = progress.done;
    const int left = static_cast<int>(todo.size()) - ran;
    const double t = elapsed();
    const std::string eta = ran > 0 ? clock_text(t / ran * left) : std::string("?");
    std::fprintf(stderr,
                 "\rminav sweep %s: %d/%d done (%d skipped), %d passed, %d failed, %d crashed, "
                 "%d running, %s elapsed, ETA %s  ",
                 manifest.name.c_str(), ran + progress.skipped, progress.total, progress.skipped,
                 progress.passed, progress.failed, progress.crashed, progress.running,
                 clock_text(t).c_str(), eta.c_str());
  };
  const auto worker = [&]() {
    while (!stop_requested()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size())
        return;
      {
        const std::lock_guard<std::mutex> lock(progress.mutex);
        ++progress.running;
      }
      const engine::TaskResult r = supervise_task(paths, *todo[i], options.run);
      const std::lock_guard<std::mutex> lock(progress.mutex);
      --progress.running;
      if (r.status == engine::TaskStatus::kPending)
        continue;
      ++progress.done;
      if (r.status == engine::TaskStatus::kPassed)
        ++progress.passed;
      else if (r.status == engine::TaskStatus::kFailed)
        ++progress.failed;
      else
        ++progress.crashed;
      if (!terminal && options.progress) {
        std::fprintf(stderr, "minav sweep %s: [%d/%zu] %s %s (%.1f s)\n", manifest.name.c_str(),
                     progress.done, todo.size(), todo[i]->id.c_str(), engine::to_string(r.status),
                     r.wall_time_s);
      }
    }
  };
  std::vector<std::thread> workers;
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
  for (int j = 0; j < jobs; ++j)
    workers.emplace_back(worker);
  if (terminal) {
    // Redraw until every worker has returned.
    while (true) {
      {
        const std::lock_guard<std::mutex> lock(progress.mutex);
        line();
        if (progress.done == static_cast<int>(todo.size()) ||
            (stop_requested() && progress.running == 0))
          break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
  }
  for (std::thread& w : workers)
    w.join();
  if (terminal) {
    const std::lock_guard<std::mutex> lock(progress.mutex);
    line();
    std::fputc('\n', stderr);
  }
  return !stop_requested();
}

}  // namespace minav::cli
