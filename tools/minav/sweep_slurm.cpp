// The Slurm backend of minav sweep: job arrays whose tasks each run `minav sweep task`.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "engine/sweep/sweep_report.hpp"
#include "tools/minav/sweep_backends.hpp"

namespace minav::cli {
namespace {

namespace fs = std::filesystem;

// Runs a command without a shell; its stdout in `out`, its exit status returned (-1 when it
// could not start or a signal ended it). stderr goes to `err`.
int run_command(const std::vector<std::string>& args, std::string& out, std::string& err) {
  int out_pipe[2];
  int err_pipe[2];
  if (pipe(out_pipe) != 0)
    return -1;
  if (pipe(err_pipe) != 0) {
    close(out_pipe[0]);
    close(out_pipe[1]);
    return -1;
  }
  const pid_t pid = fork();
  if (pid < 0)
    return -1;
  if (pid == 0) {
    dup2(out_pipe[1], STDOUT_FILENO);
    dup2(err_pipe[1], STDERR_FILENO);
    close(out_pipe[0]);
    close(err_pipe[0]);
    close(out_pipe[1]);
    close(err_pipe[1]);
    std::vector<char*> argv;
    for (const std::string& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    std::fprintf(stderr, "cannot run %s\n", args[0].c_str());
    _exit(127);
  }
  close(out_pipe[1]);
  close(err_pipe[1]);
  // Read both pipes to the end (small outputs: one after the other cannot fill a pipe's buffer
  // for sbatch, squeue and scontrol, but read stderr on a thread to be safe).
  std::thread errors([&] {
    char buffer[4096];
    ssize_t n;
    while ((n = read(err_pipe[0], buffer, sizeof buffer)) > 0)
      err.append(buffer, static_cast<std::size_t>(n));
  });
  char buffer[4096];
  ssize_t n;
  while ((n = read(out_pipe[0], buffer, sizeof buffer)) > 0)
    out.append(buffer, static_cast<std::size_t>(n));
  errors.join();
  close(out_pipe[0]);
  close(err_pipe[0]);
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status))
    return -1;
  return WEXITSTATUS(status);
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r'))
    s.pop_back();
  return s;
}

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

}  // namespace

int slurm_max_array_size() {
  std::string out;
  std::string err;
  if (run_command({"scontrol", "show", "config"}, out, err) != 0)
    return 1001;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("MaxArraySize", 0) != 0)
      continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      break;
    try {
      const int v = std::stoi(line.substr(eq + 1));
      return v > 0 ? v : 1001;
    } catch (const std::exception&) {
      break;
    }
  }
  return 1001;
}

std::vector<std::pair<int, int>> array_chunks(int count, int max_size) {
  std::vector<std::pair<int, int>> chunks;
  max_size = std::max(1, max_size);
  for (int first = 0; first < count; first += max_size)
    chunks.emplace_back(first, std::min(max_size, count - first));
  return chunks;
}

std::vector<std::string> submit_slurm_sweep(const engine::SweepPaths& paths,
                                            const engine::SweepManifest& manifest,
                                            const SlurmSweepOptions& options) {
  const fs::path dir = fs::absolute(paths.dir);
  const fs::path slurm_dir = dir / "slurm";
  std::error_code ec;
  fs::create_directories(slurm_dir, ec);
  // Each array task finds its task from its offset and SLURM_ARRAY_TASK_ID.
  const fs::path script = slurm_dir / "task.sh";
  engine::write_file_atomically(
      script, "#!/bin/sh\n# One task of the minav sweep '" + manifest.name +
                  "': the array's offset plus the array task's index.\nexec " +
                  shell_quoted(options.minav) + " sweep task " + shell_quoted(dir.string()) +
                  " \"$((MINAV_SWEEP_OFFSET + SLURM_ARRAY_TASK_ID))\"\n");
  fs::permissions(script, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);

  const int count = static_cast<int>(manifest.tasks.size());
  const int max_size = slurm_max_array_size();
  std::vector<std::string> jobs;
  for (const auto& [first, size] : array_chunks(count, max_size)) {
    std::string array = "--array=0-" + std::to_string(size - 1);
    if (options.slurm.max_parallel > 0) {
      array += '%';
      array += std::to_string(options.slurm.max_parallel);
    }
    std::vector<std::string> args{"sbatch",
                                  "--parsable",
                                  "--job-name=minav-" + manifest.name,
                                  array,
                                  "--output=" + (slurm_dir / "%A_%a.out").string(),
                                  "--error=" + (slurm_dir / "%A_%a.err").string(),
                                  "--export=ALL,MINAV_SWEEP_OFFSET=" + std::to_string(first),
                                  "--cpus-per-task=" + std::to_string(options.slurm.cpus_per_task),
                                  "--chdir=" + dir.string()};
    if (!options.slurm.partition.empty())
      args.push_back("--partition=" + options.slurm.partition);
    if (!options.slurm.time_limit.empty())
      args.push_back("--time=" + options.slurm.time_limit);
    for (const std::string& extra : options.slurm.extra_args)
      args.push_back(extra);
    args.push_back(script.string());
    std::string out;
    std::string err;
    const int rc = run_command(args, out, err);
    if (rc != 0) {
      std::string shown;
      for (const std::string& a : args)
        shown += (shown.empty() ? "" : " ") + a;
      throw InputError(where_what("sbatch", "refused the array of tasks " + std::to_string(first) +
                                                "-" + std::to_string(first + size - 1) + " (exit " +
                                                std::to_string(rc) + "): " + trimmed(err) + " [" +
                                                shown + "]"));
    }
    // --parsable prints "jobid" or "jobid;cluster".
    std::string id = trimmed(out);
    if (const auto semi = id.find(';'); semi != std::string::npos)
      id.resize(semi);
    jobs.push_back(id);
  }
  std::string listed;
  for (const std::string& j : jobs)
    listed += j + "\n";
  engine::write_file_atomically(slurm_dir / "jobs.txt", listed);

  if (options.wait) {
    std::string ids;
    for (const std::string& j : jobs)
      ids += (ids.empty() ? "" : ",") + j;
    // squeue lists a job while any of its array tasks is pending or running; once the
    // controller has forgotten the jobs it says their ids are invalid. Any other failure (the
    // controller briefly unreachable) is tried again for a while.
    int failures = 0;
    while (!stop_requested()) {
      std::string out;
      std::string err;
      const int rc = run_command({"squeue", "-h", "-o", "%i", "-j", ids}, out, err);
      if (rc == 0 && trimmed(out).empty())
        break;
      if (rc != 0) {
        if (err.find("Invalid job id") != std::string::npos)
          break;
        if (++failures > 60) {
          std::fprintf(stderr, "minav sweep: squeue keeps failing (%s); not waiting any longer\n",
                       trimmed(err).c_str());
          break;
        }
      } else {
        failures = 0;
      }
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
  }
  return jobs;
}

}  // namespace minav::cli
