#include "navigation/memory/task_thread.hpp"

#include <stdexcept>
#include <utility>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace minav::navigation::internal {

namespace {

// A short pause in a polling loop (lets the other hardware thread of a core run).
inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

}  // namespace

TaskThread::TaskThread(std::chrono::microseconds spin) : spin_(spin), thread_([this] { run(); }) {}

TaskThread::~TaskThread() {
  {
    const std::lock_guard lock(mutex_);
    closing_ = true;
  }
  posted_flag_.store(true, std::memory_order_release);  // ends a poll
  changed_.notify_all();
  thread_.join();
}

template <class Predicate>
bool TaskThread::poll(Predicate until) const {
  if (spin_.count() <= 0)
    return until();
  const auto deadline = std::chrono::steady_clock::now() + spin_;
  for (;;) {
    for (int i = 0; i < 64; ++i) {
      if (until())
        return true;
      relax();
    }
    // Lets a thread that waits for this core run (the renderer's, on a machine with fewer cores
    // than busy threads); returns at once when there is none.
    std::this_thread::yield();
    if (std::chrono::steady_clock::now() >= deadline)
      return until();
  }
}

void TaskThread::start(std::function<void()> task) {
  {
    const std::lock_guard lock(mutex_);
    if (busy_)
      throw std::logic_error("TaskThread: start while a task runs");
    task_ = std::move(task);
    failure_ = nullptr;
    busy_ = true;
    busy_flag_.store(true, std::memory_order_relaxed);
    posted_flag_.store(true, std::memory_order_release);
  }
  changed_.notify_all();
}

void TaskThread::wait() {
  (void)poll([this] { return !busy_flag_.load(std::memory_order_acquire); });
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !busy_; });
  if (failure_)
    std::rethrow_exception(std::exchange(failure_, nullptr));
}

void TaskThread::run() {
  for (;;) {
    (void)poll([this] { return posted_flag_.load(std::memory_order_acquire); });
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return closing_ || (busy_ && task_); });
    if (closing_ && !(busy_ && task_))
      return;
    std::function<void()> task = std::move(task_);
    task_ = nullptr;
    posted_flag_.store(false, std::memory_order_relaxed);
    lock.unlock();
    std::exception_ptr failure;
    try {
      task();
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    failure_ = failure;
    busy_ = false;
    busy_flag_.store(false, std::memory_order_release);
    lock.unlock();
    changed_.notify_all();
  }
}

}  // namespace minav::navigation::internal
