#include "navigation/mi/arena.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <utility>

namespace minav::navigation::internal {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
// Below this a block comes from the allocator: the heap recycles small blocks without faults.
constexpr std::size_t kMapThreshold = std::size_t{1} << 20;

}  // namespace

PixelArena::PixelArena(std::size_t bytes) : size_(bytes) {
  if (bytes == 0)
    return;
  if (bytes >= kMapThreshold) {
    // Over-map by a huge page to align the block on one, then return the margins.
    const std::size_t length = bytes + kHugePage;
    void* p = mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED)
      throw std::bad_alloc();
    const auto base = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t aligned = (base + kHugePage - 1) & ~(kHugePage - 1);
    const std::size_t head = aligned - base;
    const std::size_t tail = length - head - bytes;
    const std::size_t kept = (bytes + 4095) / 4096 * 4096;  // whole pages
    if (head > 0)
      munmap(p, head);
    if (tail > kept - bytes)
      munmap(reinterpret_cast<void*>(aligned + kept), tail - (kept - bytes));
    mapping_ = reinterpret_cast<void*>(aligned);
    mapping_size_ = kept;
    // Only advice: without transparent huge pages the block is ordinary zeroed memory.
    (void)madvise(mapping_, mapping_size_, MADV_HUGEPAGE);
    data_ = static_cast<std::byte*>(mapping_);
  } else {
    // calloc: zeroed; the kAlignment of the arrays is kept by aligning the start.
    void* p = std::aligned_alloc(kAlignment, bytes_for(bytes, 1));
    if (p == nullptr)
      throw std::bad_alloc();
    data_ = static_cast<std::byte*>(p);
    std::fill(data_, data_ + bytes, std::byte{0});
  }
}

PixelArena::~PixelArena() {
  release();
}

PixelArena::PixelArena(PixelArena&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      used_(std::exchange(other.used_, 0)),
      mapping_(std::exchange(other.mapping_, nullptr)),
      mapping_size_(std::exchange(other.mapping_size_, 0)) {}

PixelArena& PixelArena::operator=(PixelArena&& other) noexcept {
  if (this != &other) {
    release();
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    used_ = std::exchange(other.used_, 0);
    mapping_ = std::exchange(other.mapping_, nullptr);
    mapping_size_ = std::exchange(other.mapping_size_, 0);
  }
  return *this;
}

void PixelArena::release() noexcept {
  if (mapping_ != nullptr)
    munmap(mapping_, mapping_size_);
  else
    std::free(data_);
  data_ = nullptr;
  mapping_ = nullptr;
  size_ = used_ = mapping_size_ = 0;
}

void* PixelArena::take_bytes(std::size_t bytes) {
  if (bytes > size_ - used_)
    throw std::logic_error("PixelArena: block exhausted");
  void* p = data_ + used_;
  used_ += bytes;
  return p;
}

}  // namespace minav::navigation::internal
