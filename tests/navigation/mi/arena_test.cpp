#include "navigation/mi/arena.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <utility>

namespace minav::navigation::internal {
namespace {

void check_block(std::size_t count) {
  PixelArena arena(PixelArena::bytes_for(count, sizeof(float)) + PixelArena::bytes_for(count, 1));
  const std::span<float> f = arena.take<float>(count);
  const std::span<std::uint8_t> c = arena.take<std::uint8_t>(count);
  ASSERT_EQ(f.size(), count);
  ASSERT_EQ(c.size(), count);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(f.data()) % PixelArena::kAlignment, 0u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(c.data()) % PixelArena::kAlignment, 0u);
  for (std::size_t i = 0; i < count; ++i) {
    f[i] = static_cast<float>(i);
    c[i] = static_cast<std::uint8_t>(i);
  }
  EXPECT_EQ(f[count / 2], static_cast<float>(count / 2));
  f.back() = 1.5f;
  c.back() = 7;
  EXPECT_THROW((void)arena.take<std::uint8_t>(1), std::logic_error);
  // Moving keeps the memory where it is.
  PixelArena moved(std::move(arena));
  EXPECT_EQ(f.back(), 1.5f);
  EXPECT_EQ(c.back(), 7u);
  PixelArena assigned;
  assigned = std::move(moved);
  EXPECT_EQ(f.back(), 1.5f);
}

TEST(PixelArena, SmallBlocksAreAlignedAndBounded) {
  check_block(1000);
}

TEST(PixelArena, LargeBlocksAreAlignedAndBounded) {
  check_block(640 * 480 * 3);
}

TEST(PixelArena, ReleasedLargeBlocksAreReused) {
  const std::size_t bytes = std::size_t{8} << 20;
  void* first = nullptr;
  {
    PixelArena arena(bytes);
    first = arena.take<std::uint8_t>(bytes).data();
  }
  PixelArena again(bytes);
  EXPECT_EQ(again.take<std::uint8_t>(bytes).data(), first);
  // A much smaller block does not take a large cached one.
  PixelArena small(std::size_t{2} << 20);
  EXPECT_NE(small.take<std::uint8_t>(std::size_t{2} << 20).data(), first);
}

TEST(PixelArena, MidSizedBlocksAreAlignedBoundedAndDisjoint) {
  // 128 kB to 1 MB: carved from shared chunks, one after the other.
  check_block(640 * 480 / 2);
  const std::size_t bytes = 300 * 1024;
  PixelArena a(bytes);
  PixelArena b(bytes);
  const std::span<std::uint8_t> x = a.take<std::uint8_t>(bytes);
  const std::span<std::uint8_t> y = b.take<std::uint8_t>(bytes);
  EXPECT_TRUE(x.data() + bytes <= y.data() || y.data() + bytes <= x.data());
  std::fill(x.begin(), x.end(), std::uint8_t{1});
  std::fill(y.begin(), y.end(), std::uint8_t{2});
  EXPECT_EQ(x.back(), 1u);
  EXPECT_EQ(y.front(), 2u);
}

TEST(PixelArena, ReleasedMidSizedBlocksAreReused) {
  const std::size_t bytes = 700 * 1024;
  void* first = nullptr;
  {
    PixelArena arena(bytes);
    first = arena.take<std::uint8_t>(bytes).data();
  }
  PixelArena again(bytes);
  EXPECT_EQ(again.take<std::uint8_t>(bytes).data(), first);
  // A much smaller one does not take a larger released block.
  void* second = nullptr;
  {
    PixelArena arena(bytes);
    second = arena.take<std::uint8_t>(bytes).data();
  }
  PixelArena small(200 * 1024);
  EXPECT_NE(small.take<std::uint8_t>(200 * 1024).data(), second);
}

TEST(PixelArena, MatAllocatorSharesAndReusesItsBlocks) {
  // A 640 x 480 gray image: carved from the chunks, shared by copies, given back by the last.
  cv::Mat a;
  a.allocator = huge_page_mat_allocator();
  a.create(480, 640, CV_8UC1);
  a.setTo(7);
  cv::Mat b = a;
  EXPECT_EQ(b.data, a.data);
  EXPECT_EQ(b.at<std::uint8_t>(479, 639), 7u);
  const void* block = a.data;
  a.release();
  EXPECT_EQ(b.at<std::uint8_t>(0, 0), 7u);  // still held by b
  b.release();
  cv::Mat c;
  c.allocator = huge_page_mat_allocator();
  c.create(480, 640, CV_8UC1);
  EXPECT_EQ(static_cast<const void*>(c.data), block);
  // Smaller and larger images come from OpenCV's own allocation and work alike.
  for (const cv::Size size : {cv::Size(16, 16), cv::Size(1024, 1024)}) {
    cv::Mat m;
    m.allocator = huge_page_mat_allocator();
    m.create(size, CV_32FC1);
    m.setTo(1.5f);
    EXPECT_EQ(cv::sum(m)[0], 1.5 * size.area());
  }
  // A copy made into it holds the pixels.
  cv::Mat source(480, 640, CV_8UC1, cv::Scalar(3));
  cv::Mat copy;
  copy.allocator = huge_page_mat_allocator();
  source.copyTo(copy);
  EXPECT_EQ(cv::norm(copy, source, cv::NORM_INF), 0.0);
}

TEST(PixelArena, EmptyBlockGivesEmptySpans) {
  PixelArena arena(0);
  EXPECT_TRUE(arena.take<float>(0).empty());
  EXPECT_THROW((void)arena.take<float>(1), std::logic_error);
}

}  // namespace
}  // namespace minav::navigation::internal
