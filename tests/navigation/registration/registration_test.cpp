// Tests of the multi-scale MI translation registration (navigation/registration).
#include "navigation/registration/registration.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "tests/navigation/photo_pairs.hpp"

namespace minav::navigation {
namespace {

using test::make_pair;

double error_px(const RegistrationResult& r, const test::PhotoPair& p) {
  return std::hypot(r.tx - p.dx, r.ty - p.dy);
}

TEST(Registration, SignConvention) {
  // b is a's content moved 7 px right and 3 px up: registration of a to b returns (+7, -3).
  const test::PhotoPair p = make_pair(0, 7.0, -3.0, false);
  const RegistrationResult r = register_translation(p.a, p.b);
  EXPECT_NEAR(r.tx, 7.0, 0.05);
  EXPECT_NEAR(r.ty, -3.0, 0.05);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.mi, 0.5);
}

TEST(Registration, AUniformImageNeverConverges) {
  // No texture, no MI maximum: the steps vanish at once, which must not read as convergence.
  const test::PhotoPair p = make_pair(0, 7.0, -3.0, false);
  const cv::Mat uniform(p.a.size(), CV_8UC1, cv::Scalar(128));
  const RegistrationResult textured = register_translation(p.a, p.b);
  EXPECT_TRUE(textured.converged);
  const RegistrationResult to_uniform = register_translation(p.a, uniform);
  const RegistrationResult from_uniform = register_translation(uniform, p.b);
  const RegistrationResult both = register_translation(uniform, uniform);
  EXPECT_FALSE(to_uniform.converged) << "mi " << to_uniform.mi;
  EXPECT_FALSE(from_uniform.converged) << "mi " << from_uniform.mi;
  EXPECT_FALSE(both.converged) << "mi " << both.mi;
  // Coarse mode (no search, a few iterations) likewise.
  EXPECT_FALSE(register_translation(uniform, p.b, RegistrationOptions::coarse()).converged);
  EXPECT_TRUE(register_translation(p.a, p.b, RegistrationOptions::coarse(), {7.0, -3.0}).converged);
}

TEST(Registration, SubPixelAccuracyUnderIlluminationChangeAndOcclusion) {
  // Known sub-pixel shifts up to +-15 px, gain 0.6, offset +30, a 20 % occluding patch.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> shift(-15.0, 15.0);
  std::vector<double> errors;
  for (size_t photo = 0; photo < 3; ++photo) {
    for (int k = 0; k < 8; ++k) {
      const test::PhotoPair p = make_pair(photo, shift(rng), shift(rng));
      const RegistrationResult r = register_translation(p.a, p.b);
      errors.push_back(error_px(r, p));
      EXPECT_LT(errors.back(), 0.2) << "photo " << photo << " shift " << p.dx << ", " << p.dy
                                    << " got " << r.tx << ", " << r.ty;
      EXPECT_TRUE(r.converged);
    }
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2];
  std::printf("registration error over %zu pairs: median %.4f px, worst %.4f px\n", errors.size(),
              median, errors.back());
  EXPECT_LE(median, 0.05);
  EXPECT_LE(errors.back(), 0.2);
}

TEST(Registration, ConvergenceDomainFromZeroGuess) {
  // Fine registration from a zero guess recovers horizontal shifts of +-40 px (about 4 degrees
  // of heading at 60 degrees of field of view) under the same perturbations.
  for (size_t photo = 0; photo < 3; ++photo) {
    for (const double dx : {-44.3, -40.0, -31.7, -20.2, 20.2, 31.7, 40.0, 44.3}) {
      const test::PhotoPair p = make_pair(photo, dx, 1.3);
      const RegistrationResult r = register_translation(p.a, p.b, RegistrationOptions::fine());
      EXPECT_LT(error_px(r, p), 0.2)
          << "photo " << photo << " dx " << dx << " got " << r.tx << ", " << r.ty;
    }
  }
}

TEST(Registration, MiIsMaximalAtTheTrueShift) {
  for (size_t photo = 0; photo < 3; ++photo) {
    const test::PhotoPair p = make_pair(photo, 9.35, -4.6);
    const double at_truth = mutual_information_shifted(p.a, p.b, p.dx, p.dy);
    for (const double ex : {-1.0, -0.5, -0.25, 0.0, 0.25, 0.5, 1.0}) {
      for (const double ey : {-1.0, -0.5, -0.25, 0.0, 0.25, 0.5, 1.0}) {
        if (ex == 0.0 && ey == 0.0)
          continue;
        EXPECT_LT(mutual_information_shifted(p.a, p.b, p.dx + ex, p.dy + ey), at_truth)
            << "photo " << photo << " offset " << ex << ", " << ey;
      }
    }
    // The registration's M^I is within a hair of (or above) the MI at the true shift.
    const RegistrationResult r = register_translation(p.a, p.b);
    EXPECT_GT(r.mi, at_truth - 1e-3);
    EXPECT_LT(r.mi, self_mutual_information(p.b));
  }
}

TEST(Registration, PreparedReferenceAndWorkspaceGiveIdenticalResults) {
  const test::PhotoPair p = make_pair(1, -12.6, 5.2);
  const ReferenceImage ref(p.b);
  RegistrationWorkspace ws;
  const RegistrationResult a = register_translation(p.a, p.b);
  const RegistrationResult b = register_translation(p.a, ref, {}, {}, &ws);
  const RegistrationResult c = register_translation(p.a, ref, {}, {}, &ws);
  EXPECT_EQ(a.tx, b.tx);
  EXPECT_EQ(a.ty, b.ty);
  EXPECT_EQ(a.mi, b.mi);
  EXPECT_EQ(b.tx, c.tx);
  EXPECT_EQ(b.ty, c.ty);
  EXPECT_EQ(b.iterations, c.iterations);
}

TEST(Registration, CoarseModeRefinesFromAGoodGuess) {
  const test::PhotoPair p = make_pair(0, 23.4, -2.2);
  const RegistrationResult r =
      register_translation(p.a, p.b, RegistrationOptions::coarse(), Translation{22.0, -1.0});
  EXPECT_LT(error_px(r, p), 0.2);
  EXPECT_LE(r.iterations, 3 * RegistrationOptions::coarse().max_iterations);
}

TEST(Registration, LocalMaximumReportsALowerMi) {
  // Without the search and the pyramid, Newton from zero cannot reach a 44 px shift; what it
  // reports is a lower MI than the true alignment (what key-image selection relies on).
  const test::PhotoPair p = make_pair(0, 44.3, 0.0);
  RegistrationOptions o = RegistrationOptions::fine();
  o.levels = 1;
  o.search_x_px = o.search_y_px = 0.0;
  const RegistrationResult stuck = register_translation(p.a, p.b, o);
  const RegistrationResult good = register_translation(p.a, p.b);
  ASSERT_GT(error_px(stuck, p), 1.0);
  EXPECT_LT(stuck.mi, good.mi - 0.05);
}

TEST(Registration, RefinementEndingAtHalfResolutionReportsFullResolutionMi) {
  // finest_level = 1 stops the Newton steps at half resolution: the translation is that level's
  // maximum (within a few tenths of a full-resolution pixel), M̂I is the full-resolution MI there.
  for (size_t photo = 0; photo < 3; ++photo) {
    const test::PhotoPair p = make_pair(photo, -9.4, 3.7);
    const ReferenceImage ref(p.b);
    RegistrationOptions o = RegistrationOptions::fine();
    o.finest_level = 1;
    const RegistrationResult half = register_translation(p.a, ref, o);
    const RegistrationResult full = register_translation(p.a, ref, RegistrationOptions::fine());
    EXPECT_LT(error_px(half, p), 0.5) << "photo " << photo;
    EXPECT_DOUBLE_EQ(half.mi, ref.mi(p.a, half.tx, half.ty, 0)) << "photo " << photo;
    // Near the maximum MI is flat: the half-resolution answer loses little of it.
    EXPECT_LE(half.mi, full.mi + 1e-4) << "photo " << photo;
    EXPECT_GT(half.mi, full.mi - 0.01 * full.mi) << "photo " << photo;
  }
}

TEST(Registration, RejectsBadInput) {
  const test::PhotoPair p = make_pair(0, 0, 0);
  const cv::Mat small = p.a(cv::Rect(0, 0, 320, 240)).clone();
  EXPECT_THROW((void)register_translation(small, p.b), std::invalid_argument);
  RegistrationOptions o;
  o.levels = 0;
  EXPECT_THROW((void)register_translation(p.a, p.b, o), std::invalid_argument);
  const ReferenceImage ref(p.b, ReferenceOptions{8, 2});
  o = RegistrationOptions{};
  EXPECT_THROW((void)register_translation(p.a, ref, o), std::invalid_argument);  // 3 > 2 levels
  o.levels = 2;
  o.bins = 16;
  EXPECT_THROW((void)register_translation(p.a, ref, o), std::invalid_argument);
  o = RegistrationOptions{};
  o.finest_level = 3;  // levels 0..2
  EXPECT_THROW((void)register_translation(p.a, p.b, o), std::invalid_argument);
  o.finest_level = -1;
  EXPECT_THROW((void)register_translation(p.a, p.b, o), std::invalid_argument);
}

}  // namespace
}  // namespace minav::navigation
