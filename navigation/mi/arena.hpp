#pragma once

#include <cstddef>
#include <span>

namespace cv {
class MatAllocator;
}

namespace minav::navigation::internal {

/// One block of memory that the arrays of a prepared reference image are carved from (not
/// zeroed: the caller writes every element). A block of a megabyte or more comes from the kernel
/// directly, aligned to 2 MiB and advised for transparent huge pages: a key image is touched once,
/// right after it is built, and with 4 kB pages that first touch costs one page fault per 4 kB (a
/// few thousand per key image at 640 x 480, more than building its arrays); one of 128 kB or more
/// is carved from shared chunks on huge pages. Released blocks are kept for reuse (mapped ones a
/// few, up to kCachedBytes; carved ones for blocks of about their size), so references built and
/// dropped in a loop do not fault again. Move-only; the memory never moves, so the spans handed out
/// stay valid when the arena is moved. Thread-safe.
class PixelArena {
 public:
  PixelArena() = default;
  /// A block of `bytes` bytes.
  explicit PixelArena(std::size_t bytes);
  ~PixelArena();
  PixelArena(PixelArena&& other) noexcept;
  PixelArena& operator=(PixelArena&& other) noexcept;
  PixelArena(const PixelArena&) = delete;
  PixelArena& operator=(const PixelArena&) = delete;

  /// Bytes to reserve for an array of `count` elements of `size` bytes (with its alignment).
  [[nodiscard]] static std::size_t bytes_for(std::size_t count, std::size_t size) {
    return (count * size + kAlignment - 1) / kAlignment * kAlignment;
  }

  /// The next `count` elements of the block (64-byte aligned, not initialized). Throws
  /// std::logic_error when the block is exhausted.
  template <class T>
  [[nodiscard]] std::span<T> take(std::size_t count) {
    return std::span<T>(static_cast<T*>(take_bytes(bytes_for(count, sizeof(T)))), count);
  }

  static constexpr std::size_t kAlignment = 64;
  /// At most this many bytes of released blocks are kept for reuse.
  static constexpr std::size_t kCachedBytes = std::size_t{64} << 20;

 private:
  void* take_bytes(std::size_t bytes);
  void release() noexcept;

  std::byte* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t used_ = 0;
  void* mapping_ = nullptr;  // the mmap'd region when the block is one
  std::size_t mapping_size_ = 0;
  std::size_t slab_size_ = 0;  // the slab block's size when the block is one (else allocated)
};

/// A cv::Mat allocator whose blocks of 128 kB to 1 MB come from PixelArena's chunks on huge pages
/// (others from OpenCV's own): for images kept as long as a key image (its pixel copy), which
/// from the heap of the thread that makes them would be fresh 4 kB pages. Never destroyed.
[[nodiscard]] cv::MatAllocator* huge_page_mat_allocator();

}  // namespace minav::navigation::internal
