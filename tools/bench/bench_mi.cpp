// Speed of the MI kernels and the registration at 640 x 480 on one core (Google Benchmark).
// Pairs: tests/data photographs, known shift, gain 0.6, offset +30, 20 % occluding patch.
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "navigation/mi/kernels.hpp"
#include "navigation/mi/mutual_information.hpp"
#include "navigation/mi/zoom_warp.hpp"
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

// One histogram evaluation of the translation kernels (8 bins) at a fractional shift: pyramid
// level range(0) (0: 640 x 480), order range(1) (0 value, 1 gradient, 2 Hessian, 3 Hessian from
// half the rows). The registrations' inner step; the "Mpx_per_s" counter is its pixel rate.
void BM_TranslationHistograms(benchmark::State& state) {
  namespace in = minav::navigation::internal;
  const auto& p = pair(0);
  const int level = static_cast<int>(state.range(0));
  const auto order = static_cast<in::Order>(state.range(1));
  constexpr int kBins = 8;
  const ReferenceImage ref(p.b, ReferenceOptions{kBins, level + 1});
  cv::Mat scaled;
  in::scale_image(p.a, kBins, scaled);
  for (int l = 0; l < level; ++l)
    cv::pyrDown(cv::Mat(scaled), scaled);
  in::PaddedImage cur;
  in::pad_image(scaled, cur);
  in::HistogramScratch scratch;
  in::Evaluation e;
  const double s = std::ldexp(1.0, -level);
  const ReferenceImage::Level& lvl =
      order == in::Order::kValue ? ref.level_codes(level) : ref.level(level);
  for (auto _ : state) {
    in::evaluate_translation(lvl, kBins, cur, p.dx * s + 0.3, p.dy * s - 0.2, order, 1, scratch, e);
    benchmark::DoNotOptimize(e);
  }
  state.counters["Mpx_per_s"] = benchmark::Counter(
      static_cast<double>(lvl.width) * lvl.height * static_cast<double>(state.iterations()) * 1e-6,
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TranslationHistograms)
    ->ArgsProduct({{0}, {0}})
    ->ArgsProduct({{1, 2, 3}, {0, 1, 2, 3}})
    ->Unit(benchmark::kMicrosecond);

// The key-image tracking's zoom warp (zoom 1.04 about the centre and a fractional shift) of a
// photo at 160 x 120 (the reduced images) or 640 x 480: range(0) 0 cv::warpAffine, 1
// internal::warp_axis_aligned (the same bytes).
void BM_ZoomWarp(benchmark::State& state) {
  const bool exact = state.range(0) == 1;
  cv::Mat image = pair(0).a;
  for (int l = 0; l < state.range(1); ++l)
    cv::pyrDown(cv::Mat(image), image);
  const double zoom = 1.0404;
  const double cx = 0.5 * (image.cols - 1);
  const double cy = 0.5 * (image.rows - 1);
  const cv::Matx23d m(zoom, 0.0, (1.0 - zoom) * cx + 0.3, 0.0, zoom, (1.0 - zoom) * cy - 0.2);
  cv::Mat out;
  for (auto _ : state) {
    if (exact)
      minav::navigation::internal::warp_axis_aligned(image, out, m);
    else
      cv::warpAffine(image, out, m, image.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    benchmark::DoNotOptimize(out.data);
  }
}
BENCHMARK(BM_ZoomWarp)->ArgsProduct({{0, 1}, {2, 0}})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
