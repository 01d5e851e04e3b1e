// The cost of first writes to memory on this machine: maps 128 MB three times over and writes
// one byte per 4 kB page, with 4 kB pages and with transparent huge pages (MADV_HUGEPAGE),
// unmapping after each round. On a virtual machine that traps every page-table change, a 4 kB
// fault costs the same in every round; a huge page costs most the first time the process uses
// the memory. Run: build/bin/bench_page_faults
#include <sys/mman.h>

#include <chrono>
#include <cstdint>
#include <cstdio>

int main(int argc, char** argv) {
  if (argc > 1) {
    std::fprintf(stderr, "bench_page_faults: expected no arguments, got '%s'\n", argv[1]);
    return 2;
  }
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  constexpr std::size_t kLength = std::size_t{128} << 20;
  for (int round = 0; round < 3; ++round) {
    for (const bool huge : {false, true}) {
      void* p = mmap(nullptr, kLength + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                     -1, 0);
      if (p == MAP_FAILED) {
        std::perror("mmap");
        return 1;
      }
      auto* a = reinterpret_cast<volatile char*>((reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) &
                                                 ~(kHuge - 1));
      (void)madvise(const_cast<char*>(a), kLength, huge ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
      const auto t0 = std::chrono::steady_clock::now();
      for (std::size_t i = 0; i < kLength; i += 4096)
        a[i] = 1;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("round %d, %s: %.3f s, %.2f us per 4 kB\n", round,
                  huge ? "huge pages" : "4 kB pages", s, s * 1e6 / (kLength / 4096));
      munmap(p, kLength + kHuge);
    }
  }
  return 0;
}
