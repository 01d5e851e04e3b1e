// Per-frame cost of the navigation stack at 640 x 480 on one core: Navigator::step on a sequence
// of views cut from a photograph along a taught path (tests/data/navigation/panorama.png).
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "navigation/localization/initial_localization.hpp"
#include "navigation/navigator.hpp"
#include "tests/navigation/panorama_map.hpp"

namespace {

using minav::navigation::KeyImageMap;
using minav::navigation::NavigationCommand;
using minav::navigation::Navigator;
using minav::navigation::NavigatorParameters;
using minav::navigation::NavigatorState;
using minav::navigation::testing::PanoramaPath;
using minav::navigation::testing::PanoramaViews;

struct Fixture {
  PanoramaViews views{640, 480, 60.0, 1.5};
  KeyImageMap map;
  std::vector<cv::Mat> frames;  // a repeat run: between taught frames, 2 degrees off

  Fixture() {
    map = minav::navigation::testing::map_panorama_path(views);
    const PanoramaPath path;
    for (double p = 0.5; p < PanoramaPath::kFrames - 1; p += 1.0) {
      frames.push_back(
          minav::navigation::testing::path_view(views, path, p, 2.0 * PanoramaPath::kDeg));
    }
  }
  static Fixture& get() {
    static Fixture fixture;
    return fixture;
  }
};

// Steady state: every frame after the initial localization (two coarse registrations, two sets of
// ω derivatives, the rules).
void BM_NavigatorStep(benchmark::State& state) {
  Fixture& f = Fixture::get();
  std::unique_ptr<Navigator> navigator;
  std::size_t i = 0;
  double t = 0.0;
  for (auto _ : state) {
    if (!navigator || i == f.frames.size() || navigator->state() == NavigatorState::kFinished) {
      state.PauseTiming();
      navigator = std::make_unique<Navigator>(f.map, NavigatorParameters{});
      i = 0;
      (void)navigator->step(f.frames[i++], t += 0.2);  // initial localization, not timed
      state.ResumeTiming();
    }
    const NavigationCommand c = navigator->step(f.frames[i++], t += 0.2);
    benchmark::DoNotOptimize(c.omega_radps);
  }
  state.counters["key_images"] = static_cast<double>(f.map.key_images.size());
}
BENCHMARK(BM_NavigatorStep)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The first frame: fine registration against every key image.
void BM_InitialLocalization(benchmark::State& state) {
  Fixture& f = Fixture::get();
  double t = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    Navigator navigator(f.map, NavigatorParameters{});
    state.ResumeTiming();
    const NavigationCommand c = navigator.step(f.frames[f.frames.size() / 2], t += 0.2);
    benchmark::DoNotOptimize(c.next);
  }
  state.counters["key_images"] = static_cast<double>(f.map.key_images.size());
}
BENCHMARK(BM_InitialLocalization)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
