#include "navigation/mi/mutual_information.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "navigation/mi/kernels.hpp"
#include "navigation/mi/parzen.hpp"
#include "navigation/mi/simd.hpp"

namespace minav::navigation {

namespace {

using internal::padded;

// Per-gray-level Parzen data: base bin and the 4 cubic B-spline weights of eq. (7) and (13).
struct BinTable {
  std::array<int, 256> base{};
  std::array<std::array<double, 4>, 256> w{};
  explicit BinTable(int bins) {
    // Double weights: their sum is 1 to rounding, so MI of independent images is 0 to ~1e-16.
    const double scale = static_cast<double>(bins - 1) / 255.0;
    for (int g = 0; g < 256; ++g) {
      const double v = g * scale;
      int b = std::clamp(static_cast<int>(std::floor(v)), 0, bins - 1);
      double f = v - b;
      double wf[4];
      internal::bspline_weights(f, wf);
      base[static_cast<size_t>(g)] = b;
      for (int k = 0; k < 4; ++k)
        w[static_cast<size_t>(g)][static_cast<size_t>(k)] = wf[k];
    }
  }
};

void check_pair(const cv::Mat& current, const cv::Mat& reference) {
  internal::check_gray8(current, "current image");
  internal::check_gray8(reference, "reference image");
  if (current.size() != reference.size()) {
    throw std::invalid_argument("images differ in size: current " + std::to_string(current.cols) +
                                "x" + std::to_string(current.rows) + ", reference " +
                                std::to_string(reference.cols) + "x" +
                                std::to_string(reference.rows));
  }
}

// Pixels per gray level. Four tables for consecutive pixels: neighbours often share a level, and
// increments of one counter wait on each other.
std::array<uint32_t, 256> gray_counts(const cv::Mat& image) {
  std::array<std::array<uint32_t, 256>, 4> part{};
  for (int y = 0; y < image.rows; ++y) {
    const uint8_t* c = image.ptr<uint8_t>(y);
    int x = 0;
    for (; x + 4 <= image.cols; x += 4) {
      ++part[0][c[x]];
      ++part[1][c[x + 1]];
      ++part[2][c[x + 2]];
      ++part[3][c[x + 3]];
    }
    for (; x < image.cols; ++x)
      ++part[0][c[x]];
  }
  std::array<uint32_t, 256> counts{};
  for (size_t g = 0; g < 256; ++g)
    counts[g] = part[0][g] + part[1][g] + part[2][g] + part[3][g];
  return counts;
}

// Joint histogram of two 8-bit images through the gray-level tables (16 products per pixel).
double joint_mi_8bit(const cv::Mat& current, const cv::Mat& reference, int bins) {
  const BinTable table(bins);
  const int n = padded(bins);
  std::vector<double> hist(static_cast<size_t>(n) * n, 0.0);
  // Pairs of gray levels first (65536 counters), then the Parzen spreading per pair: exact and
  // much cheaper than spreading every pixel.
  const auto spread = [&](size_t gr, size_t gc, uint32_t count) {
    const size_t a0 = static_cast<size_t>(table.base[gr]);
    const size_t b0 = static_cast<size_t>(table.base[gc]);
    for (size_t a = 0; a < 4; ++a) {
      const double wa = table.w[gr][a] * count;
      for (size_t b = 0; b < 4; ++b) {
        hist[(a0 + a) * static_cast<size_t>(n) + b0 + b] += wa * table.w[gc][b];
      }
    }
  };
  if (current.data == reference.data && current.step == reference.step) {
    // MI(I, I): only the diagonal pairs, spread in the same order as below (same operations).
    const std::array<uint32_t, 256> counts = gray_counts(current);
    for (size_t g = 0; g < 256; ++g) {
      if (counts[g] != 0)
        spread(g, g, counts[g]);
    }
  } else {
    std::vector<uint32_t> pairs(256 * 256, 0);
    for (int y = 0; y < current.rows; ++y) {
      const uint8_t* c = current.ptr<uint8_t>(y);
      const uint8_t* r = reference.ptr<uint8_t>(y);
      for (int x = 0; x < current.cols; ++x)
        ++pairs[static_cast<size_t>(r[x]) * 256 + c[x]];
    }
    for (size_t gr = 0; gr < 256; ++gr) {
      for (size_t gc = 0; gc < 256; ++gc) {
        const uint32_t count = pairs[gr * 256 + gc];
        if (count != 0)
          spread(gr, gc, count);
      }
    }
  }
  return internal::mi_from_joint(hist.data(), n, static_cast<double>(current.rows) * current.cols);
}

// `v`: the level's scaled intensities (width x height); level.code has that size.
void make_codes(ReferenceImage::Level& level, const float* v, int bins) {
  const float to_code = 255.0f / static_cast<float>(bins - 1);
  const size_t size = level.code.size();
  // Rounded to the nearest code (v >= 0, no libm call: the loop vectorizes).
  uint8_t* code = level.code.data();
  for (size_t i = 0; i < size; ++i) {
    float c = v[i] * to_code + 0.5f;
    c = c < 0.0f ? 0.0f : c;
    c = c > 255.0f ? 255.0f : c;
    code[i] = static_cast<uint8_t>(static_cast<int>(c));
  }
  std::array<bool, 256> present{};
  for (size_t i = 0; i < size; ++i)
    present[code[i]] = true;
  level.code_count = 0;
  for (int c = 0; c < 256; ++c) {
    if (present[static_cast<size_t>(c)]) {
      level.code_rank[static_cast<size_t>(c)] = static_cast<uint8_t>(level.code_count);
      level.code_list[static_cast<size_t>(level.code_count++)] = static_cast<uint8_t>(c);
    }
  }
}

// The five derivative arrays of a level, carved from `arena`.
void take_derivative_arrays(ReferenceImage::Level& level, internal::PixelArena& arena) {
  const std::size_t n = level.code.size();
  level.gx = arena.take<float>(n);
  level.gy = arena.take<float>(n);
  level.gxx = arena.take<float>(n);
  level.gxy = arena.take<float>(n);
  level.gyy = arena.take<float>(n);
}

// Whether the gray codes of an 8-bit image at level 0 are its intensities, so that the scaled
// values (and the derivatives) can be rebuilt from the codes alone; checked once per bin count.
bool codes_are_intensities(int bins) {
  static const std::array<bool, 65> exact = [] {
    std::array<bool, 65> out{};
    cv::Mat ramp(1, 256, CV_8UC1);
    for (int g = 0; g < 256; ++g)
      ramp.at<uint8_t>(0, g) = static_cast<uint8_t>(g);
    std::vector<uint8_t> codes(256);
    ReferenceImage::Level level;
    level.code = codes;
    for (int b = 2; b <= 64; ++b) {
      cv::Mat scaled;
      internal::scale_image(ramp, b, scaled);
      make_codes(level, scaled.ptr<float>(0), b);
      out[static_cast<size_t>(b)] = std::equal(codes.begin(), codes.end(), ramp.ptr<uint8_t>(0));
    }
    return out;
  }();
  return exact.at(static_cast<size_t>(bins));
}

// Central differences with the border replicated (clamped indices), into the level's arrays
// (every element is written).
void derivatives(ReferenceImage::Level& level, const float* v) {
  const int w = level.width;
  const int h = level.height;
  const auto at = [&](int x, int y) {
    x = std::clamp(x, 0, w - 1);
    y = std::clamp(y, 0, h - 1);
    return v[static_cast<size_t>(y) * w + x];
  };
  const auto clamped = [&](int x, int y) {
    const size_t i = static_cast<size_t>(y) * w + x;
    const float c = at(x, y);
    level.gx[i] = 0.5f * (at(x + 1, y) - at(x - 1, y));
    level.gy[i] = 0.5f * (at(x, y + 1) - at(x, y - 1));
    level.gxx[i] = at(x + 1, y) - 2.0f * c + at(x - 1, y);
    level.gyy[i] = at(x, y + 1) - 2.0f * c + at(x, y - 1);
    level.gxy[i] =
        0.25f * (at(x + 1, y + 1) - at(x - 1, y + 1) - at(x + 1, y - 1) + at(x - 1, y - 1));
  };
  for (int y = 0; y < h; ++y) {
    if (y == 0 || y == h - 1 || w < 3) {
      for (int x = 0; x < w; ++x)
        clamped(x, y);
      continue;
    }
    clamped(0, y);
    clamped(w - 1, y);
    // Interior: the same differences without clamping (vectorizable).
    const float* up = v + static_cast<size_t>(y - 1) * w;
    const float* row = up + w;
    const float* dn = row + w;
    const size_t o = static_cast<size_t>(y) * w;
    // The five arrays do not overlap (one arena, disjoint spans): restrict lets it vectorize.
    float* __restrict gx = level.gx.data() + o;
    float* __restrict gy = level.gy.data() + o;
    float* __restrict gxx = level.gxx.data() + o;
    float* __restrict gyy = level.gyy.data() + o;
    float* __restrict gxy = level.gxy.data() + o;
    // Four pixels at a time (the same element-wise operations as the scalar tail).
    int x = 1;
    for (; x + 4 <= w - 1; x += 4) {
      using internal::load4;
      using internal::store4;
      const internal::v4f left = load4(row + x - 1), centre = load4(row + x);
      const internal::v4f right = load4(row + x + 1), above = load4(up + x);
      const internal::v4f below = load4(dn + x);
      store4(gx + x, 0.5f * (right - left));
      store4(gy + x, 0.5f * (below - above));
      store4(gxx + x, right - 2.0f * centre + left);
      store4(gyy + x, below - 2.0f * centre + above);
      store4(gxy + x, 0.25f * (load4(dn + x + 1) - load4(dn + x - 1) - load4(up + x + 1) +
                               load4(up + x - 1)));
    }
    for (; x < w - 1; ++x) {
      gx[x] = 0.5f * (row[x + 1] - row[x - 1]);
      gy[x] = 0.5f * (dn[x] - up[x]);
      gxx[x] = row[x + 1] - 2.0f * row[x] + row[x - 1];
      gyy[x] = dn[x] - 2.0f * row[x] + up[x];
      gxy[x] = 0.25f * (dn[x + 1] - dn[x - 1] - up[x + 1] + up[x - 1]);
    }
  }
}

CameraIntrinsics level_intrinsics(const CameraIntrinsics& k, int level) {
  return k.scaled(std::ldexp(1.0, -level));
}

}  // namespace

double mutual_information(const cv::Mat& current, const cv::Mat& reference, int bins) {
  check_pair(current, reference);
  internal::check_bins(bins);
  return joint_mi_8bit(current, reference, bins);
}

double mutual_information_shifted(const cv::Mat& current, const cv::Mat& reference, double tx,
                                  double ty, int bins) {
  check_pair(current, reference);
  internal::check_bins(bins);
  // Only the scaled reference intensities are needed for a value.
  ReferenceImage::Level level;
  cv::Mat ref_scaled, cur_scaled;
  internal::scale_image(reference, bins, ref_scaled);
  internal::scale_image(current, bins, cur_scaled);
  level.width = reference.cols;
  level.height = reference.rows;
  std::vector<uint8_t> codes(reference.total());
  level.code = codes;
  make_codes(level, ref_scaled.ptr<float>(0), bins);
  internal::HistogramScratch scratch;
  internal::Evaluation e;
  internal::PaddedImage padded_cur;
  internal::pad_image(cur_scaled, padded_cur);
  internal::evaluate_translation(level, bins, padded_cur, tx, ty, internal::Order::kValue, 1,
                                 scratch, e);
  return e.mi;
}

double self_mutual_information(const cv::Mat& image, int bins) {
  return mutual_information(image, image, bins);
}

double entropy(const cv::Mat& image, int bins) {
  internal::check_gray8(image, "image");
  internal::check_bins(bins);
  const BinTable table(bins);
  std::vector<double> hist(static_cast<size_t>(padded(bins)), 0.0);
  const std::array<uint32_t, 256> counts = gray_counts(image);
  for (size_t g = 0; g < 256; ++g) {
    for (size_t k = 0; k < 4; ++k) {
      hist[static_cast<size_t>(table.base[g]) + k] += table.w[g][k] * counts[g];
    }
  }
  const double n = static_cast<double>(image.rows) * image.cols;
  double h = 0.0;
  for (const double c : hist) {
    const double p = c / n;
    if (p > 1e-12)
      h -= p * std::log(p);  // eq. (2)
  }
  return h;
}

double normalized_mutual_information(const cv::Mat& current, const cv::Mat& reference, int bins) {
  const double self = self_mutual_information(current, bins);
  if (self <= 0.0)
    return 0.0;
  return mutual_information(current, reference, bins) / self;
}

ReferenceImage::ReferenceImage(const cv::Mat& reference, const ReferenceOptions& options)
    : options_(options) {
  build(reference);
}

ReferenceImage::ReferenceImage(const cv::Mat& reference, const CameraIntrinsics& intrinsics,
                               const ReferenceOptions& options)
    : options_(options), intrinsics_(intrinsics), has_intrinsics_(true) {
  if (intrinsics.width != reference.cols || intrinsics.height != reference.rows) {
    throw std::invalid_argument("intrinsics: size " + std::to_string(intrinsics.width) + "x" +
                                std::to_string(intrinsics.height) + " differs from the image " +
                                std::to_string(reference.cols) + "x" +
                                std::to_string(reference.rows));
  }
  intrinsics.validate();
  build(reference);
}

void ReferenceImage::build(const cv::Mat& reference) {
  internal::check_gray8(reference, "reference image");
  internal::check_bins(options_.bins);
  if (options_.levels < 1 || options_.levels > 8) {
    throw std::invalid_argument("levels: expected a value in [1, 8], got " +
                                std::to_string(options_.levels));
  }
  if (options_.rotation_level < ReferenceOptions::kNoLevel || options_.rotation_level > 7) {
    throw std::invalid_argument(
        "rotation_level: expected -2 (none), -1 (all) or a level in [0, 7], got " +
        std::to_string(options_.rotation_level));
  }
  if (options_.transient_level != ReferenceOptions::kNoLevel &&
      (options_.transient_level < 0 || options_.transient_level > 7)) {
    throw std::invalid_argument("transient_level: expected -2 (none) or a level in [0, 7], got " +
                                std::to_string(options_.transient_level));
  }
  cv::Mat scaled;
  internal::scale_image(reference, options_.bins, scaled);
  // Extra coarse levels (down to about 96 px wide) serve the exhaustive translation search of the
  // registration; the Newton levels are the first options_.levels.
  const int stored = stored_levels_for(reference.cols, options_.levels);
  search_level_ = stored - 1;
  levels_.resize(static_cast<size_t>(stored));
  // One block for the arrays of every level: level l is ceil(w / 2^l) x ceil(h / 2^l).
  const auto rotation_at = [&](int l) {
    return has_intrinsics_ && (options_.rotation_level == ReferenceOptions::kAllLevels ||
                               options_.rotation_level == l);
  };
  // The transient level's arrays are rebuilt from level 0's codes.
  const int transient = options_.transient_level;
  const bool has_transient = transient >= 0 && transient < options_.levels && transient < stored &&
                             !rotation_at(transient) && codes_are_intensities(options_.bins);
  // Otherwise level 0's derivatives wait for their first use when they can be rebuilt from its
  // codes alone (the codes are the intensities) and the ω derivatives do not need them now.
  const bool defer =
      !(has_transient && transient == 0) && !rotation_at(0) && codes_are_intensities(options_.bins);
  std::size_t bytes = 0;
  for (int l = 0, w = reference.cols, h = reference.rows; l < stored;
       ++l, w = (w + 1) / 2, h = (h + 1) / 2) {
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    const int arrays =
        ((l == 0 && defer) || (has_transient && l == transient)) ? 0 : (rotation_at(l) ? 7 : 5);
    bytes += internal::PixelArena::bytes_for(n, 1) +
             arrays * internal::PixelArena::bytes_for(n, sizeof(float));
  }
  arena_ = internal::PixelArena(bytes);
  deferred_ = defer ? std::make_unique<DeferredDerivatives>() : nullptr;
  transient_ = has_transient ? std::make_unique<TransientDerivatives>() : nullptr;
  for (int l = 0; l < stored; ++l) {
    if (l > 0) {
      cv::Mat down;
      cv::pyrDown(scaled, down);
      scaled = down;
    }
    Level& level = levels_[static_cast<size_t>(l)];
    level.width = scaled.cols;
    level.height = scaled.rows;
    const std::size_t n = scaled.total();
    level.code = arena_.take<uint8_t>(n);
    const float* v = scaled.ptr<float>(0);
    make_codes(level, v, options_.bins);
    if ((l == 0 && defer) || (has_transient && l == transient))
      continue;  // no rotation arrays there either (rotation_at() is false)
    take_derivative_arrays(level, arena_);
    derivatives(level, v);
    if (rotation_at(l)) {
      const CameraIntrinsics k = level_intrinsics(intrinsics_, l);
      level.xn.resize(static_cast<size_t>(level.width));
      level.yn.resize(static_cast<size_t>(level.height));
      for (int x = 0; x < level.width; ++x) {
        level.xn[static_cast<size_t>(x)] = static_cast<float>((x - k.cx) / k.fx);
      }
      for (int y = 0; y < level.height; ++y) {
        level.yn[static_cast<size_t>(y)] = static_cast<float>((y - k.cy) / k.fy);
      }
      // The key is sampled at w_{-theta}(x) = x - theta L + theta^2 / 2 H (eq. 22-23 with
      // L = [-(1 + x^2), -xy], H = [2x(1 + x^2), y(1 + 2x^2)]), here in pixels of this level.
      level.rot_j = arena_.take<float>(n);
      level.rot_s = arena_.take<float>(n);
      for (int y = 0; y < level.height; ++y) {
        const double yn = level.yn[static_cast<size_t>(y)];
        const size_t o = static_cast<size_t>(y) * static_cast<size_t>(level.width);
        // Disjoint spans of one arena: restrict lets the row vectorize.
        float* __restrict rot_j = level.rot_j.data() + o;
        float* __restrict rot_s = level.rot_s.data() + o;
        const float* __restrict gxr = level.gx.data() + o;
        const float* __restrict gyr = level.gy.data() + o;
        const float* __restrict gxxr = level.gxx.data() + o;
        const float* __restrict gxyr = level.gxy.data() + o;
        const float* __restrict gyyr = level.gyy.data() + o;
        for (int x = 0; x < level.width; ++x) {
          const double xn = level.xn[static_cast<size_t>(x)];
          const double dx = k.fx * (1.0 + xn * xn);
          const double dy = k.fy * (xn * yn);
          const double hx = k.fx * (2.0 * xn * (1.0 + xn * xn));
          const double hy = k.fy * (yn * (1.0 + 2.0 * xn * xn));
          const double gx = gxr[x], gy = gyr[x];
          rot_j[x] = static_cast<float>(gx * dx + gy * dy);  // eq. (16)
          rot_s[x] = static_cast<float>(dx * dx * gxxr[x] + 2.0 * dx * dy * gxyr[x] +
                                        dy * dy * gyyr[x] + gx * hx + gy * hy);  // (17)
        }
      }
    }
  }
  alignment_ = std::make_unique<AlignmentHessians[]>(static_cast<size_t>(stored));
  self_mi_ = joint_mi_8bit(reference, reference, options_.bins);
}

const ReferenceImage::Level& ReferenceImage::level(int l) const {
  const Level& lv = levels_.at(static_cast<size_t>(l));
  if (transient_ && l == options_.transient_level) {
    const std::lock_guard lock(transient_->mutex);
    if (!transient_->ready)
      make_transient_derivatives();
  }
  if (l == 0 && deferred_) {
    std::call_once(deferred_->once, [&] {
      deferred_->arena = rebuild_derivatives(0);
      deferred_->ready.store(true, std::memory_order_release);
    });
  }
  return lv;
}

internal::PixelArena ReferenceImage::rebuild_derivatives(int l) const {
  // Level 0's codes are its 8-bit intensities (codes_are_intensities): scaled (and reduced)
  // again they are the very values build() made the level from.
  const Level& l0 = levels_.front();
  const cv::Mat codes(l0.height, l0.width, CV_8UC1, const_cast<uint8_t*>(l0.code.data()));
  cv::Mat scaled;
  internal::scale_image(codes, options_.bins, scaled);
  for (int k = 0; k < l; ++k) {
    cv::Mat down;
    cv::pyrDown(scaled, down);
    scaled = down;
  }
  Level& target = const_cast<Level&>(levels_[static_cast<size_t>(l)]);  // only its arrays
  internal::PixelArena arena(5 *
                             internal::PixelArena::bytes_for(target.code.size(), sizeof(float)));
  take_derivative_arrays(target, arena);
  derivatives(target, scaled.ptr<float>(0));
  return arena;
}

void ReferenceImage::make_transient_derivatives() const {
  transient_->arena = rebuild_derivatives(options_.transient_level);
  transient_->ready = true;
}

bool ReferenceImage::transient_derivatives_ready() const {
  if (!transient_)
    return false;
  const std::lock_guard lock(transient_->mutex);
  return transient_->ready;
}

void ReferenceImage::release_transient_derivatives() const {
  if (!transient_)
    return;
  const std::lock_guard lock(transient_->mutex);
  if (!transient_->ready)
    return;
  Level& target = const_cast<Level&>(levels_[static_cast<size_t>(options_.transient_level)]);
  target.gx = target.gy = target.gxx = target.gxy = target.gyy = {};
  transient_->arena = internal::PixelArena();
  transient_->ready = false;
}

bool ReferenceImage::full_resolution_derivatives_ready() const {
  if (transient_ && options_.transient_level == 0)
    return transient_derivatives_ready();
  return !deferred_ || deferred_->ready.load(std::memory_order_acquire);
}

const ReferenceImage::AlignmentHessians& ReferenceImage::alignment(int l) const {
  const Level& lv = level(l);
  AlignmentHessians& a = alignment_[static_cast<size_t>(l)];
  // d2 MI(ref, ref(x + delta)) / d delta2 at 0 (negative definite, the fallback of the Newton
  // steps where the exact Hessian is not, far from the maximum) and the same w.r.t. theta.
  std::call_once(a.once, [&] {
    double th[4];
    internal::alignment_hessians(lv, options_.bins, th, has_intrinsics_ ? &a.rotation : nullptr);
    a.translation << th[0], th[1], th[2], th[3];
  });
  return a;
}

const Eigen::Matrix2d& ReferenceImage::self_translation_hessian(int l) const {
  return alignment(l).translation;
}

double ReferenceImage::self_rotation_hessian(int l) const {
  return alignment(l).rotation;
}

int ReferenceImage::stored_levels_for(int width, int levels) {
  int stored = levels;
  for (int w = (width + (1 << (levels - 1)) - 1) >> (levels - 1); w > 96 && stored < 8;
       w = (w + 1) / 2) {
    ++stored;
  }
  return stored;
}

int ReferenceImage::width() const {
  return levels_.front().width;
}
int ReferenceImage::height() const {
  return levels_.front().height;
}

RotationDerivatives rotation_derivatives(const cv::Mat& current, const cv::Mat& key,
                                         const CameraIntrinsics& intrinsics, int bins) {
  check_pair(current, key);
  const ReferenceImage prepared(key, intrinsics, ReferenceOptions{bins, 1});
  return prepared.rotation_derivatives(current, 0);
}

}  // namespace minav::navigation
