#include "navigation/memory/task_thread.hpp"

#include <stdexcept>
#include <utility>

namespace minav::navigation::internal {

TaskThread::TaskThread() : thread_([this] { run(); }) {}

TaskThread::~TaskThread() {
  {
    const std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void TaskThread::start(std::function<void()> task) {
  {
    const std::lock_guard lock(mutex_);
    if (busy_)
      throw std::logic_error("TaskThread: start while a task runs");
    task_ = std::move(task);
    failure_ = nullptr;
    busy_ = true;
  }
  changed_.notify_all();
}

void TaskThread::wait() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !busy_; });
  if (failure_)
    std::rethrow_exception(std::exchange(failure_, nullptr));
}

void TaskThread::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return closing_ || (busy_ && task_); });
    if (closing_ && !(busy_ && task_))
      return;
    std::function<void()> task = std::move(task_);
    task_ = nullptr;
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
    changed_.notify_all();
  }
}

}  // namespace minav::navigation::internal
