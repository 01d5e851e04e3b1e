#pragma once
// Off-screen rendering of a loaded world through an OpenGL 3.3 core context (OSMesa by default,
// EGL surfaceless as an option). No OpenGL type appears in this header.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "engine/render/camera.hpp"
#include "engine/render/gl_context.hpp"
#include "engine/world/world.hpp"

namespace minav::render {

/// Immutable renderer settings.
struct RenderOptions {
  GlBackend backend = GlBackend::kOsmesa;
  double near_m = 0.05;
  double far_m = 200.0;
  /// Lighting evaluated per fragment instead of per vertex (slower, smoother on big triangles).
  bool per_fragment_lighting = false;
  /// Trilinear texture filtering (GL_LINEAR_MIPMAP_LINEAR); off (default, faster on llvmpipe):
  /// bilinear within the nearest mipmap level (GL_LINEAR_MIPMAP_NEAREST).
  bool trilinear_filtering = false;
  /// Opt-in speed over quality: minified texels nearest within the nearest mipmap level
  /// (GL_NEAREST_MIPMAP_NEAREST; magnified ones stay bilinear). About a quarter less CPU per
  /// frame on llvmpipe, but blocky texels where a surface is seen at a grazing angle (floors).
  /// Exclusive with trilinear_filtering.
  bool nearest_minification = false;
  /// Background value where nothing is drawn (0..1).
  double background = 0.0;
  /// Skips the back faces of single-sided materials (world::Material::double_sided), as glTF
  /// specifies. Off draws every triangle from both sides.
  bool back_face_culling = true;
};

/// Renders what a camera sees in a world: gray (CV_8UC1) or colour (CV_8UC3, BGR order like the
/// rest of OpenCV). The same pose, walker poses and scales give identical bytes.
/// Pixel value = clamp(albedo * lighting_scale * (ambient + sum of lights) + emissive_scale *
/// emissive), with gray = 0.299 R + 0.587 G + 0.114 B. Not thread-safe; one renderer per thread.
class Renderer {
 public:
  /// Uploads the world's meshes, textures (with mipmaps) and walkers. Throws
  /// std::runtime_error when no OpenGL 3.3 context can be created, std::invalid_argument when
  /// both trilinear_filtering and nearest_minification are set.
  Renderer(const world::World& world, const PinholeCamera& camera,
           const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  [[nodiscard]] const PinholeCamera& camera() const;

  /// Scales ambient and lights (dimmed lights: e.g. 0.4). Default 1.
  void set_lighting_scale(double scale);
  [[nodiscard]] double lighting_scale() const;
  /// Scales emissive surfaces (windows onto a bright outdoor), independently of the lights.
  void set_emissive_scale(double scale);
  [[nodiscard]] double emissive_scale() const;

  /// Places every walker at its pose at time t (world::walker_pose).
  void set_time(double t_s);
  /// Places the walkers explicitly (X_W_walker, one per world walker, feet frame).
  void set_walker_poses(const std::vector<Eigen::Isometry3d>& poses);
  /// Whether the walkers are drawn (default true). Hidden, the images are those of a renderer
  /// built without them: one renderer serves a run's teach phase (no walkers) and its repeat.
  void set_walkers_visible(bool visible);
  [[nodiscard]] bool walkers_visible() const;

  /// The image seen from the camera pose X_WC (optical frame, see camera.hpp).
  [[nodiscard]] cv::Mat render_gray(const Eigen::Isometry3d& X_WC);
  /// Same, into an existing CV_8UC1 image of the camera size (reallocated if not).
  void render_gray_into(const Eigen::Isometry3d& X_WC, cv::Mat& out);
  /// Colour image, BGR channel order.
  [[nodiscard]] cv::Mat render_color(const Eigen::Isometry3d& X_WC);

  /// The OpenGL renderer string (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)") and backend.
  [[nodiscard]] std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace minav::render
