#include "tools/minav/plotting.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "core/log.hpp"

namespace minav::cli {
namespace {

std::string python_interpreter() {
  if (const char* chosen = std::getenv("MINAV_PYTHON"); chosen != nullptr && *chosen != '\0') {
    return chosen;
  }
  // Debian's interpreter is the one with python3-matplotlib; a pyenv python3 may lack it.
  if (access("/usr/bin/python3", X_OK) == 0)
    return "/usr/bin/python3";
  return "python3";
}

std::filesystem::path plot_script() {
  if (const char* dir = std::getenv("MINAV_PLOT_DIR"); dir != nullptr && *dir != '\0') {
    return std::filesystem::path(dir) / "plot_run.py";
  }
  return std::filesystem::path(MINAV_PLOT_DIR) / "plot_run.py";
}

}  // namespace

bool plot_run(const std::filesystem::path& run_dir) {
  const std::string python = python_interpreter();
  const std::string script = plot_script().string();
  const std::string dir = run_dir.string();
  const pid_t child = fork();
  if (child < 0) {
    log::warning("plots: cannot start " + python);
    return false;
  }
  if (child == 0) {
    std::vector<char*> argv{const_cast<char*>(python.c_str()), const_cast<char*>(script.c_str()),
                            const_cast<char*>(dir.c_str()), nullptr};
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(child, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    log::warning("plots: " + python + " " + script + " " + dir + " failed (exit status " +
                 std::to_string(WEXITSTATUS(status)) + ")");
    return false;
  }
  return true;
}

}  // namespace minav::cli
