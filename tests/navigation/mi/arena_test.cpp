#include "navigation/mi/arena.hpp"

#include <gtest/gtest.h>

#include <cstdint>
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

TEST(PixelArena, EmptyBlockGivesEmptySpans) {
  PixelArena arena(0);
  EXPECT_TRUE(arena.take<float>(0).empty());
  EXPECT_THROW((void)arena.take<float>(1), std::logic_error);
}

}  // namespace
}  // namespace minav::navigation::internal
