#include "navigation/mi/arena.hpp"

#include <sys/mman.h>

#include <opencv2/core/core_c.h>  // CV_AUTOSTEP
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>
#include <opencv2/core/mat.hpp>
#include <stdexcept>
#include <utility>
#include <vector>

namespace minav::navigation::internal {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
// From this size a block is mapped on its own.
constexpr std::size_t kMapThreshold = std::size_t{1} << 20;
// From this size to kMapThreshold a block is carved from a shared slab on huge pages (below, the
// heap recycles small blocks without faults).
constexpr std::size_t kSlabThreshold = std::size_t{128} << 10;
constexpr std::size_t kSlabChunk = std::size_t{32} << 20;

// Released mappings kept for reuse.
struct Mapping {
  void* address = nullptr;
  std::size_t size = 0;
};
std::mutex cache_mutex;
std::vector<Mapping> cache;  // guarded by cache_mutex
std::size_t cached_bytes = 0;

// Takes the most recently released block of at least `size` bytes and not much more out of
// `blocks`, or none (the caller holds the lock that guards them).
Mapping take_fitting(std::vector<Mapping>& blocks, std::size_t size) {
  for (std::size_t i = blocks.size(); i-- > 0;) {
    if (blocks[i].size >= size && blocks[i].size <= size + size / 4) {
      const Mapping m = blocks[i];
      blocks.erase(blocks.begin() + static_cast<std::ptrdiff_t>(i));
      return m;
    }
  }
  return {};
}

// A cached mapping for a block of `size` bytes, or none.
Mapping reuse(std::size_t size) {
  const std::lock_guard lock(cache_mutex);
  const Mapping m = take_fitting(cache, size);
  cached_bytes -= m.size;
  return m;
}

void give_back(Mapping m) {
  {
    const std::lock_guard lock(cache_mutex);
    if (cached_bytes + m.size <= PixelArena::kCachedBytes) {
      cache.push_back(m);
      cached_bytes += m.size;
      return;
    }
  }
  munmap(m.address, m.size);
}

// Mid-sized blocks: the arrays of a key image once its half-resolution derivatives are made on
// use (about 0.9 MB at 640 x 480), its reduced copy's, its pixel copy (huge_page_mat_allocator).
// From the heap of the thread that builds them they were fresh 4 kB pages, one page fault each
// (about 15 us here); carved one after the other from chunks mapped on huge pages, two of them
// share one fault. Released blocks are kept
// for blocks of about their size; the chunks stay mapped.
std::mutex slab_mutex;
std::byte* slab_next = nullptr;  // guarded by slab_mutex
std::size_t slab_left = 0;
std::vector<Mapping> slab_free;

void* slab_take(std::size_t size) {
  const std::lock_guard lock(slab_mutex);
  if (const Mapping m = take_fitting(slab_free, size); m.address != nullptr)
    return m.address;
  if (slab_left < size) {
    void* p = mmap(nullptr, kSlabChunk + kHugePage, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED)
      return nullptr;
    const auto base = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t aligned = (base + kHugePage - 1) & ~(kHugePage - 1);
    if (aligned > base)
      munmap(p, aligned - base);
    if (const std::size_t tail = base + kSlabChunk + kHugePage - (aligned + kSlabChunk); tail > 0)
      munmap(reinterpret_cast<void*>(aligned + kSlabChunk), tail);
    (void)madvise(reinterpret_cast<void*>(aligned), kSlabChunk, MADV_HUGEPAGE);
    // The rest of the chunk before is left unused.
    slab_next = reinterpret_cast<std::byte*>(aligned);
    slab_left = kSlabChunk;
  }
  void* p = slab_next;
  slab_next += size;
  slab_left -= size;
  return p;
}

void slab_give_back(void* address, std::size_t size) {
  const std::lock_guard lock(slab_mutex);
  slab_free.push_back(Mapping{address, size});
}

// cv::Mat's default allocation (the fields of OpenCV's standard allocator) with the block from the
// chunks when its size is in their range.
class HugePageMatAllocator final : public cv::MatAllocator {
 public:
  cv::UMatData* allocate(int dims, const int* sizes, int type, void* data0, std::size_t* step,
                         cv::AccessFlag, cv::UMatUsageFlags) const override {
    std::size_t total = CV_ELEM_SIZE(type);
    for (int i = dims - 1; i >= 0; --i) {
      if (step != nullptr) {
        if (data0 != nullptr && step[i] != CV_AUTOSTEP)
          total = step[i];
        else
          step[i] = total;
      }
      total *= static_cast<std::size_t>(sizes[i]);
    }
    auto* u = new cv::UMatData(this);
    if (data0 != nullptr) {
      u->data = u->origdata = static_cast<uchar*>(data0);
      u->flags |= cv::UMatData::USER_ALLOCATED;
    } else if (carved(total)) {
      void* p = slab_take(PixelArena::bytes_for(total, 1));
      if (p == nullptr) {
        delete u;
        throw std::bad_alloc();
      }
      u->data = u->origdata = static_cast<uchar*>(p);
    } else {
      u->data = u->origdata = static_cast<uchar*>(cv::fastMalloc(total));
    }
    u->size = total;
    return u;
  }
  bool allocate(cv::UMatData* u, cv::AccessFlag, cv::UMatUsageFlags) const override {
    return u != nullptr;
  }
  void deallocate(cv::UMatData* u) const override {
    if (u == nullptr)
      return;
    if ((u->flags & cv::UMatData::USER_ALLOCATED) == 0) {
      if (carved(u->size))
        slab_give_back(u->origdata, PixelArena::bytes_for(u->size, 1));
      else
        cv::fastFree(u->origdata);
    }
    delete u;
  }

 private:
  static bool carved(std::size_t bytes) { return bytes >= kSlabThreshold && bytes < kMapThreshold; }
};

}  // namespace

cv::MatAllocator* huge_page_mat_allocator() {
  static cv::MatAllocator* const allocator = new HugePageMatAllocator;
  return allocator;
}

PixelArena::PixelArena(std::size_t bytes) : size_(bytes) {
  if (bytes == 0)
    return;
  if (bytes >= kMapThreshold) {
    const std::size_t kept = (bytes + 4095) / 4096 * 4096;  // whole pages
    const Mapping cached = reuse(kept);
    if (cached.address != nullptr) {
      mapping_ = cached.address;
      mapping_size_ = cached.size;
      data_ = static_cast<std::byte*>(mapping_);
      return;
    }
    // Over-map by a huge page to align the block on one, then return the margins.
    const std::size_t length = kept + kHugePage;
    void* p = mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED)
      throw std::bad_alloc();
    const auto base = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t aligned = (base + kHugePage - 1) & ~(kHugePage - 1);
    const std::size_t head = aligned - base;
    const std::size_t tail = length - head - kept;
    if (head > 0)
      munmap(p, head);
    if (tail > 0)
      munmap(reinterpret_cast<void*>(aligned + kept), tail);
    mapping_ = reinterpret_cast<void*>(aligned);
    mapping_size_ = kept;
    // Only advice: without transparent huge pages the block is ordinary memory.
    (void)madvise(mapping_, mapping_size_, MADV_HUGEPAGE);
    data_ = static_cast<std::byte*>(mapping_);
  } else if (bytes >= kSlabThreshold) {
    // Whole kAlignment units keep the next block aligned.
    const std::size_t kept = bytes_for(bytes, 1);
    void* p = slab_take(kept);
    if (p == nullptr)
      throw std::bad_alloc();
    data_ = static_cast<std::byte*>(p);
    slab_size_ = kept;
  } else {
    // The kAlignment of the arrays is kept by aligning the start.
    void* p = std::aligned_alloc(kAlignment, bytes_for(bytes, 1));
    if (p == nullptr)
      throw std::bad_alloc();
    data_ = static_cast<std::byte*>(p);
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
      mapping_size_(std::exchange(other.mapping_size_, 0)),
      slab_size_(std::exchange(other.slab_size_, 0)) {}

PixelArena& PixelArena::operator=(PixelArena&& other) noexcept {
  if (this != &other) {
    release();
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    used_ = std::exchange(other.used_, 0);
    mapping_ = std::exchange(other.mapping_, nullptr);
    mapping_size_ = std::exchange(other.mapping_size_, 0);
    slab_size_ = std::exchange(other.slab_size_, 0);
  }
  return *this;
}

void PixelArena::release() noexcept {
  if (mapping_ != nullptr)
    give_back(Mapping{mapping_, mapping_size_});
  else if (slab_size_ > 0)
    slab_give_back(data_, slab_size_);
  else
    std::free(data_);
  data_ = nullptr;
  mapping_ = nullptr;
  size_ = used_ = mapping_size_ = slab_size_ = 0;
}

void* PixelArena::take_bytes(std::size_t bytes) {
  if (bytes > size_ - used_)
    throw std::logic_error("PixelArena: block exhausted");
  void* p = data_ + used_;
  used_ += bytes;
  return p;
}

}  // namespace minav::navigation::internal
