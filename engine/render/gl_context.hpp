#pragma once

#include <memory>
#include <string>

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

namespace internal {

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
