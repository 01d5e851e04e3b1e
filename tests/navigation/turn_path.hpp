#pragma once

// The taught path of the navigator tests on the fake scene: heading against distance, 1 m
// straight, a 90 degree left arc over 1.5 m, 1 m straight; and the navigator they drive.

#include <memory>
#include <numbers>

#include "navigation/navigator.hpp"
#include "tests/navigation/fake_comparator.hpp"

namespace minav::navigation::testing {

inline constexpr double kDeg = std::numbers::pi / 180.0;
inline constexpr double kPathLength_m = 3.5;

inline double path_heading(double s_m) {
  if (s_m < 1.0)
    return 0.0;
  if (s_m < 2.5)
    return (s_m - 1.0) / 1.5 * 90.0 * kDeg;
  return 90.0 * kDeg;
}

/// A navigator on the fake scene and the fake it registers with.
struct Rig {
  FakeComparator* fake = nullptr;
  std::unique_ptr<Navigator> navigator;
  std::size_t key_count = 0;
};

}  // namespace minav::navigation::testing
