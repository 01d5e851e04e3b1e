// Convergence domain of the registration: the largest horizontal shift recovered (error <= 0.2 px)
// from a zero initial guess, for each pyramid depth, without and with the top-level search, on
// the photo pairs (gain 0.6, offset +30, 20 % occluding patch; ty = 1.3 px). A depth's figure is
// the largest D such that every |dx| <= D tried (steps of 4 px, both signs, all photos) passed.
// Usage: bench_mi_domain [max_shift_px]
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "navigation/registration/registration.hpp"
#include "tests/navigation/photo_pairs.hpp"

namespace {

// The whole of `text` as a shift in [4, 300] pixels (the shifts tried go in steps of 4).
bool parse_shift(const char* text, double& out) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(v >= 4.0 && v <= 300.0))
    return false;
  out = v;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace minav::navigation;
  double max_shift = 72.0;
  if (argc > 2 || (argc == 2 && !parse_shift(argv[1], max_shift))) {
    std::fprintf(stderr,
                 "bench_mi_domain: expected at most one argument, the largest shift in pixels "
                 "(a number in [4, 300]), got '%s'\nUsage: bench_mi_domain [max_shift_px]\n",
                 argc > 1 ? argv[argc > 2 ? 2 : 1] : "");
    return 2;
  }
  std::printf("levels  search  largest |dx| recovered (px)  first failure\n");
  for (const bool search : {false, true}) {
    for (int levels = 1; levels <= 4; ++levels) {
      RegistrationOptions o = RegistrationOptions::fine();
      o.levels = levels;
      if (!search)
        o.search_x_px = o.search_y_px = 0.0;
      double recovered = 0.0;
      char failure[160] = "none";
      bool ok = true;
      for (double d = 4.0; d <= max_shift && ok; d += 4.0) {
        for (size_t photo = 0; photo < 3 && ok; ++photo) {
          for (const double sign : {-1.0, 1.0}) {
            const minav::test::PhotoPair p = minav::test::make_pair(photo, sign * d + 0.37, 1.3);
            const RegistrationResult r = register_translation(p.a, p.b, o);
            const double err = std::hypot(r.tx - p.dx, r.ty - p.dy);
            if (err > 0.2) {
              std::snprintf(failure, sizeof failure, "photo %zu dx %+.2f -> %+.2f, %+.2f", photo,
                            p.dx, r.tx, r.ty);
              ok = false;
              break;
            }
          }
        }
        if (ok)
          recovered = d + 0.37;
      }
      std::printf("%6d  %6s  %26.2f  %s\n", levels, search ? "yes" : "no", recovered, failure);
      std::fflush(stdout);
    }
  }
  return 0;
}
