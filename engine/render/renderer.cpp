#include "engine/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/log.hpp"
#include "engine/render/chunks.hpp"
#include "engine/render/gl_api.hpp"
#include "engine/render/shaders.hpp"
#include "engine/render/textures.hpp"

namespace minav::render {

using internal::GlApi;
using internal::Program;
using internal::ShaderVariant;

namespace {

struct GpuMesh {
  GLuint vao = 0;
  GLuint vbo = 0;
  GLuint ibo = 0;
  GLsizei index_count = 0;
  int material = 0;
  bool baked = false;
  std::vector<internal::Chunk> chunks;
};

// One chunk to draw this frame.
struct DrawItem {
  float distance_m = 0.0f;  // From the eye to the centre of the chunk's box.
  int order = 0;            // Upload order: ties break the same way on every frame.
  const GpuMesh* mesh = nullptr;
  const internal::Chunk* chunk = nullptr;
  const Eigen::Matrix4f* model = nullptr;
};

// Static geometry is cut into cells of this size (chunks.hpp) so that a frame can skip the cells
// outside the view and draw the others nearest first: llvmpipe tests depth before it shades,
// so a fragment hidden by a nearer surface already drawn costs no texture sampling. Smaller
// cells order better but cost more draws (2 m: about 35 draws for a view of the room).
constexpr float kChunkCell_m = 2.0f;

struct GpuMaterial {
  GLuint base_texture[2] = {0, 0};  // colour (uploaded by the first colour frame), gray
  GLuint emissive_texture[2] = {0, 0};
  // The world's images (shared), for the colour upload. An empty one is white_texture, and the
  // shader does not sample it.
  cv::Mat base_source, emissive_source;
  Eigen::Vector3f base_color{1, 1, 1};
  Eigen::Vector3f emissive{0, 0, 0};
  bool emissive_on = false;
  bool double_sided = true;
};

struct Target {
  GLuint fbo = 0;
  GLuint color = 0;
  GLuint depth = 0;
};

}  // namespace

struct Renderer::Impl {
  PinholeCamera camera;
  RenderOptions options;
  std::unique_ptr<internal::GlContext> context;
  GlApi gl;
  std::string description;

  std::vector<GpuMaterial> materials;  // World materials, then each walker's.
  std::vector<GpuMesh> meshes;
  struct GpuWalker {
    world::WalkerSpec spec;
    std::vector<GpuMesh> meshes;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    Eigen::Matrix4f model = Eigen::Matrix4f::Identity();  // pose, as drawn this frame
  };
  std::vector<GpuWalker> walkers;
  bool walkers_visible = true;
  GLuint white_texture[2] = {0, 0};
  bool color_uploaded = false;

  // Light uniforms, packed once.
  int num_lights = 0;
  std::vector<float> light_pos, light_color, light_dir, light_params;
  double ambient = 0.25;
  double lighting_scale = 1.0;
  double emissive_scale = 1.0;

  std::map<int, Program> programs;
  Target gray_target, color_target;
  Eigen::Matrix4f projection;
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  std::vector<DrawItem> draws;  // reused from frame to frame
  std::uint64_t frame = 0;

  Program& program(const ShaderVariant& v) {
    const int key = (v.per_fragment_lighting ? 1 : 0) | (v.emissive ? 2 : 0) | (v.gray ? 4 : 0) |
                    (v.baked_lighting ? 8 : 0) | (v.base_texture ? 16 : 0) |
                    (v.emissive_texture ? 32 : 0);
    if (auto it = programs.find(key); it != programs.end())
      return it->second;
    return programs.emplace(key, internal::link_program(gl, v)).first->second;
  }

  GLuint upload_texture(const cv::Mat& rgb, bool gray) const {
    const GLint min_filter = options.trilinear_filtering    ? GL_LINEAR_MIPMAP_LINEAR
                             : options.nearest_minification ? GL_NEAREST_MIPMAP_NEAREST
                                                            : GL_LINEAR_MIPMAP_NEAREST;
    return internal::upload_texture(gl, rgb, gray, min_filter);
  }

  void add_materials(const std::vector<world::Material>& in) {
    for (const world::Material& m : in) {
      GpuMaterial g;
      g.base_color = m.base_color;
      g.emissive = m.emissive;
      g.emissive_on = m.is_emissive();
      g.double_sided = m.double_sided;
      g.base_source = m.base_color_texture;
      g.emissive_source = m.emissive_texture;
      g.base_texture[1] = m.base_color_texture.empty() ? white_texture[1]
                                                       : upload_texture(m.base_color_texture, true);
      g.emissive_texture[1] =
          m.emissive_texture.empty() ? white_texture[1] : upload_texture(m.emissive_texture, true);
      materials.push_back(g);
    }
  }

  // The colour textures, uploaded for the first colour frame: gray runs never need them (about
  // half of the textures' upload time and memory).
  void upload_color_textures() {
    if (color_uploaded)
      return;
    for (GpuMaterial& g : materials) {
      g.base_texture[0] =
          g.base_source.empty() ? white_texture[0] : upload_texture(g.base_source, false);
      g.emissive_texture[0] =
          g.emissive_source.empty() ? white_texture[0] : upload_texture(g.emissive_source, false);
    }
    color_uploaded = true;
  }

  // The lighting() of the shaders (shaders.cpp), evaluated once for static geometry.
  Eigen::Vector3f static_light(const Eigen::Vector3f& p, const Eigen::Vector3f& n) const {
    Eigen::Vector3f sum = Eigen::Vector3f::Constant(static_cast<float>(ambient));
    for (int i = 0; i < num_lights; ++i) {
      const Eigen::Vector3f lp(light_pos[3 * i], light_pos[3 * i + 1], light_pos[3 * i + 2]);
      const Eigen::Vector3f color(light_color[3 * i], light_color[3 * i + 1],
                                  light_color[3 * i + 2]);
      const Eigen::Vector3f dir(light_dir[3 * i], light_dir[3 * i + 1], light_dir[3 * i + 2]);
      const float* q = &light_params[4 * static_cast<std::size_t>(i)];
      const Eigen::Vector3f d = lp - p;
      const float d2 = std::max(d.squaredNorm(), 1e-4f);
      const Eigen::Vector3f l = d / std::sqrt(d2);
      float k = std::max(n.dot(l), 0.0f) / d2;
      if (q[1] > -1.5f) {
        const float t = std::clamp(((-l).dot(dir) - q[1]) / (q[0] - q[1]), 0.0f, 1.0f);
        k *= t * t * (3.0f - 2.0f * t);
      }
      if (q[2] > 0.0f) {
        const float r = d2 / (q[2] * q[2]);
        const float w = std::clamp(1.0f - r * r, 0.0f, 1.0f);
        k *= w * w;
      }
      sum += k * color;
    }
    return sum;
  }

  GpuMesh upload_mesh(const world::Mesh& m, int material_offset, bool bake, bool chunk) {
    GpuMesh g;
    g.material = m.material + material_offset;
    g.index_count = static_cast<GLsizei>(m.indices.size());
    g.baked = bake;
    const int floats = bake ? 14 : 8;
    std::vector<std::uint32_t> vertices;
    const std::vector<std::uint32_t> indices =
        internal::chunk_triangles(m, chunk ? kChunkCell_m : 0.0f, g.chunks, vertices);
    std::vector<float> interleaved;
    interleaved.reserve(vertices.size() * static_cast<std::size_t>(floats));
    for (const std::uint32_t i : vertices) {
      const Eigen::Vector2f uv = i < m.uvs.size() ? m.uvs[i] : Eigen::Vector2f::Zero();
      const Eigen::Vector3f n = i < m.normals.size() ? m.normals[i] : Eigen::Vector3f::UnitZ();
      interleaved.insert(interleaved.end(),
                         {m.positions[i].x(), m.positions[i].y(), m.positions[i].z(), n.x(), n.y(),
                          n.z(), uv.x(), uv.y()});
      if (bake) {
        const Eigen::Vector3f front = static_light(m.positions[i], n);
        const Eigen::Vector3f back = static_light(m.positions[i], -n);
        interleaved.insert(interleaved.end(),
                           {front.x(), front.y(), front.z(), back.x(), back.y(), back.z()});
      }
    }
    gl.GenVertexArrays(1, &g.vao);
    gl.BindVertexArray(g.vao);
    gl.GenBuffers(1, &g.vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
                  interleaved.data(), GL_STATIC_DRAW);
    gl.GenBuffers(1, &g.ibo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                  GL_STATIC_DRAW);
    const GLsizei stride = floats * static_cast<GLsizei>(sizeof(float));
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<const void*>(3 * sizeof(float)));
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<const void*>(6 * sizeof(float)));
    if (bake) {
      gl.EnableVertexAttribArray(3);
      gl.VertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<const void*>(8 * sizeof(float)));
      gl.EnableVertexAttribArray(4);
      gl.VertexAttribPointer(4, 3, GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<const void*>(11 * sizeof(float)));
    }
    gl.BindVertexArray(0);
    return g;
  }

  void pack_lights(const world::World& w) {
    if (static_cast<int>(w.lights.size()) > internal::kMaxLights) {
      log::warning("renderer: " + std::to_string(w.lights.size()) + " lights, only the first " +
                   std::to_string(internal::kMaxLights) + " are used");
    }
    num_lights = std::min<int>(static_cast<int>(w.lights.size()), internal::kMaxLights);
    for (int i = 0; i < num_lights; ++i) {
      const world::Light& l = w.lights[static_cast<std::size_t>(i)];
      const Eigen::Vector3f c = l.color * static_cast<float>(l.intensity);
      const Eigen::Vector3f d = l.direction.normalized().cast<float>();
      light_pos.insert(light_pos.end(),
                       {static_cast<float>(l.position_m.x()), static_cast<float>(l.position_m.y()),
                        static_cast<float>(l.position_m.z())});
      light_color.insert(light_color.end(), {c.x(), c.y(), c.z()});
      light_dir.insert(light_dir.end(), {d.x(), d.y(), d.z()});
      const bool spot = l.type == world::Light::Type::kSpot;
      const float deg = static_cast<float>(3.14159265358979323846 / 180.0);
      const float cos_outer = spot ? std::cos(static_cast<float>(l.outer_cone_deg) * deg) : -2.0f;
      float cos_inner = spot ? std::cos(static_cast<float>(l.inner_cone_deg) * deg) : -1.0f;
      if (spot && cos_inner <= cos_outer)
        cos_inner = cos_outer + 1e-4f;
      light_params.insert(light_params.end(),
                          {cos_inner, cos_outer, static_cast<float>(l.range_m), 0.0f});
    }
    ambient = w.ambient;
  }

  Target make_target(bool gray) {
    Target t;
    gl.GenFramebuffers(1, &t.fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    gl.GenRenderbuffers(1, &t.color);
    gl.BindRenderbuffer(GL_RENDERBUFFER, t.color);
    gl.RenderbufferStorage(GL_RENDERBUFFER, gray ? GL_R8 : GL_RGBA8, camera.width, camera.height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color);
    gl.GenRenderbuffers(1, &t.depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, t.depth);
    // 32-bit float depth: llvmpipe tests and writes it without the masking of its packed 24-bit
    // depth + 8-bit stencil format (about 3 % of a room frame). Beyond twice the near plane
    // (depth >= 0.5) its step is 2^-24, the same as 24 bits: about 1 mm at 30 m with near_m =
    // 0.05, well under the 12 mm between a poster and its wall.
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, camera.width, camera.height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("renderer: incomplete framebuffer");
    }
    return t;
  }

  void set_lights(const Program& p) {
    gl.Uniform1i(p.num_lights, num_lights);
    if (num_lights > 0) {
      gl.Uniform3fv(p.light_pos, num_lights, light_pos.data());
      gl.Uniform3fv(p.light_color, num_lights, light_color.data());
      gl.Uniform3fv(p.light_dir, num_lights, light_dir.data());
      gl.Uniform4fv(p.light_params, num_lights, light_params.data());
    }
    gl.Uniform1f(p.ambient, static_cast<float>(ambient));
    gl.Uniform1f(p.lighting_scale, static_cast<float>(lighting_scale));
  }

  // The visible chunks of the world and of the walkers, nearest first.
  void collect_draws(const Eigen::Matrix4f& view_proj, const Eigen::Vector3f& eye) {
    const auto planes = internal::frustum_planes(view_proj);
    draws.clear();
    int order = 0;
    auto add = [&](const GpuMesh& m, const Eigen::Matrix4f* model) {
      for (const internal::Chunk& c : m.chunks) {
        const Eigen::AlignedBox3f box =
            model == &identity ? c.box : internal::transformed(c.box, *model);
        if (!internal::outside(planes, box))
          draws.push_back(DrawItem{(box.center() - eye).norm(), order, &m, &c, model});
        ++order;
      }
    };
    for (const GpuMesh& m : meshes)
      add(m, &identity);
    for (const GpuWalker& w : walkers) {
      if (!walkers_visible)
        break;
      for (const GpuMesh& m : w.meshes)
        add(m, &w.model);
    }
    std::sort(draws.begin(), draws.end(), [](const DrawItem& a, const DrawItem& b) {
      return a.distance_m < b.distance_m || (a.distance_m == b.distance_m && a.order < b.order);
    });
  }

  void draw(const Eigen::Isometry3d& X_WC, bool gray) {
    context->make_current();
    if (!gray)
      upload_color_textures();
    Target& target = gray ? gray_target : color_target;
    if (target.fbo == 0)
      target = make_target(gray);
    gl.BindFramebuffer(GL_FRAMEBUFFER, target.fbo);
    gl.Viewport(0, 0, camera.width, camera.height);
    const auto bg = static_cast<float>(options.background);
    gl.ClearColor(bg, bg, bg, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    // The projection puts image row v at window y = v, a mirror: a triangle whose vertices go
    // round counter-clockwise seen from its front turns clockwise on the screen.
    gl.FrontFace(GL_CW);
    gl.CullFace(GL_BACK);
    gl.Disable(GL_CULL_FACE);
    bool culling = false;

    const Eigen::Matrix4f view_proj = projection * X_WC.inverse().matrix().cast<float>();
    const Eigen::Vector3f eye = X_WC.translation().cast<float>();
    for (GpuWalker& w : walkers)
      w.model = w.pose.matrix().cast<float>();
    collect_draws(view_proj, eye);
    ++frame;

    // State is set only when it changes between consecutive draws; per-frame uniforms once per
    // program and frame (uniform values live in the program object).
    Program* p = nullptr;
    const Eigen::Matrix4f* model = nullptr;
    const GpuMaterial* material = nullptr;
    const GpuMesh* mesh = nullptr;
    GLuint bound[2] = {0, 0};
    auto bind = [&](int unit, GLuint texture) {
      if (bound[unit] == texture)
        return;
      gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
      gl.BindTexture(GL_TEXTURE_2D, texture);
      bound[unit] = texture;
    };
    for (const DrawItem& d : draws) {
      const GpuMaterial& mat = materials[static_cast<std::size_t>(d.mesh->material)];
      ShaderVariant v;
      v.per_fragment_lighting = options.per_fragment_lighting;
      v.baked_lighting = d.mesh->baked;
      v.emissive = mat.emissive_on;
      v.base_texture = !mat.base_source.empty();
      v.emissive_texture = !mat.emissive_source.empty();
      v.gray = gray;
      if (const bool cull = options.back_face_culling && !mat.double_sided; cull != culling) {
        culling = cull;
        if (cull)
          gl.Enable(GL_CULL_FACE);
        else
          gl.Disable(GL_CULL_FACE);
      }
      Program* wanted = &program(v);
      if (p != wanted) {
        p = wanted;
        gl.UseProgram(p->id);
        if (p->frame != frame) {
          p->frame = frame;
          gl.UniformMatrix4fv(p->view_proj, 1, GL_FALSE, view_proj.data());
          gl.Uniform3f(p->eye, eye.x(), eye.y(), eye.z());
          set_lights(*p);
        }
        model = nullptr;
        material = nullptr;
      }
      if (model != d.model) {
        model = d.model;
        gl.UniformMatrix4fv(p->model, 1, GL_FALSE, model->data());
      }
      if (material != &mat) {
        material = &mat;
        gl.Uniform3f(p->base_color, mat.base_color.x(), mat.base_color.y(), mat.base_color.z());
        if (v.emissive) {
          const Eigen::Vector3f e = mat.emissive * static_cast<float>(emissive_scale);
          gl.Uniform3f(p->emissive, e.x(), e.y(), e.z());
        }
      }
      if (v.base_texture)
        bind(0, mat.base_texture[gray ? 1 : 0]);
      if (v.emissive && v.emissive_texture)
        bind(1, mat.emissive_texture[gray ? 1 : 0]);
      if (mesh != d.mesh) {
        mesh = d.mesh;
        gl.BindVertexArray(mesh->vao);
      }
      gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(d.chunk->index_count), GL_UNSIGNED_INT,
                      reinterpret_cast<const void*>(d.chunk->first_index * sizeof(std::uint32_t)));
    }
    gl.BindVertexArray(0);
  }

  void read(cv::Mat& out, bool gray) {
    const int type = gray ? CV_8UC1 : CV_8UC3;
    if (out.rows != camera.height || out.cols != camera.width || out.type() != type ||
        !out.isContinuous()) {
      out.create(camera.height, camera.width, type);
    }
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.ReadPixels(0, 0, camera.width, camera.height, gray ? GL_RED : GL_BGR, GL_UNSIGNED_BYTE,
                  out.data);
    const GLenum error = gl.GetError();
    if (error != GL_NO_ERROR) {
      throw std::runtime_error("renderer: OpenGL error " + std::to_string(error));
    }
  }
};

Renderer::Renderer(const world::World& world, const PinholeCamera& camera,
                   const RenderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  camera.validate();
  if (options.trilinear_filtering && options.nearest_minification) {
    throw std::invalid_argument(
        "RenderOptions: trilinear_filtering and nearest_minification exclude each other");
  }
  Impl& r = *impl_;
  r.camera = camera;
  r.options = options;
  r.context = internal::create_gl_context(options.backend);
  r.context->make_current();
  r.gl = internal::load_gl_api(*r.context);
  r.description = r.context->backend_name() + ": " +
                  reinterpret_cast<const char*>(r.gl.GetString(GL_RENDERER)) + ", OpenGL " +
                  reinterpret_cast<const char*>(r.gl.GetString(GL_VERSION));
  if (const char* threads = std::getenv("LP_NUM_THREADS"))
    r.description += ", LP_NUM_THREADS=" + std::string(threads);
  r.projection = projection_matrix(camera, options.near_m, options.far_m);
  const cv::Mat white(1, 1, CV_8UC3, cv::Scalar(255, 255, 255));
  r.white_texture[0] = r.upload_texture(white, false);
  r.white_texture[1] = r.upload_texture(white, true);
  r.add_materials(world.materials);
  r.pack_lights(world);  // before the meshes: static lighting is baked into their vertices
  for (const world::Mesh& m : world.meshes)
    r.meshes.push_back(r.upload_mesh(m, 0, !options.per_fragment_lighting, true));
  for (const world::Walker& w : world.walkers) {
    Impl::GpuWalker g;
    g.spec = w.spec;
    const int offset = static_cast<int>(r.materials.size());
    r.add_materials(w.materials);
    for (const world::Mesh& m : w.meshes)
      g.meshes.push_back(r.upload_mesh(m, offset, false, false));
    r.walkers.push_back(std::move(g));
  }
  set_time(0.0);
}

Renderer::~Renderer() {
  // The context owns every GL object; destroying it frees them.
  impl_->context.reset();
}

const PinholeCamera& Renderer::camera() const {
  return impl_->camera;
}

void Renderer::set_lighting_scale(double scale) {
  impl_->lighting_scale = scale;
}
double Renderer::lighting_scale() const {
  return impl_->lighting_scale;
}
void Renderer::set_emissive_scale(double scale) {
  impl_->emissive_scale = scale;
}
double Renderer::emissive_scale() const {
  return impl_->emissive_scale;
}

void Renderer::set_walkers_visible(bool visible) {
  impl_->walkers_visible = visible;
}
bool Renderer::walkers_visible() const {
  return impl_->walkers_visible;
}

void Renderer::set_time(double t_s) {
  for (auto& w : impl_->walkers)
    w.pose = world::walker_pose(w.spec, t_s);
}

void Renderer::set_walker_poses(const std::vector<Eigen::Isometry3d>& poses) {
  if (poses.size() != impl_->walkers.size()) {
    throw std::invalid_argument("set_walker_poses: " + std::to_string(poses.size()) +
                                " poses for " + std::to_string(impl_->walkers.size()) + " walkers");
  }
  for (std::size_t i = 0; i < poses.size(); ++i)
    impl_->walkers[i].pose = poses[i];
}

cv::Mat Renderer::render_gray(const Eigen::Isometry3d& X_WC) {
  cv::Mat out;
  render_gray_into(X_WC, out);
  return out;
}

void Renderer::render_gray_into(const Eigen::Isometry3d& X_WC, cv::Mat& out) {
  impl_->draw(X_WC, true);
  impl_->read(out, true);
}

cv::Mat Renderer::render_color(const Eigen::Isometry3d& X_WC) {
  cv::Mat out;
  impl_->draw(X_WC, false);
  impl_->read(out, false);
  return out;
}

std::string Renderer::description() const {
  return impl_->description;
}

}  // namespace minav::render
