#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace minav::navigation::internal {

/// One worker thread that runs one task at a time: start() hands it a task, wait() blocks until
/// the task is done and rethrows what it threw. Kept for the lifetime of its owner, so a task per
/// camera frame costs a hand-over, not a thread start (and the thread's buffers stay warm).
class TaskThread {
 public:
  TaskThread();
  ~TaskThread();
  TaskThread(const TaskThread&) = delete;
  TaskThread& operator=(const TaskThread&) = delete;

  /// Runs `task` on the worker. Only one task at a time: wait() before the next start().
  void start(std::function<void()> task);
  /// Waits for the task started last; rethrows its exception, if any.
  void wait();

 private:
  void run();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::function<void()> task_;
  bool busy_ = false;
  bool closing_ = false;
  std::exception_ptr failure_;
  std::thread thread_;
};

}  // namespace minav::navigation::internal
