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

// The mipmap levels that glGenerateMipmap builds, read back.
std::vector<cv::Mat> generated_mipmaps(const render::internal::GlApi& gl, const cv::Mat& level0) {
  CV_Assert(level0.type() == CV_8UC1 && level0.isContinuous());
  GLuint t = 0;
  gl.GenTextures(1, &t);
  gl.BindTexture(GL_TEXTURE_2D, t);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, level0.cols, level0.rows, 0, GL_RED, GL_UNSIGNED_BYTE,
                level0.data);
  gl.GenerateMipmap(GL_TEXTURE_2D);
  std::vector<cv::Mat> levels;
  for (GLint level = 0;; ++level) {
    GLint w = 0, h = 0;
    gl.GetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
    gl.GetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &h);
    if (w == 0 || h == 0)
      break;
    cv::Mat l8(h, w, CV_8UC1);
    gl.GetTexImage(GL_TEXTURE_2D, level, GL_RED, GL_UNSIGNED_BYTE, l8.data);
    levels.push_back(l8);
    if (w == 1 && h == 1)
      break;
  }
  gl.DeleteTextures(1, &t);
  return levels;
}

// Whether every level of the size halves, stays 1 or goes from 3 to 1.
bool exact_size(int n) {
  while (n > 1) {
    if (n % 2 == 0)
      n /= 2;
    else if (n == 3)
      n = 1;
    else
      return false;
  }
  return true;
}

// Levels of the same sizes, at most max_difference apart; returns the fraction of texels that
// differ.
double compare_levels(const std::vector<cv::Mat>& computed, const std::vector<cv::Mat>& gl,
                      double max_difference, const std::string& what) {
  EXPECT_EQ(computed.size(), gl.size()) << what;
  std::size_t differ = 0, total = 0;
  for (std::size_t l = 0; l < std::min(computed.size(), gl.size()); ++l) {
    EXPECT_EQ(computed[l].size(), gl[l].size()) << what << " level " << l;
    if (computed[l].size() != gl[l].size())
      return 1.0;
    EXPECT_LE(cv::norm(computed[l], gl[l], cv::NORM_INF), max_difference) << what << " level " << l;
    cv::Mat ne;
    cv::compare(computed[l], gl[l], ne, cv::CMP_NE);
    differ += static_cast<std::size_t>(cv::countNonZero(ne));
    total += gl[l].total();
  }
  return static_cast<double>(differ) / static_cast<double>(total);
}

// The computed mipmaps are glGenerateMipmap's bytes where every level halves, stays 1 or goes
// from 3 to 1, and within one gray level of them otherwise, for every gray texture of the shipped
// worlds and for noise.
TEST(Textures, ComputedMipmapsAreThoseOfGenerateMipmap) {
  const auto context = render::internal::create_gl_context(render::GlBackend::kOsmesa);
  context->make_current();
  const render::internal::GlApi gl = render::internal::load_gl_api(*context);

  int exact = 0, other = 0;
  double worst_fraction = 0.0;
  for (const char* name : {"room", "corridor", "room_corridor", "corridor_windows"}) {
    const world::World w =
        world::load_world(std::string(MINAV_SOURCE_DIR) + "/worlds/" + name + "/" + name + ".glb");
    for (const world::Material& m : w.materials) {
      for (const cv::Mat* rgb : {&m.base_color_texture, &m.emissive_texture}) {
        if (rgb->empty())
          continue;
        cv::Mat gray;
        cv::cvtColor(*rgb, gray, cv::COLOR_RGB2GRAY);
        const std::string what = std::string(name) + " " + m.name;
        const double fraction = compare_levels(render::internal::computed_mipmaps(gray),
                                               generated_mipmaps(gl, gray), 1.0, what);
        if (exact_size(gray.cols) && exact_size(gray.rows)) {
          EXPECT_EQ(fraction, 0.0) << what;
          ++exact;
        } else {
          worst_fraction = std::max(worst_fraction, fraction);
          ++other;
        }
      }
    }
  }
  std::printf("%d textures of exact sizes, %d others: at most %.6f of their texels differ\n", exact,
              other, worst_fraction);
  EXPECT_GT(exact, 40);
  EXPECT_GT(other, 10);
  EXPECT_LT(worst_fraction, 0.001);

  std::mt19937 rng(3);
  for (const cv::Size size :
       {cv::Size(768, 384), cv::Size(96, 24), cv::Size(3, 1), cv::Size(1, 6), cv::Size(12, 3),
        cv::Size(1, 1), cv::Size(341, 1), cv::Size(1, 77), cv::Size(5, 7), cv::Size(288, 384)}) {
    cv::Mat noise(size, CV_8UC1);
    for (int i = 0; i < static_cast<int>(noise.total()); ++i)
      noise.data[i] = static_cast<unsigned char>(rng() & 0xff);
    const std::string what =
        "noise " + std::to_string(size.width) + "x" + std::to_string(size.height);
    const double fraction = compare_levels(render::internal::computed_mipmaps(noise),
                                           generated_mipmaps(gl, noise), 1.0, what);
    if (exact_size(size.width) && exact_size(size.height)) {
      EXPECT_EQ(fraction, 0.0) << what;
    }
  }
}

}  // namespace
