// `minav render WORLD_FILE --pose x,y,yaw_deg --out img.png`: what the robot camera sees there.
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "core/image_file.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/camera_effects.hpp"
#include "engine/render/image_stats.hpp"
#include "engine/render/renderer.hpp"
#include "engine/world/world.hpp"
#include "tools/minav/command.hpp"
#include "tools/minav/json_output.hpp"

namespace minav::cli {
namespace {

struct RenderArgs {
  std::string world_file;
  std::string pose = "0,0,0";
  std::string out;
  double lighting = 1.0;
  double emissive = 1.0;
  int width = 640;
  int height = 480;
  double hfov_deg = 60.0;
  double camera_height_m = 0.45;
  double camera_forward_m = 0.15;
  double camera_pitch_deg = 0.0;
  bool color = false;
  bool per_fragment = false;
  bool trilinear = false;
  bool two_sided = false;
  bool nearest_min = false;
  std::string backend = "osmesa";
  std::string up_axis = "y";
  render::CameraEffects effects;
  std::uint64_t seed = 1;
};

std::array<double, 3> parse_pose(const std::string& text) {
  const auto bad = [&] {
    return InputError("--pose: expected x,y,yaw_deg (three finite numbers), got '" + text + "'");
  };
  std::array<double, 3> v{};
  std::stringstream ss(text);
  std::string item;
  std::size_t n = 0;
  while (std::getline(ss, item, ',')) {
    if (n == v.size())
      throw bad();  // a fourth item
    try {
      std::size_t used = 0;
      v[n] = std::stod(item, &used);
      if (used != item.size())
        throw bad();
    } catch (const std::exception&) {
      throw bad();
    }
    ++n;
  }
  if (n != v.size() || text.back() == ',' ||
      !(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]))) {
    throw bad();
  }
  return v;
}

int run_render(const RenderArgs& a) {
  const auto pose = parse_pose(a.pose);
  // The ranges of the scenario's teach/repeat lighting and emissive_scale.
  if (!(a.lighting >= 0.0 && a.lighting <= 10.0)) {
    throw InputError("--lighting: expected a value in [0, 10], got " + number_text(a.lighting));
  }
  if (!(a.emissive >= 0.0 && a.emissive <= 100.0)) {
    throw InputError("--emissive: expected a value in [0, 100], got " + number_text(a.emissive));
  }
  require_finite("--camera-height", a.camera_height_m);
  require_finite("--camera-forward", a.camera_forward_m);
  require_finite("--camera-pitch-deg", a.camera_pitch_deg);
  require_finite("--noise-sigma", a.effects.noise_sigma);
  require_finite("--gain", a.effects.gain);
  require_finite("--exposure", a.effects.exposure);
  require_finite("--vignetting", a.effects.vignetting);
  world::WorldOptions options;
  if (a.up_axis == "z") {
    options.up_axis = world::UpAxis::kZ;
  } else if (a.up_axis != "y") {
    throw InputError("--up-axis: expected 'y' or 'z', got '" + a.up_axis + "'");
  }
  render::RenderOptions ro;
  ro.backend = render::parse_gl_backend(a.backend);
  // OSMesa loads while the world does.
  std::optional<render::GlPreload> preload;
  if (ro.backend == render::GlBackend::kOsmesa)
    preload.emplace();
  const world::World w = world::load_world(a.world_file, options);
  ro.per_fragment_lighting = a.per_fragment;
  if (a.trilinear && a.nearest_min) {
    throw InputError("--trilinear and --nearest-minification exclude each other");
  }
  ro.trilinear_filtering = a.trilinear;
  ro.nearest_minification = a.nearest_min;
  ro.back_face_culling = !a.two_sided;
  const auto camera = render::PinholeCamera::from_hfov(a.width, a.height, a.hfov_deg);
  render::Renderer renderer(w, camera, ro);
  renderer.set_lighting_scale(a.lighting);
  renderer.set_emissive_scale(a.emissive);
  render::CameraMount mount;
  mount.height_m = a.camera_height_m;
  mount.forward_m = a.camera_forward_m;
  mount.pitch_deg = a.camera_pitch_deg;
  const Eigen::Isometry3d X_WR =
      render::planar_pose(pose[0], pose[1], pose[2] * std::numbers::pi / 180.0);
  const Eigen::Isometry3d X_WC = X_WR * mount.X_RC();
  cv::Mat gray = renderer.render_gray(X_WC);
  cv::Mat image = a.color ? renderer.render_color(X_WC) : gray;
  // Camera effects (off unless asked for) draw from one seeded generator.
  std::mt19937_64 rng(a.seed);
  render::apply_camera_effects(image, a.effects, rng);
  std::string why;
  if (!io::write_image(a.out, image, &why))
    throw InputError(where_what(a.out, "cannot write image: " + why));
  nlohmann::ordered_json j;
  j["out"] = a.out;
  j["world"] = a.world_file;
  j["width"] = a.width;
  j["height"] = a.height;
  j["mean_gray"] = cv::mean(gray)[0];
  j["entropy_bits"] = render::image_entropy_bits(gray);
  j["triangles"] = w.triangle_count();
  j["lights"] = w.lights.size();
  j["default_lighting"] = w.default_lighting;
  j["renderer"] = renderer.description();
  print_json(j);
  return kExitOk;
}

}  // namespace

Command add_render_command(CLI::App& root) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* app = root.add_subcommand("render", "Render what the robot camera sees at a pose");
  app->add_option("world_file", args->world_file, "World mesh file (glTF 2.0, OBJ, ...)")
      ->required();
  app->add_option("--pose", args->pose, "Robot pose x,y,yaw_deg in the world (metres, degrees)")
      ->required();
  app->add_option("--out", args->out, "Output image (PNG)")->required()->check(not_an_option());
  app->add_option("--lighting", args->lighting, "Lighting scale (1 = as designed, 0.4 = dimmed)")
      ->capture_default_str();
  app->add_option("--emissive", args->emissive, "Brightness scale of emissive surfaces")
      ->capture_default_str();
  app->add_option("--width", args->width, "Image width, pixels")->capture_default_str();
  app->add_option("--height", args->height, "Image height, pixels")->capture_default_str();
  app->add_option("--hfov-deg", args->hfov_deg, "Horizontal field of view, degrees")
      ->capture_default_str();
  // The ranges of the scenario's camera fields (README, "Writing a scenario").
  app->add_option("--camera-height", args->camera_height_m, "Camera height above the floor, m")
      ->check(above_up_to(0.0, 3.0))
      ->capture_default_str();
  app->add_option("--camera-forward", args->camera_forward_m, "Camera ahead of the robot origin, m")
      ->check(CLI::Range(-1.0, 1.0))
      ->capture_default_str();
  app->add_option("--camera-pitch-deg", args->camera_pitch_deg,
                  "Camera pitch, degrees (+ looks down)")
      ->check(CLI::Range(-89.0, 89.0))
      ->capture_default_str();
  app->add_option("--backend", args->backend, "OpenGL backend: osmesa or egl")
      ->capture_default_str();
  app->add_option("--up-axis", args->up_axis, "Up axis of the file: y (glTF, OBJ) or z")
      ->capture_default_str();
  app->add_flag("--color", args->color, "Write a colour image instead of gray");
  app->add_option("--noise-sigma", args->effects.noise_sigma, "Sensor noise, gray levels (off: 0)")
      ->check(CLI::Range(0.0, 255.0))
      ->capture_default_str();
  app->add_option("--gain", args->effects.gain, "Camera gain (off: 1)")
      ->check(above_up_to(0.0, 100.0))
      ->capture_default_str();
  app->add_option("--exposure", args->effects.exposure, "Exposure factor (off: 1)")
      ->check(above_up_to(0.0, 100.0))
      ->capture_default_str();
  app->add_option("--vignetting", args->effects.vignetting,
                  "Vignetting strength: brightness 1 - v r^2, r = 1 at a corner (off: 0)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app->add_option("--seed", args->seed, "Seed of the camera-effect noise")
      ->check(seed_value())
      ->capture_default_str();
  app->add_flag("--per-fragment-lighting", args->per_fragment,
                "Light per fragment, not per vertex");
  app->add_flag("--trilinear", args->trilinear,
                "Trilinear texture filtering (default: bilinear in the nearest mipmap level)");
  app->add_flag("--nearest-minification", args->nearest_min,
                "Faster, blockier: minified texels nearest in the nearest mipmap level");
  app->add_flag("--two-sided", args->two_sided,
                "Draw every triangle from both sides, also those of single-sided glTF materials");
  return Command{app, [args] { return run_render(*args); }};
}

}  // namespace minav::cli
