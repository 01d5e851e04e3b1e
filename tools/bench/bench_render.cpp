// Frames per second of the renderer: 640 x 480 gray with readback, one benchmark per world and
// variant (default, trilinear, per-fragment lighting, nearest_minification, two-sided: without
// back-face culling). On a shared machine
// read cpu_ms_per_frame (CPU of the whole process, all llvmpipe threads) rather than the CPU
// column, which counts the calling thread only.
// The gapped/ benchmarks time each frame after the calling thread has been busy alone for a few
// milliseconds, as the repeat's physics is before each frame: the other core idles meanwhile, and
// on a virtual machine a rasterizer thread that must wake a halted CPU starts late.
// Run: build/bin/bench_render [--benchmark_filter=room] (LP_NUM_THREADS sets llvmpipe threads).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>

#include "engine/render/camera.hpp"
#include "engine/render/renderer.hpp"
#include "engine/world/world.hpp"

namespace {

using namespace minav;

// CPU time of the whole process (all llvmpipe threads), seconds: on a shared machine this is
// steadier than wall-clock time.
double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// A few poses along each world's taught path, cycled, so the figure is not one lucky view.
struct Case {
  const char* name;
  double x0, y0, x1, y1, yaw_deg;
};

constexpr Case kCases[] = {{"room", 1.0, 1.5, 6.5, 1.5, 0.0},
                           {"corridor", 1.0, 0.0, 29.0, 0.0, 0.0},
                           {"room_corridor", 5.0, 3.0, 5.0, 7.1, 90.0},
                           {"corridor_windows", 1.0, 0.0, 29.5, 0.0, 0.0}};

// Keeps the calling thread busy for `ms` milliseconds (the other cores may go idle).
void busy_for(double ms) {
  const auto until =
      std::chrono::steady_clock::now() + std::chrono::duration<double, std::milli>(ms);
  while (std::chrono::steady_clock::now() < until) {
  }
}

// gap_ms > 0: each frame is timed alone (manual time), after busy_for(gap_ms).
void render_world(benchmark::State& state, const Case& c, render::RenderOptions options,
                  double gap_ms = 0.0) {
  const std::string path =
      std::string(MINAV_SOURCE_DIR) + "/worlds/" + c.name + "/" + c.name + ".glb";
  const world::World w = world::load_world(path);
  if (const char* b = std::getenv("MINAV_GL_BACKEND")) {
    options.backend = render::parse_gl_backend(b);
  }
  render::Renderer renderer(w, render::PinholeCamera::from_hfov(640, 480, 60.0), options);
  const Eigen::Isometry3d X_RC = render::CameraMount{}.X_RC();
  cv::Mat image;
  renderer.render_gray_into(X_RC, image);  // warm-up: shader compilation, framebuffer
  int i = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    const double s = (i++ % 16) / 15.0;
    const Eigen::Isometry3d X_WR = render::planar_pose(
        c.x0 + s * (c.x1 - c.x0), c.y0 + s * (c.y1 - c.y0), c.yaw_deg * M_PI / 180.0);
    if (gap_ms > 0.0) {
      busy_for(gap_ms);
      const auto t0 = std::chrono::steady_clock::now();
      renderer.render_gray_into(X_WR * X_RC, image);
      state.SetIterationTime(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    } else {
      renderer.render_gray_into(X_WR * X_RC, image);
    }
    benchmark::DoNotOptimize(image.data);
  }
  // With gaps the process's CPU and the rate would include them.
  if (gap_ms <= 0.0) {
    state.counters["cpu_ms_per_frame"] =
        1e3 * (process_cpu_s() - cpu0) / static_cast<double>(state.iterations());
    state.counters["fps"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  }
  state.SetLabel(renderer.description());
}

}  // namespace

int main(int argc, char** argv) {
  struct Variant {
    const char* name;
    bool per_fragment, trilinear, nearest_min, two_sided;
  };
  const Variant variants[] = {{"gray640x480", false, false, false, false},
                              {"gray640x480_trilinear", false, true, false, false},
                              {"gray640x480_per_fragment", true, false, false, false},
                              {"gray640x480_nearest_min", false, false, true, false},
                              {"gray640x480_two_sided", false, false, false, true}};
  for (const Variant& v : variants) {
    for (const Case& c : kCases) {
      benchmark::RegisterBenchmark((std::string(v.name) + "/" + c.name).c_str(),
                                   [&c, v](benchmark::State& s) {
                                     render::RenderOptions o;
                                     o.per_fragment_lighting = v.per_fragment;
                                     o.trilinear_filtering = v.trilinear;
                                     o.nearest_minification = v.nearest_min;
                                     o.back_face_culling = !v.two_sided;
                                     render_world(s, c, o);
                                   })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  // The default variant after 0.5, 1.5 and 4 ms of one busy thread, on the room_corridor world.
  for (const double gap_ms : {0.5, 1.5, 4.0}) {
    const Case& c = kCases[2];
    benchmark::RegisterBenchmark(
        ("gapped/" + std::string(c.name) + "/" + std::to_string(static_cast<int>(gap_ms * 1000)) +
         "us")
            .c_str(),
        [&c, gap_ms](benchmark::State& s) { render_world(s, c, render::RenderOptions{}, gap_ms); })
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
