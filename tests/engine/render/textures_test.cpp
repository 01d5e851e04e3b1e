#include "engine/render/textures.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "engine/render/gl_context.hpp"
#include "engine/world/world.hpp"

namespace {

using namespace minav;

void expect_same_levels(const std::vector<cv::Mat>& computed, const std::vector<cv::Mat>& gl,
                        const std::string& what) {
  ASSERT_EQ(computed.size(), gl.size()) << what;
  for (std::size_t l = 0; l < gl.size(); ++l) {
    ASSERT_EQ(computed[l].size(), gl[l].size()) << what << " level " << l;
    EXPECT_EQ(cv::norm(computed[l], gl[l], cv::NORM_INF), 0.0) << what << " level " << l;
  }
}

// The computed mipmaps are the bytes glGenerateMipmap gives, for every gray texture of the
// shipped worlds whose size they cover and for noise; the other sizes are left to OpenGL.
TEST(Textures, ComputedMipmapsAreThoseOfGenerateMipmap) {
  const auto context = render::internal::create_gl_context(render::GlBackend::kOsmesa);
  context->make_current();
  const render::internal::GlApi gl = render::internal::load_gl_api(*context);
  EXPECT_TRUE(render::internal::computed_mipmaps_match(gl));

  int computed = 0, left_to_opengl = 0;
  for (const char* name : {"room", "corridor", "room_corridor", "corridor_windows"}) {
    const world::World w =
        world::load_world(std::string(MINAV_SOURCE_DIR) + "/worlds/" + name + "/" + name + ".glb");
    for (const world::Material& m : w.materials) {
      for (const cv::Mat* rgb : {&m.base_color_texture, &m.emissive_texture}) {
        if (rgb->empty())
          continue;
        cv::Mat gray;
        cv::cvtColor(*rgb, gray, cv::COLOR_RGB2GRAY);
        std::vector<cv::Mat> levels;
        if (!render::internal::computed_mipmaps(gray, levels)) {
          ++left_to_opengl;
          continue;
        }
        expect_same_levels(levels, render::internal::generated_mipmaps(gl, gray),
                           std::string(name) + " " + m.name);
        ++computed;
      }
    }
  }
  std::printf("%d textures computed, %d left to OpenGL\n", computed, left_to_opengl);
  EXPECT_GT(computed, 2 * left_to_opengl);

  std::mt19937 rng(3);
  for (const cv::Size size : {cv::Size(768, 384), cv::Size(96, 24), cv::Size(3, 1), cv::Size(1, 6),
                              cv::Size(12, 3), cv::Size(1, 1)}) {
    cv::Mat noise(size, CV_8UC1);
    for (int i = 0; i < static_cast<int>(noise.total()); ++i)
      noise.data[i] = static_cast<unsigned char>(rng() & 0xff);
    std::vector<cv::Mat> levels;
    ASSERT_TRUE(render::internal::computed_mipmaps(noise, levels)) << size;
    expect_same_levels(levels, render::internal::generated_mipmaps(gl, noise),
                       "noise " + std::to_string(size.width) + "x" + std::to_string(size.height));
  }
  std::vector<cv::Mat> levels;
  EXPECT_FALSE(render::internal::computed_mipmaps(cv::Mat(5, 8, CV_8UC1, cv::Scalar(7)), levels));
  EXPECT_TRUE(levels.empty());
}

}  // namespace
