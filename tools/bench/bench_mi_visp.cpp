// Side by side with ViSP's MI template tracker (vpTemplateTrackerMIInverseCompositional with
// vpTemplateTrackerWarpTranslation; Debian libvisp-tt-mi-dev) on the pairs of bench_mi: same bins
// (8), cubic B-spline (ViSP's BSPLINE_FOURTH_ORDER), 3 pyramid levels down to full resolution.
// Built only when ViSP is found. Counters: error_px (distance to the true shift).
#include <benchmark/benchmark.h>
#include <cmath>
#include <memory>

#include "navigation/mi/mutual_information.hpp"
#include "navigation/registration/registration.hpp"
#include "tests/navigation/photo_pairs.hpp"
#include "tools/bench/visp_runner.hpp"

namespace {

using namespace minav::navigation;

const minav::test::PhotoPair& pair(size_t photo) {
  static const std::vector<minav::test::PhotoPair> pairs = {minav::test::make_pair(0, -7.3, 4.1),
                                                            minav::test::make_pair(1, 12.6, -3.4),
                                                            minav::test::make_pair(2, 3.7, 8.8)};
  return pairs[photo];
}

void BM_VispMIInverseCompositional(benchmark::State& state) {
  const auto& p = pair(static_cast<size_t>(state.range(0)));
  minav::bench::VispResult r;
  for (auto _ : state) {
    r = minav::bench::visp_register(p.a.data, p.b.data, p.a.cols, p.a.rows, 8, 3);
    benchmark::DoNotOptimize(r);
  }
  state.counters["error_px"] = std::hypot(r.tx - p.dx, r.ty - p.dy);
  state.counters["tx"] = r.tx;
  state.counters["ty"] = r.ty;
}
BENCHMARK(BM_VispMIInverseCompositional)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

// minav with the same work per call: prepare the reference, then one fine registration.
void BM_MinavPrepareAndRegister(benchmark::State& state) {
  const auto& p = pair(static_cast<size_t>(state.range(0)));
  RegistrationResult r;
  RegistrationWorkspace ws;
  for (auto _ : state) {
    const ReferenceImage ref(p.b);
    r = register_translation(p.a, ref, RegistrationOptions::fine(), {}, &ws);
    benchmark::DoNotOptimize(r);
  }
  state.counters["error_px"] = std::hypot(r.tx - p.dx, r.ty - p.dy);
}
BENCHMARK(BM_MinavPrepareAndRegister)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
