// Tests of the Parzen mutual information and its analytic derivatives (navigation/mi).
#include "navigation/mi/mutual_information.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <random>
#include <thread>
#include <vector>

#include "navigation/mi/kernels.hpp"
#include "navigation/registration/registration.hpp"
#include "tests/navigation/photo_pairs.hpp"

namespace minav::navigation {
namespace {

using test::make_pair;

TEST(MutualInformation, SelfMiIsTheLargestAndNormalizedMiIsOne) {
  const test::PhotoPair p = make_pair(0, 5.3, -2.1);
  const cv::Mat& i = p.a;
  const double self = self_mutual_information(i);
  EXPECT_GT(self, 0.5);
  EXPECT_DOUBLE_EQ(normalized_mutual_information(i, i), 1.0);
  cv::Mat inverted = 255 - i;
  cv::Mat noise(i.size(), CV_8U);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  std::vector<cv::Mat> others = {p.b,
                                 inverted,
                                 noise,
                                 cv::Mat(i.size(), CV_8U, cv::Scalar(90)),
                                 make_pair(1, 0, 0).a,
                                 make_pair(2, 0, 0).a,
                                 test::make_pair(0, 1.0, 0.0, false).b};
  for (const cv::Mat& j : others) {
    const double mi = mutual_information(i, j);
    EXPECT_LE(mi, self * (1.0 + 1e-12));
    EXPECT_GE(mi, -1e-12);
    const double nmi = normalized_mutual_information(i, j);
    EXPECT_LE(nmi, 1.0 + 1e-12);
    EXPECT_GE(nmi, -1e-12);
  }
  // The mirrored intensity carries exactly the same information (symmetric kernel).
  EXPECT_NEAR(mutual_information(i, inverted), self, 1e-9);
}

TEST(MutualInformation, ConstantImageHasZeroInformation) {
  const cv::Mat c(48, 64, CV_8U, cv::Scalar(128));
  const cv::Mat j = make_pair(0, 0, 0).a(cv::Rect(0, 0, 64, 48)).clone();
  EXPECT_NEAR(self_mutual_information(c), 0.0, 1e-12);
  EXPECT_NEAR(mutual_information(j, c), 0.0, 1e-12);
  EXPECT_EQ(normalized_mutual_information(c, j), 0.0);
}

TEST(MutualInformation, EdgeLevelsKeepTheirFullKernelSupport) {
  // Half black, half white: each sample spreads 1/6, 4/6, 1/6 over three bins, including the
  // padding bins below level 0 and above level N_c - 1, so no probability mass is lost.
  cv::Mat img(10, 10, CV_8U, cv::Scalar(0));
  img(cv::Rect(0, 0, 5, 10)).setTo(255);
  const double p1 = 1.0 / 12.0;
  const double p4 = 4.0 / 12.0;
  const double expected = -(4.0 * p1 * std::log(p1) + 2.0 * p4 * std::log(p4));
  EXPECT_NEAR(entropy(img, 8), expected, 1e-6);
  EXPECT_NEAR(entropy(img, 16), expected, 1e-6);
}

TEST(MutualInformation, TablePathAndKernelPathAgree) {
  const test::PhotoPair p = make_pair(1, 3.0, 2.0);
  const ReferenceImage ref(p.b);
  EXPECT_NEAR(ref.mi(p.a), mutual_information(p.a, p.b), 1e-5);
  EXPECT_NEAR(ref.self_mi(), self_mutual_information(p.b), 1e-12);
  EXPECT_NEAR(mutual_information_shifted(p.a, p.b, 0.0, 0.0), mutual_information(p.a, p.b), 1e-5);
}

TEST(MutualInformation, RejectsBadInput) {
  const cv::Mat a(48, 64, CV_8U, cv::Scalar(1));
  const cv::Mat b(48, 65, CV_8U, cv::Scalar(1));
  const cv::Mat f(48, 64, CV_32F, cv::Scalar(1));
  EXPECT_THROW((void)mutual_information(a, b), std::invalid_argument);
  EXPECT_THROW((void)mutual_information(a, f), std::invalid_argument);
  EXPECT_THROW((void)mutual_information(a, a, 1), std::invalid_argument);
  EXPECT_THROW((void)mutual_information(a, a, 65), std::invalid_argument);
  EXPECT_THROW(ReferenceImage(cv::Mat()), std::invalid_argument);
  const ReferenceImage ref(a);
  EXPECT_THROW((void)ref.rotation_derivatives(a), std::invalid_argument);  // no intrinsics
  EXPECT_THROW((void)ref.mi(b), std::invalid_argument);
}

// ---- Derivatives against central finite differences of the MI itself ----------------------
// The analytic derivatives are exact for the local image model v(x + d) = v + g.d + d^T H d / 2
// with the reference's precomputed g and H. The finite differences below evaluate the MI
// (internal::mi_of_values, double precision, built from scratch) on reference values moved by
// that model, so they test the histogram derivatives and the chain rule of eq. (11-17).

struct Relative {
  static double err(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }
};

TEST(MutualInformationDerivatives, TranslationMatchesFiniteDifferences) {
  for (size_t photo = 0; photo < 3; ++photo) {
    // True shift (4.4, -1.6); evaluate at t = (3, -2) (integer: the current samples are pixels).
    const test::PhotoPair p = make_pair(photo, 4.4, -1.6);
    const ReferenceImage ref(p.b, ReferenceOptions{8, 2});
    for (int level = 0; level < 2; ++level) {
      const double tx = level == 0 ? 3.0 : 2.0;
      const double ty = level == 0 ? -2.0 : -1.0;
      const TranslationDerivatives an = ref.translation_derivatives(p.a, tx, ty, level);
      const ReferenceImage::Level& lv = ref.level(level);
      cv::Mat cur8 = p.a;
      cv::Mat cur;
      internal::scale_image(cur8, 8, cur);
      for (int l = 0; l < level; ++l)
        cv::pyrDown(cur, cur);
      const int w = lv.width, h = lv.height;
      // Current samples at s = x - t (integer t: pixels; the replicated border and the soft border
      // weights of the kernel outside the image).
      std::vector<double> cv_(static_cast<size_t>(w) * h, 0.0);
      std::vector<double> weight(cv_.size(), 0.0);
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const int sx = x - static_cast<int>(tx), sy = y - static_cast<int>(ty);
          const size_t i = static_cast<size_t>(y) * w + x;
          weight[i] = internal::border_weight(static_cast<float>(sx), w) *
                      internal::border_weight(static_cast<float>(sy), h);
          cv_[i] = cur.at<float>(std::clamp(sy, 0, h - 1), std::clamp(sx, 0, w - 1));
        }
      }
      const auto f = [&](double dx, double dy) {
        std::vector<double> rv(cv_.size());
        for (size_t i = 0; i < rv.size(); ++i) {
          rv[i] = lv.code[i] * (7.0 / 255.0) + lv.gx[i] * dx + lv.gy[i] * dy +
                  0.5 * (lv.gxx[i] * dx * dx + 2.0 * lv.gxy[i] * dx * dy + lv.gyy[i] * dy * dy);
        }
        return internal::mi_of_values(rv.data(), cv_.data(), weight.data(),
                                      static_cast<int>(rv.size()), 8);
      };
      const double e = 1e-2;
      const double f0 = f(0, 0);
      EXPECT_NEAR(f0, an.mi, 1e-5);
      const Eigen::Vector2d g((f(e, 0) - f(-e, 0)) / (2 * e), (f(0, e) - f(0, -e)) / (2 * e));
      Eigen::Matrix2d hs;
      hs(0, 0) = (f(e, 0) - 2 * f0 + f(-e, 0)) / (e * e);
      hs(1, 1) = (f(0, e) - 2 * f0 + f(0, -e)) / (e * e);
      hs(0, 1) = hs(1, 0) = (f(e, e) - f(e, -e) - f(-e, e) + f(-e, -e)) / (4 * e * e);
      const double gerr = (g - an.gradient).norm() / an.gradient.norm();
      const double herr = (hs - an.hessian).norm() / an.hessian.norm();
      std::printf("translation photo %zu level %d: gradient rel. error %.2e, Hessian %.2e\n", photo,
                  level, gerr, herr);
      EXPECT_LT(gerr, 0.01) << "photo " << photo << " level " << level << " fd " << g.transpose()
                            << " analytic " << an.gradient.transpose();
      EXPECT_LT(herr, 0.01) << "photo " << photo << " level " << level << "\nfd\n"
                            << hs << "\nanalytic\n"
                            << an.hessian;
      // At the true shift the exact Hessian is negative definite (a maximum), and so is the
      // precomputed Hessian at alignment.
      const double s = std::ldexp(1.0, -level);
      const TranslationDerivatives at = ref.translation_derivatives(p.a, 4.4 * s, -1.6 * s, level);
      EXPECT_LT(at.hessian(0, 0), 0.0) << "photo " << photo << " level " << level;
      EXPECT_GT(at.hessian.determinant(), 0.0) << "photo " << photo << " level " << level;
      EXPECT_LT(ref.self_translation_hessian(level)(0, 0), 0.0);
      EXPECT_GT(ref.self_translation_hessian(level).determinant(), 0.0);
    }
  }
}

TEST(MutualInformationDerivatives, RotationMatchesFiniteDifferences) {
  const CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 60.0);
  for (size_t photo = 0; photo < 3; ++photo) {
    const test::PhotoPair p = make_pair(photo, -3.2, 0.4);
    const ReferenceImage ref(p.b, k, ReferenceOptions{8, 3});
    for (int level = 0; level < 3; ++level) {
      const RotationDerivatives an = ref.rotation_derivatives(p.a, level);
      const ReferenceImage::Level& lv = ref.level(level);
      const CameraIntrinsics kl = k.scaled(std::ldexp(1.0, -level));
      cv::Mat cur;
      internal::scale_image(p.a, 8, cur);
      for (int l = 0; l < level; ++l)
        cv::pyrDown(cur, cur);
      const int w = lv.width, h = lv.height;
      std::vector<double> cv_(static_cast<size_t>(w) * h);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          cv_[static_cast<size_t>(y) * w + x] = cur.at<float>(y, x);
      // Key sampled at x + theta [(1 + x^2), xy] + theta^2 / 2 [2x(1 + x^2), y(1 + 2x^2)].
      const auto f = [&](double th) {
        std::vector<double> rv(cv_.size());
        for (int y = 0; y < h; ++y) {
          const double yn = (y - kl.cy) / kl.fy;
          for (int x = 0; x < w; ++x) {
            const double xn = (x - kl.cx) / kl.fx;
            const size_t i = static_cast<size_t>(y) * w + x;
            const double du = kl.fx * (th * (1 + xn * xn) + 0.5 * th * th * 2 * xn * (1 + xn * xn));
            const double dv = kl.fy * (th * xn * yn + 0.5 * th * th * yn * (1 + 2 * xn * xn));
            rv[i] = lv.code[i] * (7.0 / 255.0) + lv.gx[i] * du + lv.gy[i] * dv +
                    0.5 * (lv.gxx[i] * du * du + 2.0 * lv.gxy[i] * du * dv + lv.gyy[i] * dv * dv);
          }
        }
        return internal::mi_of_values(rv.data(), cv_.data(), nullptr, static_cast<int>(rv.size()),
                                      8);
      };
      const double e = 1e-2 / kl.fx;  // 0.01 px at the image centre
      const double f0 = f(0.0);
      const double g = (f(e) - f(-e)) / (2 * e);
      const double hs = (f(e) - 2 * f0 + f(-e)) / (e * e);
      EXPECT_NEAR(f0, an.mi, 1e-5);
      std::printf("rotation photo %zu level %d: gradient rel. error %.2e, Hessian %.2e\n", photo,
                  level, Relative::err(an.gradient, g), Relative::err(an.hessian, hs));
      EXPECT_LT(Relative::err(an.gradient, g), 0.01) << "photo " << photo << " level " << level;
      EXPECT_LT(Relative::err(an.hessian, hs), 0.01) << "photo " << photo << " level " << level;
    }
  }
}

TEST(MutualInformationDerivatives, TurningLeftMovesContentRight) {
  // When the current view is the key's content moved LEFT, the robot must turn left (omega > 0,
  // which moves content right) to realign: L > 0 and omega = -L / H > 0 with H < 0.
  const CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 60.0);
  for (size_t photo = 0; photo < 3; ++photo) {
    for (const double d : {-12.0, -6.0, -0.4, 0.4, 6.0, 12.0}) {
      // b = a moved by -d, so the current a is the key b's content moved by d.
      const test::PhotoPair p = make_pair(photo, -d, 0.0, false);
      const ReferenceImage ref(p.b, k);
      EXPECT_EQ(rotation_derivatives(p.a, p.b, k).mi, ref.rotation_derivatives(p.a, 0).mi);
      for (int level = 0; level < 3; ++level) {
        const RotationDerivatives r = ref.rotation_derivatives(p.a, level);
        EXPECT_LT(r.reference_hessian, 0.0);
        const double omega = -r.gradient / r.reference_hessian;
        EXPECT_EQ(omega > 0.0, d < 0.0) << "photo " << photo << " d " << d << " level " << level;
        // Within a pixel of the maximum the exact Hessian is negative too.
        if (std::abs(d) * std::ldexp(1.0, -level) < 0.5) {
          EXPECT_LT(r.hessian, 0.0) << "photo " << photo << " d " << d << " level " << level;
          EXPECT_EQ(-r.gradient / r.hessian > 0.0, d < 0.0);
        }
      }
    }
  }
}

}  // namespace
TEST(ReferenceImage, OmegaDerivativesStoredAtOneLevelGiveTheSameValues) {
  const CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 60.0);
  const test::PhotoPair p = make_pair(1, -3.2, 0.4);
  const ReferenceImage all(p.b, k, ReferenceOptions{8, 3});
  const ReferenceImage one(p.b, k, ReferenceOptions{8, 3, 2});
  const RotationDerivatives a = all.rotation_derivatives(p.a, 2);
  const RotationDerivatives b = one.rotation_derivatives(p.a, 2);
  EXPECT_EQ(a.mi, b.mi);
  EXPECT_EQ(a.gradient, b.gradient);
  EXPECT_EQ(a.hessian, b.hessian);
  EXPECT_EQ(a.reference_hessian, b.reference_hessian);
  EXPECT_TRUE(one.level(0).rot_j.empty());
  EXPECT_THROW((void)one.rotation_derivatives(p.a, 0), std::invalid_argument);
  // The translation side is untouched.
  EXPECT_EQ(all.mi(p.a, 1.5, -0.5, 1), one.mi(p.a, 1.5, -0.5, 1));
  const ReferenceImage none(p.b, k, ReferenceOptions{8, 3, ReferenceOptions::kNoLevel});
  EXPECT_THROW((void)none.rotation_derivatives(p.a, 2), std::invalid_argument);
  EXPECT_THROW(ReferenceImage(p.b, k, ReferenceOptions{8, 3, 9}), std::invalid_argument);
}

TEST(ReferenceImage, HessiansAtAlignmentComputedOnFirstUseFromAnyThread) {
  const CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 60.0);
  const test::PhotoPair p = make_pair(0, 2.0, 1.0);
  const ReferenceImage alone(p.b, k, ReferenceOptions{8, 3, 2});
  const ReferenceImage shared(p.b, k, ReferenceOptions{8, 3, 2});
  for (int level = 0; level < shared.stored_levels(); ++level) {
    // Two threads ask at once; both get the value a single caller gets.
    Eigen::Matrix2d first, second;
    double rotation_first = 0.0, rotation_second = 0.0;
    std::thread other([&] {
      first = shared.self_translation_hessian(level);
      rotation_first = shared.self_rotation_hessian(level);
    });
    second = shared.self_translation_hessian(level);
    rotation_second = shared.self_rotation_hessian(level);
    other.join();
    EXPECT_EQ(first, alone.self_translation_hessian(level)) << "level " << level;
    EXPECT_EQ(second, first) << "level " << level;
    EXPECT_EQ(rotation_first, alone.self_rotation_hessian(level)) << "level " << level;
    EXPECT_EQ(rotation_second, rotation_first) << "level " << level;
    // Negative definite in translation; in rotation only where the ω terms are stored.
    EXPECT_LT(first(0, 0), 0.0) << "level " << level;
    EXPECT_GT(first.determinant(), 0.0) << "level " << level;
    if (level == 2) {
      EXPECT_LT(rotation_first, 0.0);
    } else {
      EXPECT_EQ(rotation_first, 0.0) << "level " << level;
    }
  }
}

TEST(ReferenceImage, FullResolutionDerivativesBuiltOnFirstUseLikeTheOthers) {
  // Level 0's derivative arrays wait for the first call that needs them (MI values do not); when
  // made, from two threads at once, they hold the bits a reference that built them at once holds
  // (level 0 as the rotation level makes them with the others).
  const CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 60.0);
  const test::PhotoPair p = make_pair(0, 2.0, 1.0);
  for (const int bins : {4, 8, 16}) {
    const ReferenceImage deferred(p.b, k, ReferenceOptions{bins, 3, 2});
    const ReferenceImage at_once(p.b, k, ReferenceOptions{bins, 3, 0});
    EXPECT_TRUE(at_once.full_resolution_derivatives_ready());
    EXPECT_FALSE(deferred.full_resolution_derivatives_ready());
    EXPECT_TRUE(deferred.level_codes(0).gx.empty());
    EXPECT_EQ(deferred.mi(p.a, 1.25, -0.5), at_once.mi(p.a, 1.25, -0.5));
    EXPECT_FALSE(deferred.full_resolution_derivatives_ready());
    const ReferenceImage::Level* seen_by_other = nullptr;
    std::thread other([&] { seen_by_other = &deferred.level(0); });
    const ReferenceImage::Level& lv = deferred.level(0);
    other.join();
    EXPECT_EQ(seen_by_other, &lv);
    EXPECT_TRUE(deferred.full_resolution_derivatives_ready());
    const ReferenceImage::Level& ref = at_once.level(0);
    const auto same = [](std::span<const float> x, std::span<const float> y) {
      return x.size() == y.size() && std::equal(x.begin(), x.end(), y.begin());
    };
    EXPECT_TRUE(same(lv.gx, ref.gx)) << "bins " << bins;
    EXPECT_TRUE(same(lv.gy, ref.gy)) << "bins " << bins;
    EXPECT_TRUE(same(lv.gxx, ref.gxx)) << "bins " << bins;
    EXPECT_TRUE(same(lv.gxy, ref.gxy)) << "bins " << bins;
    EXPECT_TRUE(same(lv.gyy, ref.gyy)) << "bins " << bins;
    const TranslationDerivatives a = deferred.translation_derivatives(p.a, 0.5, 0.25);
    const TranslationDerivatives b = at_once.translation_derivatives(p.a, 0.5, 0.25);
    EXPECT_EQ(a.mi, b.mi);
    EXPECT_EQ(a.gradient, b.gradient);
    EXPECT_EQ(a.hessian, b.hessian);
  }
  // Every bin count keeps the codes of level 0 equal to the intensities, so every one defers.
  const cv::Mat small = p.b(cv::Rect(0, 0, 64, 48)).clone();
  for (int bins = 2; bins <= 64; ++bins) {
    const ReferenceImage r(small, ReferenceOptions{bins, 2, ReferenceOptions::kNoLevel});
    EXPECT_FALSE(r.full_resolution_derivatives_ready()) << "bins " << bins;
  }
}

TEST(ReferenceImage, TransientLevelIsMadeOnUseDroppedAndMadeAgainWithTheSameBits) {
  // A transient level's derivative arrays exist only between its first use and a release; made
  // (from two threads at once) or made again, they hold the bits of a reference that keeps them,
  // and registrations through it give the same results. Level 1 (the key images of the mapping)
  // and level 0 (the reduced key images of the repeat).
  const CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 60.0);
  const test::PhotoPair p = make_pair(0, 2.0, 1.0);
  ReferenceOptions options{8, 3, 2};
  const ReferenceImage kept(p.b, k, options);
  EXPECT_EQ(kept.transient_level(), ReferenceOptions::kNoLevel);
  const auto same_level = [](const ReferenceImage::Level& x, const ReferenceImage::Level& y) {
    const auto same = [](std::span<const float> a, std::span<const float> b) {
      return !a.empty() && a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
    };
    return same(x.gx, y.gx) && same(x.gy, y.gy) && same(x.gxx, y.gxx) && same(x.gxy, y.gxy) &&
           same(x.gyy, y.gyy);
  };
  for (const int level : {1, 0}) {
    options.transient_level = level;
    const ReferenceImage transient(p.b, k, options);
    EXPECT_EQ(transient.transient_level(), level);
    EXPECT_FALSE(transient.transient_derivatives_ready());
    EXPECT_FALSE(transient.full_resolution_derivatives_ready());
    EXPECT_TRUE(transient.level_codes(level).gx.empty());
    for (int round = 0; round < 2; ++round) {
      const ReferenceImage::Level* seen_by_other = nullptr;
      std::thread other([&] { seen_by_other = &transient.level(level); });
      const ReferenceImage::Level& lv = transient.level(level);
      other.join();
      EXPECT_EQ(seen_by_other, &lv);
      EXPECT_TRUE(transient.transient_derivatives_ready());
      EXPECT_EQ(transient.full_resolution_derivatives_ready(), level == 0);
      EXPECT_TRUE(same_level(lv, kept.level(level))) << "level " << level << " round " << round;
      const TranslationDerivatives a = transient.translation_derivatives(p.a, 0.5, 0.25, level);
      const TranslationDerivatives b = kept.translation_derivatives(p.a, 0.5, 0.25, level);
      EXPECT_EQ(a.mi, b.mi);
      EXPECT_EQ(a.gradient, b.gradient);
      EXPECT_EQ(a.hessian, b.hessian);
      transient.release_transient_derivatives();
      EXPECT_FALSE(transient.transient_derivatives_ready());
      EXPECT_FALSE(transient.full_resolution_derivatives_ready());
      EXPECT_TRUE(transient.level_codes(level).gx.empty());
    }
    // A registration ending at the transient level makes its arrays; the same result.
    RegistrationOptions fine = RegistrationOptions::fine();
    fine.finest_level = level;
    const RegistrationResult a = register_translation(p.a, transient, fine, {}, nullptr);
    const RegistrationResult b = register_translation(p.a, kept, fine, {}, nullptr);
    EXPECT_EQ(a.tx, b.tx) << "level " << level;
    EXPECT_EQ(a.ty, b.ty);
    EXPECT_EQ(a.mi, b.mi);
    EXPECT_TRUE(transient.transient_derivatives_ready());
  }
  // Not at the rotation level (that is no transient level), nor out of range.
  options.transient_level = 2;
  EXPECT_EQ(ReferenceImage(p.b, k, options).transient_level(), ReferenceOptions::kNoLevel);
  options.transient_level = -1;
  EXPECT_THROW(ReferenceImage(p.b, k, options), std::invalid_argument);
  options.transient_level = 8;
  EXPECT_THROW(ReferenceImage(p.b, k, options), std::invalid_argument);
}

}  // namespace minav::navigation
