// The minav command-line interface: one subcommand per job (drive, render, register, ...).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <opencv2/core/utility.hpp>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "tools/minav/command.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

namespace {

// The main thread's heap on transparent huge pages. A page fault is expensive on the virtual
// machine this testbed is measured on (11-16 us per 4 kB page; a 2 MB page costs 0.3 us per 4 kB
// of it once the machine has used that memory before, up to 15 us the first time), and the main
// thread allocates the world's textures, llvmpipe's copies of them and its scenes, and the
// physics worlds: 57 MB of huge pages on room_corridor. So the main heap's next 64 MB are
// reserved here once (address space only: a page is backed when first written) and advised for
// huge pages, and the allocator keeps what is freed (trim threshold) and maps no block on its own
// (every thread's large blocks come from its heap). The heap grows past the reserve in 64 MB
// steps on ordinary pages. Without transparent huge pages the advice does nothing. The other
// threads keep their own heaps: one heap for all slowed the repeat in trials.
void heap_on_huge_pages() {
  constexpr std::size_t kReserved = std::size_t{64} << 20;
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, static_cast<int>(kReserved));
  void* block = std::malloc(kReserved);
  if (block == nullptr)
    return;
  const auto begin = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + kReserved) & ~(kHugePage - 1);
  (void)madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  std::free(block);
}

}  // namespace

int main(int argc, char** argv) {
  heap_on_huge_pages();
  // The run spreads its own work over the cores (mapping thread, paired registrations, the
  // renderer's threads); OpenCV's pool on top only spun its idle workers against them.
  cv::setNumThreads(1);
  using namespace minav::cli;
  CLI::App root{
      "minav: a closed-loop testbed for appearance-based navigation by mutual information"};
  root.require_subcommand(1);
  root.set_version_flag("--version", "minav 0.1.0");

  std::vector<Command> commands;
  commands.push_back(add_drive_command(root));
  commands.push_back(add_render_command(root));
  commands.push_back(add_register_command(root));
  commands.push_back(add_map_command(root));
  commands.push_back(add_localize_command(root));
  commands.push_back(add_run_command(root));
  commands.push_back(add_validate_command(root));
  commands.push_back(add_sweep_command(root));

  // CLI11 answers a mistyped command with "A subcommand is required"; name it and the commands.
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const Command& command : commands) {
      known = known || command.app->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + command.app->get_name();
    }
    if (!known) {
      std::fprintf(stderr, "minav: error: unknown command '%s' (expected one of: %s)\n", argv[1],
                   names.c_str());
      return kExitBadInput;
    }
  }
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    root.exit(e);
    return kExitBadInput;
  }

  try {
    for (const Command& command : commands) {
      if (command.app->parsed())
        return command.run();
    }
  } catch (const minav::InputError& e) {
    std::fprintf(stderr, "minav: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "minav: internal error: %s\n", e.what());
    return 3;
  }
  return kExitBadInput;
}
