#include "engine/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/render/camera.hpp"
#include "engine/render/camera_effects.hpp"
#include "engine/render/gl_context.hpp"
#include "engine/world/world.hpp"
#include "tests/engine/render/obj_scene.hpp"

namespace {

using namespace minav;
using test::ObjMaterial;
using test::ObjQuad;

// The intensity-weighted centroid of an image (background 0).
Eigen::Vector2d centroid(const cv::Mat& gray) {
  double sum = 0, su = 0, sv = 0;
  for (int v = 0; v < gray.rows; ++v) {
    for (int u = 0; u < gray.cols; ++u) {
      const double w = gray.at<unsigned char>(v, u);
      sum += w;
      su += w * u;
      sv += w * v;
    }
  }
  return {su / sum, sv / sum};
}

// A square marker facing -x (parallel to the image plane of a camera looking along +x), textured
// with a Gaussian spot so that its rendered intensity centroid is its centre's projection.
// Each test writes its own folder: ctest runs test cases in parallel processes.
std::string marker_world(const std::string& folder, const Eigen::Vector3d& centre, double side_m) {
  const auto dir = test::test_dir(folder);
  std::filesystem::create_directories(dir);
  cv::Mat spot(64, 64, CV_8UC3);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const double r2 = (x - 31.5) * (x - 31.5) + (y - 31.5) * (y - 31.5);
      const auto v = static_cast<unsigned char>(std::lround(250.0 * std::exp(-r2 / (2 * 64.0))));
      spot.at<cv::Vec3b>(y, x) = {v, v, v};
    }
  }
  cv::imwrite((dir / "spot.png").string(), spot);
  const double h = side_m / 2;
  ObjQuad q{"marker", "spot", centre + Eigen::Vector3d(0, h, -h), Eigen::Vector3d(0, -side_m, 0),
            Eigen::Vector3d(0, 0, side_m)};
  return test::write_obj(dir, "marker", {q}, {ObjMaterial{"spot", {1, 1, 1}, "spot.png"}});
}

world::WorldOptions unlit_options() {
  world::WorldOptions o;
  o.up_axis = world::UpAxis::kZ;
  o.ambient = 1.0;
  world::Light off;
  off.intensity = 0.0;
  o.lights = {off};
  return o;
}

Eigen::Isometry3d camera_at(double x, double y, double yaw_deg) {
  return render::planar_pose(x, y, yaw_deg * M_PI / 180.0) * render::CameraMount{}.X_RC();
}

TEST(GlPreload, ContextsMadeWhileAndAfterItLoadsWork) {
  // The library loads once, whichever thread asks first; a context made while a preload runs
  // waits for it.
  std::unique_ptr<render::internal::GlContext> during;
  {
    const render::GlPreload first;
    const render::GlPreload second;
    during = render::internal::create_gl_context(render::GlBackend::kOsmesa);
  }
  const auto after = render::internal::create_gl_context(render::GlBackend::kOsmesa);
  for (render::internal::GlContext* c : {during.get(), after.get()}) {
    c->make_current();
    EXPECT_NE(c->proc_address("glGetString"), nullptr);
    EXPECT_EQ(c->backend_name(), "osmesa");
  }
}

TEST(Renderer, MarkerRendersWherePinholeIntrinsicsPredict) {
  const Eigen::Vector3d p_W(3.0, 0.25, 0.75);
  const world::World w = world::load_world(marker_world("marker_hfov", p_W, 0.3), unlit_options());
  const Eigen::Isometry3d X_WC = camera_at(0.0, 0.0, 0.0);
  Eigen::Vector2d predicted_60, predicted_40;
  for (double hfov : {60.0, 40.0}) {
    const auto k = render::PinholeCamera::from_hfov(320, 240, hfov);
    render::Renderer r(w, k);
    const cv::Mat img = r.render_gray(X_WC);
    Eigen::Vector2d uv;
    ASSERT_TRUE(render::project(k, X_WC.inverse() * p_W, uv));
    const Eigen::Vector2d c = centroid(img);
    EXPECT_NEAR(c.x(), uv.x(), 0.5) << "hfov " << hfov;
    EXPECT_NEAR(c.y(), uv.y(), 0.5) << "hfov " << hfov;
    (hfov == 60.0 ? predicted_60 : predicted_40) = c;
  }
  // A narrower field of view moves the marker away from the centre by the focal-length ratio.
  const double ratio = std::tan(M_PI / 6) / std::tan(20.0 * M_PI / 180.0);
  const Eigen::Vector2d centre(159.5, 119.5);
  EXPECT_NEAR((predicted_40 - centre).x(), ratio * (predicted_60 - centre).x(), 0.5);
  EXPECT_NEAR((predicted_40 - centre).y(), ratio * (predicted_60 - centre).y(), 0.5);
  EXPECT_LT(predicted_40.x(), predicted_60.x() - 5.0);  // p is to the left: u decreases
}

TEST(Renderer, ExplicitIntrinsicsWithOffCentrePrincipalPoint) {
  const Eigen::Vector3d p_W(2.5, -0.2, 0.3);
  const world::World w =
      world::load_world(marker_world("marker_explicit", p_W, 0.25), unlit_options());
  render::PinholeCamera k;
  k.width = 200;
  k.height = 150;
  k.fx = 180.0;
  k.fy = 170.0;
  k.cx = 90.3;
  k.cy = 80.7;
  render::Renderer r(w, k);
  const Eigen::Isometry3d X_WC = camera_at(0.0, 0.0, 0.0);
  Eigen::Vector2d uv;
  ASSERT_TRUE(render::project(k, X_WC.inverse() * p_W, uv));
  const Eigen::Vector2d c = centroid(r.render_gray(X_WC));
  EXPECT_NEAR(c.x(), uv.x(), 0.5);
  EXPECT_NEAR(c.y(), uv.y(), 0.5);
}

// A gray wall lit by a point light and the ambient term.
world::World lit_wall_world(const std::string& folder) {
  const auto dir = test::test_dir(folder);
  const std::string path =
      test::write_obj(dir, "wall",
                      {ObjQuad{"wall", "gray", {4, 3, -1}, {0, -6, 0}, {0, 0, 4}},
                       ObjQuad{"floor", "gray", {0, -3, 0}, {5, 0, 0}, {0, 6, 0}}},
                      {ObjMaterial{"gray", {0.6, 0.6, 0.6}, ""}});
  world::WorldOptions o;
  o.up_axis = world::UpAxis::kZ;
  o.ambient = 0.1;
  world::Light l;
  l.position_m = {1.0, 0.0, 2.5};
  l.intensity = 5.0;
  o.lights = {l};
  return world::load_world(path, o);
}

TEST(Renderer, LightingScaleHalvesTheMeanIntensity) {
  const world::World w = lit_wall_world("lit_wall_vertex");
  render::Renderer r(w, render::PinholeCamera::from_hfov(160, 120, 60.0));
  const Eigen::Isometry3d X_WC = camera_at(0.0, 0.0, 0.0);
  const cv::Mat full = r.render_gray(X_WC);
  r.set_lighting_scale(0.5);
  const cv::Mat half = r.render_gray(X_WC);
  const double m1 = cv::mean(full)[0];
  const double m2 = cv::mean(half)[0];
  double max_value = 0;
  cv::minMaxLoc(full, nullptr, &max_value);
  ASSERT_LT(max_value, 255.0) << "the reference must not saturate";
  ASSERT_GT(m1, 40.0);
  EXPECT_NEAR(m2 / m1, 0.5, 0.025) << m1 << " " << m2;
  // The lights matter: without them (ambient only) the wall is much darker.
  r.set_lighting_scale(1.0);
  EXPECT_GT(m1, 1.5 * 0.1 * 0.6 * 255.0);
}

TEST(Renderer, PerFragmentLightingAlsoScales) {
  const world::World w = lit_wall_world("lit_wall_fragment");
  render::RenderOptions o;
  o.per_fragment_lighting = true;
  render::Renderer r(w, render::PinholeCamera::from_hfov(160, 120, 60.0), o);
  const cv::Mat full = r.render_gray(camera_at(0, 0, 0));
  double max_value = 0;
  cv::minMaxLoc(full, nullptr, &max_value);
  ASSERT_LT(max_value, 255.0) << "the reference must not saturate";
  r.set_lighting_scale(0.5);
  EXPECT_NEAR(cv::mean(r.render_gray(camera_at(0, 0, 0)))[0] / cv::mean(full)[0], 0.5, 0.025);
}

TEST(Renderer, SamePoseGivesIdenticalBytes) {
  const world::World w = world::load_world(std::string(MINAV_SOURCE_DIR) + "/worlds/room/room.glb");
  const auto k = render::PinholeCamera::from_hfov(640, 480, 60.0);
  render::Renderer a(w, k);
  const Eigen::Isometry3d X_WC = camera_at(1.0, 1.5, 10.0);
  const cv::Mat first = a.render_gray(X_WC);
  const cv::Mat other = a.render_gray(camera_at(3.0, 2.0, 100.0));
  const cv::Mat second = a.render_gray(X_WC);
  render::Renderer b(w, k);
  const cv::Mat third = b.render_gray(X_WC);
  ASSERT_EQ(first.size(), second.size());
  EXPECT_EQ(cv::norm(first, second, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(first, third, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(first, other, cv::NORM_INF), 0.0);
  const cv::Mat c1 = a.render_color(X_WC);
  const cv::Mat c2 = b.render_color(X_WC);
  EXPECT_EQ(c1.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(c1, c2, cv::NORM_INF), 0.0);
}

TEST(Renderer, FilteringOptionsExcludeEachOther) {
  const world::World w = world::load_world(std::string(MINAV_SOURCE_DIR) + "/worlds/room/room.glb");
  render::RenderOptions o;
  o.trilinear_filtering = true;
  o.nearest_minification = true;
  EXPECT_THROW(render::Renderer(w, render::PinholeCamera::from_hfov(64, 48, 60.0), o),
               std::invalid_argument);
}

// The filters change the texels a pixel averages, not what is where: the same view stays close.
TEST(Renderer, FilteringVariantsGiveTheSameView) {
  const world::World w = world::load_world(std::string(MINAV_SOURCE_DIR) + "/worlds/room/room.glb");
  const auto k = render::PinholeCamera::from_hfov(320, 240, 60.0);
  render::Renderer plain(w, k);
  render::RenderOptions o;
  o.nearest_minification = true;
  render::Renderer nearest(w, k, o);
  const Eigen::Isometry3d X_WC = camera_at(2.0, 1.5, 0.0);
  const cv::Mat a = plain.render_gray(X_WC);
  const cv::Mat b = nearest.render_gray(X_WC);
  EXPECT_GT(cv::norm(a, b, cv::NORM_INF), 0.0);  // the option takes effect
  EXPECT_NEAR(cv::mean(a)[0], cv::mean(b)[0], 1.0);
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  EXPECT_LT(cv::mean(diff)[0], 5.0);
}

TEST(Renderer, GrayMatchesLuminanceOfColour) {
  const world::World w = world::load_world(std::string(MINAV_SOURCE_DIR) + "/worlds/room/room.glb");
  render::Renderer r(w, render::PinholeCamera::from_hfov(160, 120, 60.0));
  const cv::Mat gray = r.render_gray(camera_at(1.0, 1.5, 0.0));
  const cv::Mat color = r.render_color(camera_at(1.0, 1.5, 0.0));
  cv::Mat lum;
  cv::cvtColor(color, lum, cv::COLOR_BGR2GRAY);
  cv::Mat diff;
  cv::absdiff(gray, lum, diff);
  EXPECT_LT(cv::mean(diff)[0], 2.0);
}

TEST(Renderer, WalkerOccludesThePixelsItShould) {
  const auto dir = test::test_dir("walker");
  cv::Mat stripes(64, 64, CV_8UC3);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const unsigned char v = (x / 8) % 2 ? 230 : 170;
      stripes.at<cv::Vec3b>(y, x) = {v, v, v};
    }
  }
  std::filesystem::create_directories(dir);
  cv::imwrite((dir / "stripes.png").string(), stripes);
  const std::string path =
      test::write_obj(dir, "backdrop", {ObjQuad{"wall", "w", {8, 6, -1}, {0, -12, 0}, {0, 0, 5}}},
                      {ObjMaterial{"w", {1, 1, 1}, "stripes.png"}});
  world::WorldOptions o = unlit_options();
  world::WalkerSpec s;
  s.waypoints_m = {{3.0, 0.0}, {3.0, 30.0}};
  s.speed_mps = 1.0;
  o.walkers = {s};
  const world::World w = world::load_world(path, o);
  ASSERT_EQ(w.walkers.size(), 1u);
  const auto k = render::PinholeCamera::from_hfov(160, 120, 60.0);
  render::Renderer r(w, k);
  const Eigen::Isometry3d X_WC = camera_at(0.0, 0.0, 0.0);
  r.set_time(0.0);  // walker at (3, 0), facing +y
  const cv::Mat with = r.render_gray(X_WC);
  r.set_time(30.0);  // walker at (3, 30): out of view
  const cv::Mat without = r.render_gray(X_WC);

  auto pixel = [&](const Eigen::Vector3d& p_W) {
    Eigen::Vector2d uv;
    EXPECT_TRUE(render::project(k, X_WC.inverse() * p_W, uv));
    const cv::Point px(static_cast<int>(std::lround(uv.x())),
                       static_cast<int>(std::lround(uv.y())));
    EXPECT_TRUE(cv::Rect(0, 0, k.width, k.height).contains(px)) << p_W.transpose();
    return px;
  };
  // Seen in profile (walking along +y): torso (z 0.9-1.45, |y| < 0.12) and legs (|y| < 0.08)
  // are in front of the wall; beside and above the walker the wall is unchanged.
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(3, 0.0, 1.2), Eigen::Vector3d(3, 0.04, 0.5),
                                   Eigen::Vector3d(3, -0.04, 0.3)}) {
    const cv::Point px = pixel(p);
    EXPECT_NE(with.at<unsigned char>(px), without.at<unsigned char>(px)) << p.transpose();
  }
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(3, 0.8, 1.0), Eigen::Vector3d(3, -0.8, 0.5),
                                   Eigen::Vector3d(3, 0.35, 1.2)}) {
    const cv::Point px = pixel(p);
    EXPECT_EQ(with.at<unsigned char>(px), without.at<unsigned char>(px)) << p.transpose();
  }
  // Out of view, the image is exactly the empty scene: compare with a world without walkers.
  const world::World empty = world::load_world(path, unlit_options());
  render::Renderer r0(empty, k);
  EXPECT_EQ(cv::norm(r0.render_gray(X_WC), without, cv::NORM_INF), 0.0);
  // Explicit poses do the same as set_time.
  r.set_walker_poses({world::walker_pose(s, 0.0)});
  EXPECT_EQ(cv::norm(r.render_gray(X_WC), with, cv::NORM_INF), 0.0);
  // Hidden in view, the walker leaves the image of a renderer built without it.
  EXPECT_TRUE(r.walkers_visible());
  r.set_walkers_visible(false);
  EXPECT_EQ(cv::norm(r.render_gray(X_WC), without, cv::NORM_INF), 0.0);
  r.set_walkers_visible(true);
  EXPECT_EQ(cv::norm(r.render_gray(X_WC), with, cv::NORM_INF), 0.0);
}

TEST(Renderer, EmissiveScaleIsIndependentOfLighting) {
  const world::World w = world::load_world(std::string(MINAV_SOURCE_DIR) +
                                           "/worlds/corridor_windows/corridor_windows.glb");
  render::Renderer r(w, render::PinholeCamera::from_hfov(160, 120, 60.0));
  // Looking at a window (left wall): the outdoor view stays when the lights are off.
  const Eigen::Isometry3d X_WC = camera_at(10.0, 0.0, 90.0);
  r.set_lighting_scale(0.0);
  const cv::Mat dark = r.render_gray(X_WC);
  r.set_emissive_scale(0.0);
  const cv::Mat black = r.render_gray(X_WC);
  EXPECT_GT(cv::mean(dark)[0], 40.0);
  EXPECT_EQ(cv::countNonZero(black), 0);
}

// A white square at x = 2 whose front faces -x, lit by the ambient term alone.
world::World square_world(bool double_sided) {
  world::World w;
  world::Material m;
  m.name = "square";
  m.double_sided = double_sided;
  w.materials = {m};
  world::Mesh mesh;
  mesh.positions = {{2, -0.5f, 0}, {2, 0.5f, 0}, {2, 0.5f, 1}, {2, -0.5f, 1}};
  mesh.normals.assign(4, Eigen::Vector3f(-1, 0, 0));
  mesh.uvs.assign(4, Eigen::Vector2f::Zero());
  mesh.indices = {0, 2, 1, 0, 3, 2};  // counter-clockwise seen from -x
  w.meshes = {mesh};
  w.ambient = 1.0;
  return w;
}

TEST(Renderer, SingleSidedMaterialsShowTheirFrontOnly) {
  const auto camera = render::PinholeCamera::from_hfov(80, 60, 60.0);
  const Eigen::Isometry3d front = camera_at(0.0, 0.0, 0.0);
  const Eigen::Isometry3d back = camera_at(4.0, 0.0, 180.0);
  auto centre = [](const cv::Mat& img) { return img.at<unsigned char>(30, 40); };

  const world::World single = square_world(false);
  render::Renderer culled(single, camera);
  EXPECT_EQ(centre(culled.render_gray(front)), 255);
  EXPECT_EQ(cv::countNonZero(culled.render_gray(back)), 0);

  render::RenderOptions two_sided;
  two_sided.back_face_culling = false;
  render::Renderer unculled(single, camera, two_sided);
  EXPECT_EQ(centre(unculled.render_gray(back)), 255);

  const world::World both = square_world(true);
  render::Renderer double_sided(both, camera);
  EXPECT_EQ(centre(double_sided.render_gray(front)), 255);
  EXPECT_EQ(centre(double_sided.render_gray(back)), 255);
}

TEST(Renderer, CameraMountConvention) {
  render::CameraMount m;
  const Eigen::Isometry3d X_RC = m.X_RC();
  // Optical axis along robot x, image right along robot -y, image down along robot -z.
  EXPECT_TRUE(X_RC.linear().col(2).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(X_RC.linear().col(0).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(X_RC.translation().isApprox(Eigen::Vector3d(0.15, 0.0, 0.45)));
  m.pitch_deg = 10.0;
  EXPECT_LT(m.X_RC().linear().col(2).z(), -0.17);  // positive pitch looks down
}

TEST(CameraEffects, OffByDefaultAndSeeded) {
  cv::Mat img(20, 30, CV_8UC1, cv::Scalar(100));
  std::mt19937_64 rng(7);
  cv::Mat same = img.clone();
  render::apply_camera_effects(same, {}, rng);
  EXPECT_EQ(cv::norm(img, same, cv::NORM_INF), 0.0);
  render::CameraEffects e;
  e.noise_sigma = 3.0;
  e.vignetting = 0.3;
  e.gain = 1.2;
  cv::Mat a = img.clone(), b = img.clone();
  std::mt19937_64 r1(42), r2(42);
  render::apply_camera_effects(a, e, r1);
  render::apply_camera_effects(b, e, r2);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, img, cv::NORM_INF), 0.0);
  EXPECT_GT(a.at<unsigned char>(10, 15), a.at<unsigned char>(0, 0) + 10);  // vignetting
}

}  // namespace

namespace {

TEST(Renderer, EglBackendGivesTheSameImageAsOsmesa) {
  using namespace minav;
  if (!render::gl_backend_available(render::GlBackend::kEglSurfaceless)) {
    GTEST_SKIP() << "built without EGL";
  }
  const world::World w =
      world::load_world(std::string(MINAV_SOURCE_DIR) + "/worlds/corridor/corridor.glb");
  const auto k = render::PinholeCamera::from_hfov(160, 120, 60.0);
  render::RenderOptions egl;
  egl.backend = render::GlBackend::kEglSurfaceless;
  std::unique_ptr<render::Renderer> a;
  try {
    a = std::make_unique<render::Renderer>(w, k, egl);
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << "no EGL surfaceless context here: " << e.what();
  }
  render::Renderer b(w, k);
  const Eigen::Isometry3d X_WC = camera_at(3.0, 0.1, 5.0);
  // Alternating between the two contexts in one thread.
  const cv::Mat from_egl = a->render_gray(X_WC);
  const cv::Mat from_osmesa = b.render_gray(X_WC);
  const cv::Mat again = a->render_gray(camera_at(3.0, 0.1, 5.0));
  EXPECT_EQ(cv::norm(from_egl, from_osmesa, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(from_egl, again, cv::NORM_INF), 0.0);
  EXPECT_NE(a->description().find("egl"), std::string::npos);
}

}  // namespace
