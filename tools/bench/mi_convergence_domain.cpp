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

int main(int argc, char** argv) {
  using namespace minav::navigation;
  const double max_shift = argc > 1 ? std::atof(argv[1]) : 72.0;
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
