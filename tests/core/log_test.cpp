#include "core/log.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.hpp"

namespace {

TEST(Log, MessagesGoThroughTheInstalledSink) {
  std::vector<std::string> seen;
  auto previous = minav::log::set_sink(
      [&](minav::log::Level, std::string_view message) { seen.emplace_back(message); });
  minav::log::info("one");
  minav::log::warning("two");
  minav::log::set_sink(previous);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], "one");
  EXPECT_EQ(seen[1], "two");
}

TEST(Error, WhereWhatJoinsLocationAndMessage) {
  EXPECT_EQ(minav::where_what("a.yaml:3:1", "unknown key 'x'"), "a.yaml:3:1: unknown key 'x'");
  EXPECT_EQ(minav::where_what("", "bad"), "bad");
}

}  // namespace
