#include "navigation/memory/mi_comparator.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "navigation/mi/zoom_warp.hpp"

namespace minav::navigation {

RegistrationOptions MiComparatorOptions::tracking() {
  RegistrationOptions o = RegistrationOptions::fine();
  o.search_x_px = 24.0;
  o.search_y_px = 8.0;
  o.tolerance_px = 0.05;
  return o;
}

RegistrationOptions MiComparatorOptions::coarse_searching() {
  RegistrationOptions o = RegistrationOptions::coarse();
  o.search_x_px = 12.0;
  o.search_y_px = 4.0;
  return o;
}

void MiComparatorOptions::validate() const {
  if (bins < 2 || bins > 64) {
    throw InputError("mi.bins: expected a value in [2, 64], got " + std::to_string(bins));
  }
  if (levels < 1 || levels > 8) {
    throw InputError("mi.levels: expected a value in [1, 8], got " + std::to_string(levels));
  }
  if (coarse_min_width_px < 16) {
    throw InputError("mi.coarse_min_width_px: expected at least 16, got " +
                     std::to_string(coarse_min_width_px));
  }
  if (!(zoom_step > 1.0 && zoom_step <= 1.2)) {
    throw InputError("mi.zoom_step: expected a value in (1, 1.2], got " +
                     std::to_string(zoom_step));
  }
  if (zoom_neighbours != 1 && zoom_neighbours != 2) {
    throw InputError("mi.zoom_neighbours: expected 1 or 2, got " + std::to_string(zoom_neighbours));
  }
  if (track_min_width_px < 16) {
    throw InputError("mi.track_min_width_px: expected at least 16, got " +
                     std::to_string(track_min_width_px));
  }
  if (fine_min_width_px < 16) {
    throw InputError("mi.fine_min_width_px: expected at least 16, got " +
                     std::to_string(fine_min_width_px));
  }
  if (omega_level < kCoarsestLevel || omega_level > 8) {
    throw InputError("mi.omega_level: expected -1 (coarsest) or a value in [0, 8], got " +
                     std::to_string(omega_level));
  }
  if (worker_spin.count() < 0) {
    throw InputError("mi.worker_spin: expected a duration >= 0 us, got " +
                     std::to_string(worker_spin.count()));
  }
  try {
    fine.validate();
    coarse.validate();
    track.validate();
    coarse_first.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("mi registration options: ") + e.what());
  }
}

MiComparator::MiComparator(const CameraIntrinsics& camera, const MiComparatorOptions& options)
    : camera_(camera), options_(options) {
  camera_.validate();
  options_.validate();
  // The registrations use the prepared references: same bins, no more levels.
  for (RegistrationOptions* o :
       {&options_.fine, &options_.coarse, &options_.track, &options_.coarse_first}) {
    o->bins = options_.bins;
    o->levels = options_.levels;
    o->finest_level = std::min(o->finest_level, o->levels - 1);
  }
  const auto raise_finest = [&](RegistrationOptions& o, int min_width_px) {
    while (o.finest_level < o.levels - 1 && (camera_.width >> (o.finest_level + 1)) >= min_width_px)
      ++o.finest_level;
  };
  raise_finest(options_.track, options_.track_min_width_px);
  fine_full_ = options_.fine;
  raise_finest(fine_full_, options_.fine_min_width_px);
  // A neighbouring zoom starts at the maximum found at the current zoom, under a pixel of the
  // reduced image from its own (a zoom_step of 1.02 moves content by 1.6 px at the edge of a
  // 160 px image, the maximum by less): the coarser levels would only repeat that start.
  zoom_neighbour_ = options_.coarse;
  zoom_neighbour_.levels = 1;
  zoom_neighbour_.finest_level = 0;
  while ((camera_.width >> (coarse_level_ + 1)) >= options_.coarse_min_width_px)
    ++coarse_level_;
  const int coarsest = ReferenceImage::stored_levels_for(camera_.width, options_.levels) - 1;
  if (options_.omega_level == MiComparatorOptions::kCoarsestLevel) {
    omega_level_ = 0;
    while (omega_level_ < coarsest &&
           (camera_.width >> (omega_level_ + 1)) >= MiComparatorOptions::kOmegaMinWidthPx) {
      ++omega_level_;
    }
  } else {
    omega_level_ = std::min(options_.omega_level, coarsest);
  }
  coarse_camera_ = camera_.scaled(std::ldexp(1.0, -coarse_level_));
  const int finest = std::min(options_.track.finest_level, fine_full_.finest_level);
  transient_level_ = finest > 0 && finest != omega_level_ ? finest : ReferenceOptions::kNoLevel;
}

namespace {

cv::Mat reduce(const cv::Mat& image, int level) {
  cv::Mat out = image;
  for (int l = 0; l < level; ++l) {
    cv::Mat down;
    cv::pyrDown(out, down);
    out = down;
  }
  return out;
}

}  // namespace

void MiComparator::check_image(const cv::Mat& image, const char* what) const {
  if (image.empty() || image.type() != CV_8UC1 || image.cols != camera_.width ||
      image.rows != camera_.height) {
    throw InputError(std::string(what) + ": expected an 8-bit gray image of " +
                     std::to_string(camera_.width) + " x " + std::to_string(camera_.height));
  }
}

std::shared_ptr<const PreparedKeyImage> MiComparator::prepare(const cv::Mat& image) const {
  check_image(image, "key image");
  // Only the ω level keeps the per-pixel ω derivatives: a third of the memory of a key image.
  // The finest level of the fine and tracking registrations, when above full resolution, keeps
  // its derivative arrays only while they are in use (add_reference(), compare_all()): 60 % of
  // the memory of a 640 x 480 key image, and fresh memory is CPU time.
  ReferenceOptions reference_options{options_.bins, options_.levels, omega_level_};
  reference_options.transient_level = transient_level_;
  std::optional<ReferenceImage> reduced;
  if (coarse_level_ > 0) {
    const cv::Mat small = reduce(image, coarse_level_);
    CameraIntrinsics k = coarse_camera_;
    k.width = small.cols;  // pyrDown rounds up
    k.height = small.rows;
    // The coarse registrations of the repeat end on the reduced images' level 0: its arrays
    // exist only while the key image is ahead of the robot (release_behind()).
    ReferenceOptions reduced_options{options_.bins, options_.levels, ReferenceOptions::kNoLevel};
    reduced_options.transient_level = 0;
    reduced.emplace(small, k, reduced_options);
  }
  // The pixel copy lives as long as the key image: on huge pages, like its arrays.
  cv::Mat copy;
  copy.allocator = internal::huge_page_mat_allocator();
  image.copyTo(copy);
  return std::make_shared<const PreparedKeyImage>(PreparedKeyImage{
      std::move(copy), ReferenceImage(image, camera_, reference_options), std::move(reduced),
      camera_, options_.bins, options_.levels, coarse_level_, omega_level_});
}

void MiComparator::add_reference(const cv::Mat& image) {
  add_reference(prepare(image));
}

void MiComparator::add_reference(std::shared_ptr<const PreparedKeyImage> key) {
  if (!key)
    throw std::invalid_argument("MiComparator: no prepared key image");
  if (!accepts(*key)) {
    throw std::invalid_argument(
        "MiComparator: the key image was prepared for another camera, bins, levels, coarse "
        "level or ω level");
  }
  keys_.push_back(Key{std::move(key), std::nullopt, std::nullopt, -1, 1.0, std::nullopt, -1});
  // The mapping registers frames to its newest key image only: the one before is done with.
  if (keys_.size() >= 2)
    keys_[keys_.size() - 2].prepared->reference.release_transient_derivatives();
}

bool MiComparator::accepts(const PreparedKeyImage& key) const {
  return key.camera == camera_ && key.bins == options_.bins && key.levels == options_.levels &&
         key.coarse_level == coarse_level_ && key.rotation_level == omega_level_;
}

void MiComparator::set_current(const cv::Mat& image) {
  check_image(image, "current image");
  image.copyTo(current_);
  ++frame_;
  // Both on first need: fine comparisons (mapping) never need the reduced images, and coarse
  // ones on reduced images never need the full-resolution MI(I, I).
  self_mi_ready_ = false;
  reduced_ready_ = false;
}

void MiComparator::ensure_current(RegistrationMode mode) {
  if (mode == RegistrationMode::kCoarse)
    ensure_reduced();
  // Coarse comparisons normalize by the reduced image's MI(I, I) when they run on it.
  if (!self_mi_ready_ && !(mode == RegistrationMode::kCoarse && coarse_level_ > 0)) {
    current_self_mi_ = self_mutual_information(current_, options_.bins);
    self_mi_ready_ = true;
  }
}

void MiComparator::ensure_reduced() {
  if (reduced_ready_)
    return;
  // The same reduction as the references' pyramid (cv::pyrDown), so the sizes agree; the ω level
  // continues the coarse level's reduction when it is below it.
  if (coarse_level_ > 0) {
    current_coarse_ = reduce(current_, coarse_level_);
    current_coarse_self_mi_ = self_mutual_information(current_coarse_, options_.bins);
  }
  current_omega_level_ = coarse_level_ > 0 && omega_level_ >= coarse_level_
                             ? reduce(current_coarse_, omega_level_ - coarse_level_)
                             : reduce(current_, omega_level_);
  reduced_ready_ = true;
}

double MiComparator::current_information() {
  ensure_current(RegistrationMode::kCoarse);
  return coarse_level_ > 0 ? current_coarse_self_mi_ : current_self_mi_;
}

bool MiComparator::recent(const Key& key) const {
  return key.last && key.registered_frame >= frame_ - kRecentFrames;
}

bool MiComparator::reads_predecessor(std::size_t k, RegistrationMode mode) const {
  return mode == RegistrationMode::kCoarse && k > 0 && !recent(keys_[k]);
}

Translation MiComparator::initial_guess(std::size_t k, RegistrationMode mode, Lane& lane) {
  Key& key = keys_[k];
  // A registration of one of the last frames is the best start; an older one (e.g. from the
  // initial localization, far back on the path) is not trusted over the neighbour's.
  if (recent(key))
    return *key.last;
  // The fine mode searches widely around its start: zero is the safe one.
  if (mode == RegistrationMode::kFine)
    return Translation{};
  if (k == 0 || !recent(keys_[k - 1]))
    return key.last.value_or(Translation{});
  // key_{k-1} = current moved by t_{k-1}; key_{k-1} = key_k moved by r_k; so key_k = current
  // moved by t_{k-1} - r_k (translations compose by addition).
  ensure_relative(k, lane);
  const Translation& previous = *keys_[k - 1].last;
  return Translation{previous.tx - key.relative->tx, previous.ty - key.relative->ty};
}

void MiComparator::ensure_relative(std::size_t k, Lane& lane) {
  Key& key = keys_.at(k);
  if (k == 0 || key.relative)
    return;
  // Only a starting point: the reduced images are precise enough and 16 times cheaper.
  if (coarse_level_ > 0) {
    const double scale = std::ldexp(1.0, coarse_level_);
    const RegistrationResult r = register_translation(
        reduce(key.prepared->image, coarse_level_), *keys_[k - 1].prepared->reduced, options_.fine,
        Translation{}, &lane.workspace);
    key.relative = Translation{r.tx * scale, r.ty * scale};
  } else {
    const RegistrationResult r =
        register_translation(key.prepared->image, keys_[k - 1].prepared->reference, fine_full_,
                             Translation{}, &lane.workspace);
    key.relative = Translation{r.tx, r.ty};
  }
}

Comparison MiComparator::compare(std::size_t reference, RegistrationMode mode) {
  if (current_.empty())
    throw std::logic_error("MiComparator: compare before set_current");
  (void)keys_.at(reference);
  ensure_current(mode);
  return compare_on(reference, mode, lanes_[0]);
}

Comparison MiComparator::compare_on(std::size_t reference, RegistrationMode mode, Lane& lane) {
  Key& key = keys_[reference];
  const bool warm = recent(key);
  const RegistrationOptions& opts = mode == RegistrationMode::kCoarse
                                        ? (warm ? options_.coarse : options_.coarse_first)
                                    : warm ? options_.track
                                           : fine_full_;
  const Translation guess = initial_guess(reference, mode, lane);
  RegistrationResult r;
  double self_mi = current_self_mi_;
  if (mode == RegistrationMode::kCoarse && coarse_level_ > 0) {
    // On the reduced images; translations in full-resolution pixels outside.
    const double scale = std::ldexp(1.0, coarse_level_);
    r = register_translation(current_coarse_, *key.prepared->reduced, opts,
                             Translation{guess.tx / scale, guess.ty / scale}, &lane.workspace);
    r.tx *= scale;
    r.ty *= scale;
    self_mi = current_coarse_self_mi_;
  } else {
    r = register_translation(current_, key.prepared->reference, opts, guess, &lane.workspace);
  }
  key.last = Translation{r.tx, r.ty};
  key.registered_frame = frame_;
  return to_comparison(r, self_mi, mode);
}

Comparison MiComparator::to_comparison(const RegistrationResult& r, double self_mi,
                                       RegistrationMode mode) const {
  const double overlap = mode == RegistrationMode::kCoarse
                             ? 1.0
                             : std::max(0.0, 1.0 - std::abs(r.tx) / camera_.width) *
                                   std::max(0.0, 1.0 - std::abs(r.ty) / camera_.height);
  Comparison c;
  c.mi = r.mi * overlap;
  c.nmi = self_mi > 0.0 ? c.mi / self_mi : 0.0;
  c.tx_px = r.tx;
  c.ty_px = r.ty;
  c.converged = r.converged;
  return c;
}

Comparison MiComparator::compare_references(std::size_t a, std::size_t b) {
  const Key& from = keys_.at(a);
  const RegistrationResult r =
      register_translation(from.prepared->image, keys_.at(b).prepared->reference, fine_full_,
                           Translation{}, &lanes_[0].workspace);
  return to_comparison(r, self_mutual_information(from.prepared->image, options_.bins),
                       RegistrationMode::kFine);
}

void MiComparator::set_reference_headings(const std::vector<double>& heading_rad) {
  if (heading_rad.size() != keys_.size()) {
    throw std::invalid_argument("MiComparator: " + std::to_string(heading_rad.size()) +
                                " headings for " + std::to_string(keys_.size()) + " references");
  }
  // Key k seen from key k - 1's place: the camera turned by their heading difference, and a
  // camera turned left sees its content moved right.
  for (std::size_t k = 1; k < keys_.size(); ++k)
    keys_[k].relative =
        Translation{-camera_.fx * std::tan(heading_rad[k] - heading_rad[k - 1]), 0.0};
}

void MiComparator::expect_step(std::size_t k, double step_rad) {
  Key& key = keys_.at(k);
  // A camera turned left by the step sees the key: the key is the current content moved right.
  key.last = Translation{camera_.fx * std::tan(step_rad), key.last ? key.last->ty : 0.0};
  key.registered_frame = frame_;
}

double MiComparator::reference_information(std::size_t k) {
  return self_mutual_information(keys_.at(k).prepared->image, options_.bins);
}

OmegaDerivatives MiComparator::omega_derivatives(std::size_t reference) {
  if (current_.empty())
    throw std::logic_error("MiComparator: derivatives before set_current");
  (void)keys_.at(reference);
  ensure_current(RegistrationMode::kCoarse);
  return omega_on(reference, lanes_[0]);
}

OmegaDerivatives MiComparator::omega_on(std::size_t reference, Lane& lane) {
  Key& key = keys_[reference];
  const cv::Mat* current = &current_omega_level_;
  double offset_rad = 0.0;
  if (options_.omega_at_registration) {
    if (key.registered_frame != frame_)
      (void)compare_on(reference, RegistrationMode::kCoarse, lane);
    // Turning left moves content right: a key image whose content sits at +tx from the current
    // content is reached by turning left by atan(tx / fx).
    double zoom = 1.0;
    Translation t = *key.last;
    if (options_.zoom_compensation) {
      t = track_zoom(key, lane);  // once per frame
      zoom = key.zoom;
    }
    const double scale = std::ldexp(1.0, -omega_level_);
    const CameraIntrinsics level_camera = camera_.scaled(scale);
    internal::warp_axis_aligned(
        current_omega_level_, lane.shifted,
        internal::zoom_shift(zoom, level_camera.cx, level_camera.cy, t.tx * scale, t.ty * scale));
    current = &lane.shifted;
    offset_rad = std::atan(t.tx / camera_.fx);
  }
  const RotationDerivatives d =
      key.prepared->reference.rotation_derivatives(*current, omega_level_);
  // The exact Hessian is negative only within about a pixel of the MI maximum and turns positive
  // on its flanks, and between key images (forward motion) the images never align that well. As
  // classical IBVS uses the interaction matrix at the desired pose, the control law divides by
  // the Hessian at alignment, computed on the key image: always negative, it turns eq. (25) into
  // a Gauss-Newton step whose direction is the gradient's.
  return OmegaDerivatives{d.mi, d.gradient, d.reference_hessian, offset_rad};
}

template <class First, class Second>
void MiComparator::run_pair(bool parallel, First&& first, Second&& second) {
  if (!parallel) {
    first();
    second();
    return;
  }
  if (!worker_)
    worker_ = std::make_unique<internal::TaskThread>(options_.worker_spin);
  worker_->start(std::forward<First>(first));
  // The worker's task uses lane 1 and its key: wait for it even when this side throws.
  try {
    second();
  } catch (...) {
    try {
      worker_->wait();
    } catch (...) {  // the first failure is the one reported
    }
    throw;
  }
  worker_->wait();
}

void MiComparator::release_behind(std::size_t first_in_use) {
  for (; released_below_ < first_in_use && released_below_ < keys_.size(); ++released_below_) {
    if (const auto& reduced = keys_[released_below_].prepared->reduced)
      reduced->release_transient_derivatives();
  }
}

std::pair<Comparison, std::optional<Comparison>> MiComparator::compare_pair(
    std::size_t a, std::optional<std::size_t> b, RegistrationMode mode) {
  if (current_.empty())
    throw std::logic_error("MiComparator: compare before set_current");
  (void)keys_.at(a);
  ensure_current(mode);
  // No task runs on the worker between the pairs.
  if (mode == RegistrationMode::kCoarse)
    release_behind(b ? std::min(a, *b) : a);
  if (!b)
    return {compare_on(a, mode, lanes_[0]), std::nullopt};
  (void)keys_.at(*b);
  // Independent unless one starts from the other's registration of this frame, or both are one.
  const bool parallel = options_.parallel_pairs && a != *b &&
                        !(*b == a + 1 && reads_predecessor(*b, mode)) &&
                        !(a == *b + 1 && reads_predecessor(a, mode));
  Comparison first;
  Comparison second;
  run_pair(
      parallel, [&] { first = compare_on(a, mode, lanes_[1]); },
      [&] { second = compare_on(*b, mode, lanes_[0]); });
  return {first, second};
}

std::pair<OmegaDerivatives, std::optional<OmegaDerivatives>> MiComparator::omega_derivatives_pair(
    std::size_t a, std::optional<std::size_t> b) {
  if (current_.empty())
    throw std::logic_error("MiComparator: derivatives before set_current");
  (void)keys_.at(a);
  ensure_current(RegistrationMode::kCoarse);
  if (!b)
    return {omega_on(a, lanes_[0]), std::nullopt};
  (void)keys_.at(*b);
  // A key not registered on this frame is registered first (compare_on), maybe from its
  // predecessor's registration of this frame: that one must be done first unless it already is
  // (after a switch the new I_N was registered for switching; only the new I_NN was not). The
  // ω side of a key registered on this frame writes only its zoom estimate.
  const auto waits_for = [&](std::size_t k, std::size_t predecessor) {
    return options_.omega_at_registration && keys_[k].registered_frame != frame_ &&
           reads_predecessor(k, RegistrationMode::kCoarse) &&
           keys_[predecessor].registered_frame != frame_;
  };
  const bool parallel = options_.parallel_pairs && a != *b && !(*b == a + 1 && waits_for(*b, a)) &&
                        !(a == *b + 1 && waits_for(a, *b));
  OmegaDerivatives first;
  OmegaDerivatives second;
  // The key after I_NN becomes I_NN at the next switch, and its first registration then starts
  // from its registration to this I_NN: the worker, whose side (I_N) is the shorter one, does
  // that ahead (once per key image). On a switch frame this side would otherwise wait for the
  // new I_NN's zoom scan.
  const std::size_t after = std::max(a, *b) + 1;
  const bool ahead = parallel && options_.omega_at_registration && after < keys_.size() &&
                     after == std::min(a, *b) + 2;
  run_pair(
      parallel,
      [&] {
        first = omega_on(a, lanes_[1]);
        if (ahead)
          ensure_relative(after, lanes_[1]);
      },
      [&] { second = omega_on(*b, lanes_[0]); });
  return {first, second};
}

std::vector<Comparison> MiComparator::compare_all(RegistrationMode mode) {
  if (current_.empty())
    throw std::logic_error("MiComparator: compare before set_current");
  ensure_current(mode);
  std::vector<Comparison> out(keys_.size());
  // Fine: each start is the key image's own (initial_guess), so the odd key images go to the
  // worker and the even ones stay here. Coarse starts may chain: in order, here.
  // In fine mode each key image's transient arrays are dropped after its registration (on the
  // lane that used it): the localization needs them of every key image once.
  const auto compare_and_release = [&](std::size_t k, Lane& lane) {
    out[k] = compare_on(k, mode, lane);
    if (mode == RegistrationMode::kFine)
      keys_[k].prepared->reference.release_transient_derivatives();
  };
  if (!options_.parallel_pairs || mode == RegistrationMode::kCoarse || keys_.size() < 2) {
    for (std::size_t k = 0; k < keys_.size(); ++k)
      compare_and_release(k, lanes_[0]);
    return out;
  }
  run_pair(
      true,
      [&] {
        for (std::size_t k = 1; k < keys_.size(); k += 2)
          compare_and_release(k, lanes_[1]);
      },
      [&] {
        for (std::size_t k = 0; k < keys_.size(); k += 2)
          compare_and_release(k, lanes_[0]);
      });
  return out;
}

std::pair<Comparison, Comparison> MiComparator::compare_frames(const cv::Mat& first,
                                                               const cv::Mat& second,
                                                               std::size_t reference,
                                                               RegistrationMode mode) {
  if (!options_.parallel_pairs || mode == RegistrationMode::kCoarse)
    return ImageComparator::compare_frames(first, second, reference, mode);
  check_image(second, "current image");
  (void)keys_.at(reference);
  set_current(first);
  ensure_current(mode);
  Key& key = keys_[reference];
  // Both from the start the first frame has: the previous registration if recent, else zero.
  const RegistrationOptions& opts = recent(key) ? options_.track : fine_full_;
  const Translation guess = initial_guess(reference, mode, lanes_[0]);
  second.copyTo(second_);
  RegistrationResult later;
  double later_self_mi = 0.0;
  RegistrationResult now;
  run_pair(
      true,
      [&] {
        later_self_mi = self_mutual_information(second_, options_.bins);
        later = register_translation(second_, key.prepared->reference, opts, guess,
                                     &lanes_[1].workspace);
      },
      [&] {
        now = register_translation(current_, key.prepared->reference, opts, guess,
                                   &lanes_[0].workspace);
      });
  const Comparison a = to_comparison(now, current_self_mi_, mode);
  // The second frame becomes the current one, registered to the key image.
  std::swap(current_, second_);
  current_self_mi_ = later_self_mi;
  self_mi_ready_ = true;
  ++frame_;
  reduced_ready_ = false;
  key.last = Translation{later.tx, later.ty};
  key.registered_frame = frame_;
  return {a, to_comparison(later, current_self_mi_, mode)};
}

}  // namespace minav::navigation
