// Speed of the MI kernels and the registration at 640 x 480 on one core (Google Benchmark).
// Pairs: tests/data photographs, known shift, gain 0.6, offset +30, 20 % occluding patch.
#include <benchmark/benchmark.h>

#include "navigation/mi/mutual_information.hpp"
#include "navigation/registration/registration.hpp"
#include "tests/navigation/photo_pairs.hpp"

namespace {

using namespace minav::navigation;

const minav::test::PhotoPair& pair(size_t photo) {
  static const std::vector<minav::test::PhotoPair> pairs = {minav::test::make_pair(0, -7.3, 4.1),
                                                            minav::test::make_pair(1, 12.6, -3.4),
                                                            minav::test::make_pair(2, 3.7, 8.8)};
  return pairs[photo];
}

void BM_FineRegistration(benchmark::State& state) {
  const auto& p = pair(static_cast<size_t>(state.range(0)));
  const ReferenceImage ref(p.b);
  RegistrationWorkspace ws;
  double err = 0.0;
  for (auto _ : state) {
    const RegistrationResult r =
        register_translation(p.a, ref, RegistrationOptions::fine(), {}, &ws);
    err = std::hypot(r.tx - p.dx, r.ty - p.dy);
    benchmark::DoNotOptimize(r);
  }
  state.counters["error_px"] = err;
}
BENCHMARK(BM_FineRegistration)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_CoarseRegistration(benchmark::State& state) {
  const auto& p = pair(static_cast<size_t>(state.range(0)));
  const ReferenceImage ref(p.b);
  RegistrationWorkspace ws;
  double err = 0.0;
  for (auto _ : state) {
    const RegistrationResult r = register_translation(p.a, ref, RegistrationOptions::coarse(),
                                                      Translation{p.dx + 1.5, p.dy - 1.0}, &ws);
    err = std::hypot(r.tx - p.dx, r.ty - p.dy);
    benchmark::DoNotOptimize(r);
  }
  state.counters["error_px"] = err;
}
BENCHMARK(BM_CoarseRegistration)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_RotationDerivatives(benchmark::State& state) {
  const auto& p = pair(0);
  const CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 60.0);
  const ReferenceImage ref(p.b, k);
  const int level = static_cast<int>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(ref.rotation_derivatives(p.a, level));
}
BENCHMARK(BM_RotationDerivatives)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_PrepareReference(benchmark::State& state) {
  const auto& p = pair(0);
  const CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 60.0);
  for (auto _ : state)
    benchmark::DoNotOptimize(ReferenceImage(p.b, k));
}
BENCHMARK(BM_PrepareReference)->Unit(benchmark::kMillisecond);

void BM_MutualInformation(benchmark::State& state) {
  const auto& p = pair(0);
  for (auto _ : state)
    benchmark::DoNotOptimize(mutual_information(p.a, p.b));
}
BENCHMARK(BM_MutualInformation)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
