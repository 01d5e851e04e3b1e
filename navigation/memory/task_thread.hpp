#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace minav::navigation::internal {

/// One worker thread that runs one task at a time: start() hands it a task, wait() blocks until
/// the task is done and rethrows what it threw. Kept for the lifetime of its owner, so a task per
/// camera frame costs a hand-over, not a thread start (and the thread's buffers stay warm).
///
/// Hand-overs come in bursts (the two registrations of a frame, then its two ω derivatives), and
/// waking a sleeping thread costs tens of microseconds on a virtual machine. So the worker polls
/// for its next task for up to `spin` after each one before it sleeps, and wait() polls for up to
/// `spin` before it sleeps, yielding the core every microsecond or so to any thread that wants
/// it; a zero `spin` always sleeps.
class TaskThread {
 public:
  explicit TaskThread(std::chrono::microseconds spin = kDefaultSpin);
  ~TaskThread();
  TaskThread(const TaskThread&) = delete;
  TaskThread& operator=(const TaskThread&) = delete;

  /// Runs `task` on the worker. Only one task at a time: wait() before the next start().
  void start(std::function<void()> task);
  /// Waits for the task started last; rethrows its exception, if any.
  void wait();

  static constexpr std::chrono::microseconds kDefaultSpin{200};

 private:
  void run();
  // Polls `until` (with acquire loads) for at most spin_; whether it came true.
  template <class Predicate>
  bool poll(Predicate until) const;

  const std::chrono::microseconds spin_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::function<void()> task_;
  bool busy_ = false;
  bool closing_ = false;
  std::exception_ptr failure_;
  // Mirrors of busy_ and "a task is waiting" for the polling (the mutex still guards the state).
  std::atomic<bool> busy_flag_{false};
  std::atomic<bool> posted_flag_{false};
  std::thread thread_;
};

}  // namespace minav::navigation::internal
