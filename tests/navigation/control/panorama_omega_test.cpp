// The sign and the basin of the ω law with the real MI derivatives, on views cut from a photograph.
#include <gtest/gtest.h>

#include <cmath>

#include "navigation/control/omega_law.hpp"
#include "navigation/memory/mi_comparator.hpp"
#include "tests/navigation/panorama_views.hpp"

namespace minav::navigation {
namespace {

using testing::PanoramaPath;
using testing::PanoramaViews;

constexpr double kDeg = PanoramaPath::kDeg;

double omega_for(const PanoramaViews& views, double key_x0, double heading_offset_rad) {
  MiComparator comparator(views.camera());
  comparator.add_reference(views.view(key_x0, 0.0, 1.2));
  comparator.set_current(views.view(key_x0, heading_offset_rad, 1.2));
  return compute_velocity(ControlParameters{}, comparator.omega_derivatives(0), std::nullopt)
      .omega_radps;
}

TEST(PanoramaOmega, YawedLeftTurnsRightAndYawedRightTurnsLeft) {
  const PanoramaViews views;
  for (double x0 : {150.0, 400.0, 650.0}) {  // coffee, astronaut, rocket
    for (double deg : {1.0, 2.0, 3.0}) {
      // Yawed LEFT of the key: the key's content is seen shifted RIGHT; ω must be negative.
      EXPECT_LT(omega_for(views, x0, deg * kDeg), 0.0) << "x0 " << x0 << ", " << deg << " deg left";
      EXPECT_GT(omega_for(views, x0, -deg * kDeg), 0.0)
          << "x0 " << x0 << ", " << deg << " deg right";
    }
  }
}

TEST(PanoramaOmega, RepeatedStepsBringTheHeadingBack) {
  const PanoramaViews views;
  for (double start_deg : {-4.0, 4.0}) {
    MiComparator comparator(views.camera());
    comparator.add_reference(views.view(400.0, 0.0, 1.2));
    double heading = start_deg * kDeg;
    for (int i = 0; i < 8; ++i) {
      comparator.set_current(views.view(400.0, heading, 1.2));
      // ω over one second of a 5 Hz loop (gain 1 per frame would be a full Newton step).
      heading +=
          0.5 * compute_velocity(ControlParameters{}, comparator.omega_derivatives(0), std::nullopt)
                    .omega_radps;
    }
    EXPECT_LT(std::abs(heading), 0.5 * kDeg) << "from " << start_deg << " deg";
  }
}

}  // namespace
}  // namespace minav::navigation
