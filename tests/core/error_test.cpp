// Why a path cannot be read: the reasons minav's input errors give instead of a system exception.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "minav_core_error_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  fs::remove_all(p);
  return p;
}

TEST(UnreadableReason, NamesWhatThePathIsInsteadOfThrowing) {
  const fs::path file = scratch("file.txt");
  std::ofstream(file) << "text";
  const fs::path folder = scratch("folder");
  fs::create_directories(folder);
  const fs::path a = scratch("loop_a");
  const fs::path b = scratch("loop_b");
  fs::create_symlink(b, a);
  fs::create_symlink(a, b);
  const std::string too_long = (fs::temp_directory_path() / std::string(300, 'x')).string();

  EXPECT_EQ(minav::unreadable_file_reason(file), "");
  EXPECT_EQ(minav::unreadable_file_reason(scratch("missing.txt")), "no such file");
  EXPECT_EQ(minav::unreadable_file_reason(folder), "is a folder");
  EXPECT_EQ(minav::unreadable_file_reason("/dev/null"), "is not a regular file");
  EXPECT_NE(minav::unreadable_file_reason(a).find("symbolic links"), std::string::npos)
      << minav::unreadable_file_reason(a);
  EXPECT_NE(minav::unreadable_file_reason(too_long), "");

  EXPECT_EQ(minav::unreadable_folder_reason(folder), "");
  EXPECT_EQ(minav::unreadable_folder_reason(scratch("nowhere")), "no such folder");
  EXPECT_EQ(minav::unreadable_folder_reason(file), "is not a folder");
  EXPECT_NE(minav::unreadable_folder_reason(a).find("symbolic links"), std::string::npos);
}

}  // namespace
