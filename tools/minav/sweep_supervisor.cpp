// One task of a sweep, run and watched as a child process.
#include "tools/minav/sweep_supervisor.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "core/error.hpp"

extern char** environ;

namespace minav::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop = 0;

void on_stop_signal(int) {
  g_stop = 1;
}

// The last `max_lines` lines of a file, at most 4 kB of it.
std::string tail_of(const fs::path& file, int max_lines) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    return {};
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 4096);
  in.seekg(from);
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  if (from > 0) {
    const auto nl = s.find('\n');
    s = nl == std::string::npos ? s : s.substr(nl + 1);
  }
  // Progress lines redrawn with '\r' keep only their last state.
  std::string lines;
  std::vector<std::string> kept;
  std::istringstream in_lines(s);
  for (std::string line; std::getline(in_lines, line);) {
    if (const auto cr = line.rfind('\r'); cr != std::string::npos)
      line = line.substr(cr + 1);
    kept.push_back(line);
  }
  const std::size_t first =
      kept.size() > static_cast<std::size_t>(max_lines) ? kept.size() - max_lines : 0;
  for (std::size_t i = first; i < kept.size(); ++i)
    lines += kept[i] + "\n";
  return lines;
}

double cpu_seconds(const rusage& u) {
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Waits for `pid` for at most `seconds`; true when it ended (status and usage filled).
bool wait_for(pid_t pid, double seconds, int& status, rusage& usage) {
  const auto until = Clock::now() + std::chrono::duration<double>(seconds);
  while (true) {
    const pid_t r = wait4(pid, &status, WNOHANG, &usage);
    if (r == pid)
      return true;
    if (r < 0 && errno != EINTR)
      return true;
    if (Clock::now() >= until)
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// Ends the run's process group: SIGTERM, then SIGKILL after a grace period.
void end_group(pid_t pid, int& status, rusage& usage) {
  kill(-pid, SIGTERM);
  if (!wait_for(pid, 5.0, status, usage)) {
    kill(-pid, SIGKILL);
    (void)wait_for(pid, 1e9, status, usage);
  }
  // What the run started (the plotter) goes with it.
  kill(-pid, SIGKILL);
}

}  // namespace

bool stop_requested() {
  return g_stop != 0;
}

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

std::string this_executable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("minav") : self.string();
}

engine::TaskResult supervise_task(const engine::SweepPaths& paths, const engine::SweepTask& task,
                                  const TaskRunOptions& options) {
  engine::TaskResult result;
  result.id = task.id;
  result.hash = task.hash;
  std::error_code ec;
  const fs::path result_file = paths.result(task.id);
  fs::remove(result_file, ec);
  const fs::path log_file = paths.log(task.id);
  fs::create_directories(log_file.parent_path(), ec);
  fs::create_directories(paths.run_dir(task.id).parent_path(), ec);

  const std::string task_file = paths.task_file(task.id).string();
  const std::string run_dir = paths.run_dir(task.id).string();
  std::vector<std::string> args{options.minav, "run", task_file, "--out", run_dir, "--quiet"};
  if (!options.plots)
    args.emplace_back("--no-plots");
  std::vector<char*> argv;
  for (std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  // A group of its own: a terminal's Ctrl-C reaches the sweep, which ends its runs in order,
  // and a timeout ends the run together with its plotter.
  posix_spawnattr_setpgroup(&attributes, 0);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);

  const auto start = Clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &files, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) {
    result.status = engine::TaskStatus::kError;
    result.stderr_tail = "cannot start " + options.minav + ": " + std::strerror(spawned) + "\n";
    engine::write_file_atomically(result_file, engine::task_result_json(result));
    return result;
  }

  int status = 0;
  rusage usage{};
  bool ended = false;
  bool timed_out = false;
  bool stopped = false;
  while (!ended) {
    ended = wait_for(pid, 0.1, status, usage);
    if (ended)
      break;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (stop_requested()) {
      stopped = true;
    } else if (options.timeout_s > 0.0 && elapsed > options.timeout_s) {
      timed_out = true;
    }
    if (stopped || timed_out) {
      end_group(pid, status, usage);
      ended = true;
    }
  }
  if (!timed_out && !stopped)
    kill(-pid, SIGKILL);  // Nothing of the run outlives it.
  result.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  result.cpu_time_s = cpu_seconds(usage);
  if (stopped) {
    result.status = engine::TaskStatus::kPending;
    return result;
  }
  result.stderr_tail = tail_of(log_file, 20);
  if (timed_out) {
    result.status = engine::TaskStatus::kTimeout;
    result.stderr_tail +=
        "(ended after the task's limit of " + number_text(options.timeout_s) + " s)\n";
  } else if (WIFSIGNALED(status)) {
    result.status = engine::TaskStatus::kCrashed;
    result.signal = WTERMSIG(status);
  } else {
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    switch (result.exit_code) {
      case 0:
        result.status = engine::TaskStatus::kPassed;
        break;
      case 1:
        result.status = engine::TaskStatus::kFailed;
        break;
      case 3:
        result.status = engine::TaskStatus::kCrashed;
        break;
      default:
        result.status = engine::TaskStatus::kError;
    }
  }
  engine::write_file_atomically(result_file, engine::task_result_json(result));
  return result;
}

}  // namespace minav::cli
