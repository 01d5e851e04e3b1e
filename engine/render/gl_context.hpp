#pragma once

#include <memory>
#include <string>
#include <thread>

namespace minav::render {

/// Which off-screen OpenGL implementation creates the context. OSMesa is the default; the
/// EGL surfaceless platform is the way forward once OSMesa is gone (Mesa 25.1 removed it).
enum class GlBackend { kOsmesa, kEglSurfaceless };

/// Parses "osmesa" or "egl"; throws minav::InputError otherwise.
[[nodiscard]] GlBackend parse_gl_backend(const std::string& name);

/// The backend name as parse_gl_backend() accepts it.
[[nodiscard]] std::string to_string(GlBackend backend);

/// True when this build can create contexts of that backend (EGL is optional at build time).
[[nodiscard]] bool gl_backend_available(GlBackend backend);

/// Starts loading the OSMesa library (with LLVM, about 0.05 s of page faults, relocations and
/// static constructors) on a thread of its own while the caller goes on, e.g. reads its scenario
/// and loads the world; the first OSMesa context waits for it. minav loads OSMesa with dlopen, on
/// first need, so that commands which never render do not pay for it. Lives as long as the
/// loading: the destructor waits for it to end. Doing nothing when the library is loaded.
class GlPreload {
 public:
  GlPreload();
  ~GlPreload();
  GlPreload(const GlPreload&) = delete;
  GlPreload& operator=(const GlPreload&) = delete;

 private:
  std::thread thread_;
};

namespace internal {

/// llvmpipe's rasterizer threads for this process when the environment does not choose them
/// (LP_NUM_THREADS): one more than the CPUs the process may use, where llvmpipe would start one
/// per CPU. On a virtual machine a CPU left idle for a millisecond halts, and the rasterizer
/// thread woken onto it starts late; with the extra thread a frame after 1.5-4 ms of one busy
/// thread renders in 2.2 ms instead of 2.4-2.7 ms on two CPUs (bench_render gapped/), and the
/// same frame back to back as fast. The images are the same bytes for any thread count. With one
/// CPU nothing is set (llvmpipe keeps its own default). Sets the variable once,
/// before the first context: llvmpipe reads it when it creates its screen. GlPreload calls it
/// before it starts its thread, so that no other thread of minav runs while it does.
void default_rasterizer_threads();

/// An OpenGL 3.3 core context with no window. Rendering goes to framebuffer objects, so the
/// backend only has to create the context, make it current and resolve entry points.
class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Makes the context current on the calling thread.
  virtual void make_current() = 0;
  /// Resolves an OpenGL entry point; nullptr when unknown.
  virtual void* proc_address(const char* name) = 0;
  /// A short description (backend, renderer string is queried separately).
  [[nodiscard]] virtual std::string backend_name() const = 0;
};

/// Creates a context; throws std::runtime_error with the reason when the backend fails.
[[nodiscard]] std::unique_ptr<GlContext> create_gl_context(GlBackend backend);

}  // namespace internal
}  // namespace minav::render
