// minav's image files give the pixels of OpenCV's imgcodecs, which the tests (only) link.
#include "core/image_file.hpp"

#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

namespace minav::io {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(MINAV_SOURCE_DIR) / "tests" / "data";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(MINAV_BINARY_DIR) / "test_scratch" / "image_file";
  fs::create_directories(dir);
  return dir / name;
}

int cv_flag(ImageMode mode) {
  switch (mode) {
    case ImageMode::kGray:
      return cv::IMREAD_GRAYSCALE;
    case ImageMode::kColor:
      return cv::IMREAD_COLOR;
    case ImageMode::kUnchanged:
      break;
  }
  return cv::IMREAD_UNCHANGED;
}

void expect_same_pixels(const cv::Mat& a, const cv::Mat& b, const std::string& what) {
  ASSERT_FALSE(b.empty()) << what;
  ASSERT_FALSE(a.empty()) << what;
  ASSERT_EQ(a.type(), b.type()) << what;
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << what;
}

std::vector<std::uint8_t> file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

constexpr ImageMode kModes[] = {ImageMode::kGray, ImageMode::kColor, ImageMode::kUnchanged};

TEST(ImageFile, ReadsTheTestPhotosAsImreadDoes) {
  for (const char* name :
       {"photo_coffee.png", "small_coffee_64x48.png", "uniform_gray_coffee_size.png"}) {
    for (const ImageMode mode : kModes) {
      expect_same_pixels(read_image(kData / name, mode),
                         cv::imread((kData / name).string(), cv_flag(mode)),
                         std::string(name) + " mode " + std::to_string(cv_flag(mode)));
    }
  }
}

TEST(ImageFile, DecodesTheWorldsTexturesAsImdecodeDoes) {
  // The shipped worlds embed their textures as JPEG.
  int decoded = 0;
  for (const char* world : {"room", "corridor", "room_corridor", "corridor_windows"}) {
    Assimp::Importer importer;
    const fs::path file =
        fs::path(MINAV_SOURCE_DIR) / "worlds" / world / (std::string(world) + ".glb");
    const aiScene* scene = importer.ReadFile(file.string(), 0);
    ASSERT_NE(scene, nullptr) << file;
    for (unsigned t = 0; t < scene->mNumTextures; ++t) {
      const aiTexture* texture = scene->mTextures[t];
      ASSERT_EQ(texture->mHeight, 0u) << "compressed texture expected";
      const auto* data = reinterpret_cast<const std::uint8_t*>(texture->pcData);
      const std::vector<std::uint8_t> bytes(data, data + texture->mWidth);
      for (const ImageMode mode : {ImageMode::kColor, ImageMode::kGray}) {
        expect_same_pixels(decode_image(bytes, mode), cv::imdecode(bytes, cv_flag(mode)),
                           std::string(world) + " texture " + std::to_string(t));
      }
      ++decoded;
    }
  }
  EXPECT_GT(decoded, 40);
}

TEST(ImageFile, DecodesEveryPngLayoutAsImreadDoes) {
  cv::RNG rng(7);
  cv::Mat gray(37, 53, CV_8UC1), bgr(37, 53, CV_8UC3), bgra(37, 53, CV_8UC4);
  cv::Mat gray16(37, 53, CV_16UC1), bgr16(37, 53, CV_16UC3);
  for (cv::Mat* m : {&gray, &bgr, &bgra, &gray16, &bgr16})
    rng.fill(*m, cv::RNG::UNIFORM, 0, m->depth() == CV_8U ? 256 : 65536);
  int k = 0;
  for (const cv::Mat* m : {&gray, &bgr, &bgra, &gray16, &bgr16}) {
    const fs::path file = scratch("layout_" + std::to_string(k++) + ".png");
    ASSERT_TRUE(cv::imwrite(file.string(), *m));
    for (const ImageMode mode : kModes) {
      expect_same_pixels(read_image(file, mode), cv::imread(file.string(), cv_flag(mode)),
                         file.string() + " mode " + std::to_string(cv_flag(mode)));
    }
  }
}

TEST(ImageFile, WritesPngsThatReadBackAndMatchImwrite) {
  // A photo: its runs and smooth areas exercise the encoder's settings (noise does not).
  const cv::Mat bgr = cv::imread((kData / "photo_coffee.png").string(), cv::IMREAD_COLOR);
  const cv::Mat gray = cv::imread((kData / "photo_coffee.png").string(), cv::IMREAD_GRAYSCALE);
  for (const cv::Mat* m : {&gray, &bgr}) {
    const fs::path mine = scratch("written.png");
    const fs::path theirs = scratch("imwrite.png");
    std::string why;
    ASSERT_TRUE(write_image(mine, *m, &why)) << why;
    ASSERT_TRUE(cv::imwrite(theirs.string(), *m));
    expect_same_pixels(cv::imread(mine.string(), cv::IMREAD_UNCHANGED), *m, "read back");
    // The same encoder settings as imwrite's defaults: the same file.
    EXPECT_EQ(file_bytes(mine), file_bytes(theirs));
  }
}

TEST(ImageFile, OtherFormatsGoThroughImgcodecs) {
  cv::Mat bgr(20, 30, CV_8UC3);
  cv::RNG(5).fill(bgr, cv::RNG::UNIFORM, 0, 256);
  const fs::path bmp = scratch("other.bmp");
  std::string why;
  ASSERT_TRUE(write_image(bmp, bgr, &why)) << why;
  expect_same_pixels(cv::imread(bmp.string(), cv::IMREAD_COLOR), bgr, "bmp written");
  for (const ImageMode mode : kModes)
    expect_same_pixels(read_image(bmp, mode), cv::imread(bmp.string(), cv_flag(mode)), "bmp read");
}

TEST(ImageFile, BadInputGivesNoImage) {
  const std::vector<std::uint8_t> none;
  EXPECT_TRUE(decode_image(none, ImageMode::kColor).empty());
  const std::vector<std::uint8_t> text{'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'};
  EXPECT_TRUE(decode_image(text, ImageMode::kColor).empty());
  // A PNG and a JPEG cut short.
  std::vector<std::uint8_t> png = file_bytes(kData / "photo_coffee.png");
  png.resize(png.size() / 2);
  EXPECT_TRUE(decode_image(png, ImageMode::kGray).empty());
  std::vector<std::uint8_t> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", cv::Mat(32, 32, CV_8UC3, cv::Scalar(10, 200, 30)), jpeg));
  jpeg.resize(20);  // inside its header
  EXPECT_TRUE(decode_image(jpeg, ImageMode::kColor).empty());
  // A JPEG cut inside its scan data: libjpeg would fill the rest with gray (and cv::imdecode
  // return that); it is refused.
  cv::Mat noise(64, 64, CV_8UC3);
  cv::randu(noise, 0, 256);
  std::vector<std::uint8_t> cut;
  ASSERT_TRUE(cv::imencode(".jpg", noise, cut));
  EXPECT_FALSE(decode_image(cut, ImageMode::kColor).empty());
  // Without only its end marker (the last two bytes) every pixel is there: it is read.
  std::vector<std::uint8_t> no_end(cut.begin(), cut.end() - 2);
  EXPECT_EQ(cv::norm(decode_image(no_end, ImageMode::kColor), decode_image(cut, ImageMode::kColor),
                     cv::NORM_INF),
            0.0);
  cut.resize(cut.size() * 6 / 10);
  EXPECT_TRUE(decode_image(cut, ImageMode::kColor).empty());
  EXPECT_TRUE(decode_image(cut, ImageMode::kGray).empty());
  EXPECT_TRUE(read_image(scratch("missing.png"), ImageMode::kGray).empty());
  std::string why;
  EXPECT_FALSE(write_image(scratch("no_dir") / "x.png", cv::Mat(4, 4, CV_8UC1), &why));
  EXPECT_FALSE(why.empty());
  EXPECT_FALSE(write_image(scratch("float.png"), cv::Mat(4, 4, CV_32FC1), &why));
  EXPECT_EQ(why, "expected an 8-bit gray or BGR image");
}

// A header that claims a huge image in a file of a few bytes: refused before anything is
// allocated (a terabyte for the PNG, whose allocation threw; 4 GB for the JPEGs, which libjpeg
// filled with gray row by row).
TEST(ImageFile, HeadersClaimingMoreThanTheMostPixelsGiveNoImage) {
  // 1000000 x 1000000 8-bit gray (libpng's largest), valid checksums, two bytes of pixels.
  const std::vector<std::uint8_t> png{
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x0f, 0x42, 0x40, 0x00, 0x0f, 0x42, 0x40, 0x08, 0x00, 0x00, 0x00,
      0x00, 0x79, 0x06, 0x67, 0xa1, 0x00, 0x00, 0x00, 0x0a, 0x49, 0x44, 0x41, 0x54, 0x78,
      0x9c, 0x63, 0x60, 0x00, 0x00, 0x00, 0x02, 0x00, 0x01, 0x48, 0xaf, 0xa4, 0x71, 0x00,
      0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  for (const ImageMode mode : kModes)
    EXPECT_TRUE(decode_image(png, mode).empty());
  // 16 x 16 baseline and progressive JPEGs whose frame header says 65500 x 65500, cut after
  // their first bytes of scan data.
  for (const int progressive : {0, 1}) {
    std::vector<std::uint8_t> jpeg;
    ASSERT_TRUE(cv::imencode(".jpg", cv::Mat(16, 16, CV_8UC3, cv::Scalar(10, 200, 30)), jpeg,
                             {cv::IMWRITE_JPEG_PROGRESSIVE, progressive}));
    const std::uint8_t sof = progressive != 0 ? 0xC2 : 0xC0;
    std::size_t at = 0;
    while (at + 9 < jpeg.size() && !(jpeg[at] == 0xFF && jpeg[at + 1] == sof))
      ++at;
    ASSERT_LT(at + 9, jpeg.size()) << "no SOF marker";
    // FF Cn, length (2 bytes), precision (1 byte), then height and width, big-endian.
    for (const std::size_t byte : {at + 5, at + 7}) {
      jpeg[byte] = 0xFF;
      jpeg[byte + 1] = 0xDC;
    }
    jpeg.resize(jpeg.size() - 8);
    for (const ImageMode mode : kModes)
      EXPECT_TRUE(decode_image(jpeg, mode).empty()) << "progressive " << progressive;
  }
}

}  // namespace
}  // namespace minav::io
