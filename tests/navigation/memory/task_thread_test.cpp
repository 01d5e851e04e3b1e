// The worker thread of the comparator's pairs: tasks run on another thread, one at a time, their
// exceptions reach wait(), and polling or sleeping gives the same hand-over.
#include "navigation/memory/task_thread.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace minav::navigation::internal {
namespace {

using std::chrono::microseconds;

class TaskThreadSpin : public ::testing::TestWithParam<int> {};

TEST_P(TaskThreadSpin, RunsEachTaskOnTheWorkerAndWaitSeesItsWrites) {
  TaskThread worker{microseconds(GetParam())};
  const std::thread::id here = std::this_thread::get_id();
  long sum = 0;
  for (int i = 1; i <= 500; ++i) {
    std::thread::id there;
    worker.start([&, i] {
      there = std::this_thread::get_id();
      sum += i;  // read after wait() without other synchronization
    });
    worker.wait();
    EXPECT_NE(there, here);
    // A gap longer than the polling: the worker has gone to sleep when the next task comes.
    if (i % 100 == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_EQ(sum, 500L * 501L / 2L);
}

TEST_P(TaskThreadSpin, RethrowsTheTasksExceptionOnceAndKeepsWorking) {
  TaskThread worker{microseconds(GetParam())};
  worker.start([] { throw std::runtime_error("task failed"); });
  EXPECT_THROW(worker.wait(), std::runtime_error);
  bool ran = false;
  worker.start([&] { ran = true; });
  EXPECT_NO_THROW(worker.wait());
  EXPECT_TRUE(ran);
}

TEST_P(TaskThreadSpin, RefusesASecondTaskBeforeWait) {
  TaskThread worker{microseconds(GetParam())};
  worker.start([] { std::this_thread::sleep_for(std::chrono::milliseconds(20)); });
  EXPECT_THROW(worker.start([] {}), std::logic_error);
  worker.wait();
}

TEST_P(TaskThreadSpin, StopsWhetherIdleOrJustAfterATask) {
  { TaskThread idle{microseconds(GetParam())}; }
  TaskThread worker{microseconds(GetParam())};
  worker.start([] {});
  worker.wait();
  // Destroyed while the worker polls for its next task.
}

INSTANTIATE_TEST_SUITE_P(PollingOrSleeping, TaskThreadSpin, ::testing::Values(0, 200, 20000));

}  // namespace
}  // namespace minav::navigation::internal
