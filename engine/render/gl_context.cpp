#include "engine/render/gl_context.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <sched.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <vector>

#include "core/error.hpp"

#ifdef MINAV_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

#if defined(__SANITIZE_ADDRESS__)
// OSMesa keeps the framebuffer it creates for each context in a global list that it never
// frees (and Mesa's EGL/LLVM keep a few allocations until exit): not leaks of ours, so
// LeakSanitizer is told to ignore what these libraries allocate.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\nleak:libEGL_mesa.so\nleak:swrast_dri.so\nleak:libLLVM\n";
}
#endif

namespace minav::render {

GlBackend parse_gl_backend(const std::string& name) {
  if (name == "osmesa")
    return GlBackend::kOsmesa;
  if (name == "egl")
    return GlBackend::kEglSurfaceless;
  throw InputError("GL backend: expected 'osmesa' or 'egl', got '" + name + "'");
}

std::string to_string(GlBackend backend) {
  return backend == GlBackend::kOsmesa ? "osmesa" : "egl";
}

bool gl_backend_available(GlBackend backend) {
#ifdef MINAV_HAVE_EGL
  (void)backend;
  return true;
#else
  return backend == GlBackend::kOsmesa;
#endif
}

namespace internal {
namespace {

// OSMesa's entry points, from the library loaded at run time (dlopen): linked, it and LLVM load
// before main() in every minav command.
struct OsmesaApi {
  OSMesaContext (*create_context_attribs)(const int*, OSMesaContext) = nullptr;
  void (*destroy_context)(OSMesaContext) = nullptr;
  OSMesaContext (*get_current_context)() = nullptr;
  GLboolean (*make_current)(OSMesaContext, void*, GLenum, GLsizei, GLsizei) = nullptr;
  OSMESAproc (*get_proc_address)(const char*) = nullptr;
  std::string error;  // why the library or an entry point is missing; "" when all are there
};

OsmesaApi load_osmesa() {
  OsmesaApi api;
  // Never closed: Mesa and LLVM keep state until exit.
  void* library = dlopen(MINAV_OSMESA_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = dlerror();
    api.error = std::string("cannot load ") + MINAV_OSMESA_SONAME + ": " +
                (why != nullptr ? why : "unknown error");
    return api;
  }
  const auto resolve = [&](auto& entry, const char* name) {
    entry = reinterpret_cast<std::remove_reference_t<decltype(entry)>>(dlsym(library, name));
    if (entry == nullptr && api.error.empty())
      api.error = std::string(MINAV_OSMESA_SONAME) + " has no " + name;
  };
  resolve(api.create_context_attribs, "OSMesaCreateContextAttribs");
  resolve(api.destroy_context, "OSMesaDestroyContext");
  resolve(api.get_current_context, "OSMesaGetCurrentContext");
  resolve(api.make_current, "OSMesaMakeCurrent");
  resolve(api.get_proc_address, "OSMesaGetProcAddress");
  return api;
}

// Loaded once per process, by whichever thread asks first; the others wait for it.
const OsmesaApi& osmesa() {
  static const OsmesaApi api = load_osmesa();
  return api;
}

// Which of our contexts is current on this thread. Each backend only knows its own current
// context, so with an OSMesa and an EGL renderer in one thread neither could tell that the
// other took over; this one pointer can.
thread_local const GlContext* t_current = nullptr;

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    if (!api_.error.empty())
      throw std::runtime_error("OSMesa: " + api_.error);
    context_ = api_.create_context_attribs(attribs, nullptr);
    if (context_ == nullptr) {
      throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
    }
    // The default framebuffer is never drawn to (rendering goes to an FBO); OSMesa still wants
    // a colour buffer to make the context current.
    buffer_.assign(4 * 4 * 4, 0);
  }
  ~OsmesaContext() override {
    if (t_current == this)
      t_current = nullptr;
    api_.destroy_context(context_);
  }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void make_current() override {
    if (api_.get_current_context() == context_)
      return;
    if (!api_.make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, 4, 4)) {
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
  }
  void* proc_address(const char* name) override {
    return reinterpret_cast<void*>(api_.get_proc_address(name));
  }
  [[nodiscard]] std::string backend_name() const override { return "osmesa"; }

 private:
  const OsmesaApi& api_ = osmesa();
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

#ifdef MINAV_HAVE_EGL
class EglContext final : public GlContext {
 public:
  EglContext() {
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr) {
      throw std::runtime_error("EGL: eglGetPlatformDisplayEXT is not available");
    }
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr)) {
      throw std::runtime_error("EGL: cannot initialise the surfaceless platform");
    }
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count < 1) {
      config = nullptr;  // EGL_KHR_no_config_context: surfaceless needs no config.
    }
    if (!eglBindAPI(EGL_OPENGL_API))
      throw std::runtime_error("EGL: cannot bind OpenGL");
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) {
      throw std::runtime_error("EGL: cannot create an OpenGL 3.3 core context");
    }
  }
  ~EglContext() override {
    if (t_current == this)
      t_current = nullptr;
    if (eglGetCurrentContext() == context_) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display_, context_);
    // No eglTerminate: every renderer gets the same surfaceless display, and terminating it
    // would pull it from under the other renderers' contexts.
  }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void make_current() override {
    if (eglGetCurrentContext() == context_)
      return;
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw std::runtime_error("EGL: cannot make the context current");
    }
  }
  void* proc_address(const char* name) override {
    return reinterpret_cast<void*>(eglGetProcAddress(name));
  }
  [[nodiscard]] std::string backend_name() const override { return "egl"; }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};
#endif

}  // namespace

}  // namespace internal

namespace internal {

void default_rasterizer_threads() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (std::getenv("LP_NUM_THREADS") != nullptr)
      return;
    cpu_set_t cpus;
    CPU_ZERO(&cpus);
    const int count = sched_getaffinity(0, sizeof cpus, &cpus) == 0
                          ? CPU_COUNT(&cpus)
                          : static_cast<int>(std::thread::hardware_concurrency());
    if (count >= 2)
      (void)setenv("LP_NUM_THREADS", std::to_string(count + 1).c_str(), 0);
  });
}

}  // namespace internal

GlPreload::GlPreload() {
  internal::default_rasterizer_threads();
  thread_ = std::thread([] { (void)internal::osmesa(); });
}

GlPreload::~GlPreload() {
  thread_.join();
}

namespace internal {

std::unique_ptr<GlContext> create_gl_context(GlBackend backend) {
  default_rasterizer_threads();
  if (backend == GlBackend::kOsmesa)
    return std::make_unique<OsmesaContext>();
#ifdef MINAV_HAVE_EGL
  return std::make_unique<EglContext>();
#else
  throw InputError("GL backend 'egl': this build has no EGL (libegl-dev was not found)");
#endif
}

}  // namespace internal
}  // namespace minav::render
