#pragma once

#include <chrono>
#include <cstddef>
#include <deque>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "navigation/camera_intrinsics.hpp"
#include "navigation/memory/image_comparator.hpp"
#include "navigation/memory/task_thread.hpp"
#include "navigation/mi/mutual_information.hpp"
#include "navigation/registration/registration.hpp"

namespace minav::navigation {

/// Parameters of the MI measurements the navigation rules use.
struct MiComparatorOptions {
  int bins = kDefaultBins;  ///< Histogram bins N_c (the paper: 8).
  int levels = 3;           ///< Registration pyramid levels (the paper: 3), ending at full size.
  /// Pyramid level at which the ω derivatives of eq. (22-24) are evaluated, clamped to the
  /// coarsest level the key images store. kCoarsestLevel (the default) takes the coarsest level
  /// at least kOmegaMinWidthPx wide (640 px -> level 3, 160 px -> level 1). A coarser level
  /// widens the MI maximum and costs less: at 640 x 480 level 2 (160 px) still showed H > 0
  /// against a key image seen 28 % closer, level 3 (80 px) did not; at 160 x 120 level 2 (40 px)
  /// lost the maximum on a few frames of the panorama run where level 1 did not.
  int omega_level = kCoarsestLevel;
  static constexpr int kCoarsestLevel = -1;
  static constexpr int kOmegaMinWidthPx = 80;
  /// Take the ω derivatives at the heading the coarse registration found (the current image
  /// shifted by the registered translation), so the Newton step of eq. (25) starts at the MI
  /// maximum's neighbourhood instead of the current heading. On sharp images the MI maximum in
  /// heading is about one pixel wide: beyond it H > 0 and eq. (25) alone gives no usable step.
  /// false = the paper's literal law, derivatives at the current heading.
  bool omega_at_registration = true;
  /// Coarse registrations (switching, every frame) run on the images halved as often as they stay
  /// at least this wide (640 px -> 160 px): a heading needs no full-resolution sub-pixel
  /// accuracy, and the per-frame cost drops about 16-fold. Fine ones use the full-resolution images
  /// (their Newton steps may end above level 0: fine_min_width_px).
  int coarse_min_width_px = 160;
  /// The heading of the ω law (offset and derivatives, eq. 22-25) is taken after compensating the
  /// zoom between the current image and the key image (an addition to the paper). A key image
  /// ahead on the path sees the scene magnified; the translation that maximizes MI under that
  /// zoom follows the side with more texture, a heading bias that grows with the distance (in the
  /// room, 0.05 rad toward I_NN 1 m ahead where the true heading error was -0.02 rad, which
  /// the h2 term turned into a steady drift). Each key image keeps a zoom estimate, tracked from
  /// frame to frame: the translation is registered at the zoom and at a zoom_step smaller or
  /// larger (zoom_neighbours), and the best MI wins; the zoom stays in [1, 2] (key images ahead). A
  /// key image whose estimate is stale (the new I_NN) starts from a scan of zooms 1 to 1.6 (steps
  /// of zoom_step^4). Switching uses the translation-only M̂I.
  bool zoom_compensation = true;
  double zoom_step = 1.02;
  /// Neighbouring zooms registered per frame in the tracking: 2, both (zoom_step smaller and
  /// larger); 1, one of them, the smaller and the larger on alternate frames (the one inside
  /// [1, 2] at a bound). The estimate moves on a fifth to a quarter of the frames, nearly always
  /// down as the robot nears the key image: one step per direction every other frame keeps up.
  /// The six shipped scenarios drift as with 2 (within 0.2 cm, max and rms, at 640 x 480), and
  /// the navigation takes 11-17 % less time.
  int zoom_neighbours = 1;
  RegistrationOptions fine = RegistrationOptions::fine();
  RegistrationOptions coarse = RegistrationOptions::coarse();
  /// A fine comparison with a key image registered on one of the last two frames (mapping: every
  /// learning frame against the last key image) starts from that translation and only searches
  /// around it: consecutive frames differ by a few pixels (about 12 px per frame in a 0.3 rad/s
  /// turn at 15 Hz), so a +-24 px window keeps a wide margin. Its finest_level is raised to
  /// track_min_width_px below.
  RegistrationOptions track = tracking();
  /// The tracking registrations end their Newton steps at the coarsest pyramid level at least
  /// this wide (640 px -> level 1, within about 0.1 px of its maximum; 320 px and less -> full
  /// resolution) and take M̂I at full resolution there: the selection needs M̂I, flat near its
  /// maximum, and a heading to within a fraction of its 3 deg threshold, not a sub-pixel
  /// translation, and the full-resolution steps took most of the mapping's time. Below 320 px
  /// the half-resolution maximum is too coarse: on the 160 px panorama path it moved key images.
  int track_min_width_px = 320;
  /// The fine registrations of the full-resolution images (initial localization, the first
  /// learning frame against a new key image) end their Newton steps by the same rule, with M̂I
  /// at full resolution at the translation found: localization ranks key images by M̂I and hands
  /// the navigation a start, which a tenth of a pixel of level 1 does not change. Level 0's
  /// derivative arrays are then never built (ReferenceImage::level), 6 MB of the 10 MB of a key
  /// image at 640 x 480. The fine registrations of the reduced images (a starting guess between
  /// neighbouring key images) keep fine.finest_level.
  int fine_min_width_px = 320;
  /// A coarse comparison with a key image not registered on one of the last two frames (the new
  /// I_NN after a switch) starts from a guess composed through its predecessor; that guess can be
  /// several pixels off, and a few Newton iterations from it can stop on a side maximum, which
  /// then kicks the ω law on the switch frame. It searches around the guess first: +-12 x +-4 px
  /// of the reduced image (160 px wide: about 65 evaluations at its 80 px search level).
  RegistrationOptions coarse_first = coarse_searching();
  /// compare_pair() and omega_derivatives_pair() register I_N and I_NN on two threads where
  /// neither depends on the other, compare_all() in fine mode shares the key images between two
  /// threads (the results are the same bits either way).
  bool parallel_pairs = true;
  /// How long the second thread of parallel_pairs polls for its next task, and a caller polls
  /// for its result, before sleeping (internal::TaskThread). Polling saves the tens of
  /// microseconds of a wake-up on a virtual machine when hand-overs come in bursts and a core is
  /// free; 0 always sleeps, which spares the CPU where every core is busy.
  std::chrono::microseconds worker_spin{200};

  /// The default `track` options: fine() with a +-24 x +-8 px search and a 0.05 px tolerance.
  [[nodiscard]] static RegistrationOptions tracking();
  /// The default `coarse_first` options: coarse() with a +-12 x +-4 px search.
  [[nodiscard]] static RegistrationOptions coarse_searching();

  /// Throws minav::InputError when a value is out of range.
  void validate() const;
};

/// A key image prepared for MiComparator: the image, its ReferenceImage (pyramid, derivatives)
/// and, when the coarse registrations run on reduced images, the reduced one. Immutable once
/// built, so comparators of the same camera, bins, levels and coarse level share it: the key
/// images the mapping prepared serve the navigator without being prepared a second time.
struct PreparedKeyImage {
  cv::Mat image;
  ReferenceImage reference;
  std::optional<ReferenceImage> reduced;  ///< At coarse_level, when it is not 0.
  CameraIntrinsics camera;
  int bins = 0;
  int levels = 0;
  int coarse_level = 0;
  int rotation_level = 0;  ///< The level of `reference` with the ω derivatives.
};

/// The image comparator built on navigation/mi and navigation/registration: each key image is
/// prepared once (ReferenceImage: pyramid, derivatives); each frame registers against it, starting
/// from the translation found for that key image on the previous frame (warm start, what makes a
/// coarse registration of a few iterations enough). A key image never registered before starts
/// from its predecessor's translation composed with the translation between the two key images.
/// The normalization of section II.E is MI(I_a, I_a) of the current frame.
///
/// In fine mode (mapping, initial localization: wide search) the reported M̂I is the MI of the
/// overlapping part times the fraction of the image it covers: the registration's MI is
/// normalized by the number of overlapping pixels, so a sliver of overlap at a large translation
/// can score higher than the true match (seen on the panorama tests, where a 117 px shift of a
/// 160 px image won the initial localization). In coarse mode (switching between neighbouring key
/// images, small translations) it is the registration's MI as is: weighting it there penalizes
/// the already turned I_NN in a turn and delays the switch.
class MiComparator final : public ImageComparator {
 public:
  MiComparator(const CameraIntrinsics& camera, const MiComparatorOptions& options = {});

  [[nodiscard]] std::size_t reference_count() const override { return keys_.size(); }
  void add_reference(const cv::Mat& image) override;
  /// The prepared key image's pixels (PreparedKeyImage::image), shared.
  [[nodiscard]] cv::Mat shared_reference(std::size_t k) const override {
    return keys_.at(k).prepared->image;
  }
  /// Adds a key image prepared by this or another MiComparator. Throws std::invalid_argument when
  /// it does not fit this comparator (accepts()).
  void add_reference(std::shared_ptr<const PreparedKeyImage> key);
  /// Whether a key image prepared elsewhere fits this comparator: the same camera, bins, levels,
  /// coarse level and ω level.
  [[nodiscard]] bool accepts(const PreparedKeyImage& key) const;
  /// Prepares a key image for this comparator (or another of the same camera and options).
  [[nodiscard]] std::shared_ptr<const PreparedKeyImage> prepare(const cv::Mat& image) const;
  /// The prepared key image number k.
  [[nodiscard]] std::shared_ptr<const PreparedKeyImage> prepared(std::size_t k) const {
    return keys_.at(k).prepared;
  }
  void set_current(const cv::Mat& image) override;
  [[nodiscard]] Comparison compare(std::size_t reference, RegistrationMode mode) override;
  [[nodiscard]] Comparison compare_references(std::size_t a, std::size_t b) override;
  [[nodiscard]] double reference_information(std::size_t k) override;
  void set_reference_headings(const std::vector<double>& heading_rad) override;
  void expect_step(std::size_t k, double step_rad) override;
  [[nodiscard]] OmegaDerivatives omega_derivatives(std::size_t reference) override;
  [[nodiscard]] double current_information() override;
  [[nodiscard]] std::pair<Comparison, std::optional<Comparison>> compare_pair(
      std::size_t a, std::optional<std::size_t> b, RegistrationMode mode) override;
  [[nodiscard]] std::pair<OmegaDerivatives, std::optional<OmegaDerivatives>> omega_derivatives_pair(
      std::size_t a, std::optional<std::size_t> b) override;
  /// Fine comparisons never start from another key image's registration: with parallel_pairs
  /// the key images are shared between two threads (the initial localization).
  [[nodiscard]] std::vector<Comparison> compare_all(RegistrationMode mode) override;
  /// In fine mode with parallel_pairs both frames are registered at once on two threads, both
  /// from the start the first frame has; coarse mode runs them one after the other.
  [[nodiscard]] std::pair<Comparison, Comparison> compare_frames(const cv::Mat& first,
                                                                 const cv::Mat& second,
                                                                 std::size_t reference,
                                                                 RegistrationMode mode) override;

 private:
  struct Key {
    std::shared_ptr<const PreparedKeyImage> prepared;
    std::optional<Translation> last;      // registration of the latest frame compared with it
    std::optional<Translation> relative;  // this key registered to the previous key
    long registered_frame = -1;
    double zoom = 1.0;                  // zoom of the current frame onto this key image
    std::optional<Translation> zoomed;  // translation after that zoom (reduced-level pixels)
    long zoom_frame = -1;               // frame of the zoom estimate
  };

  // The scratch buffers of one thread's comparisons.
  struct Lane {
    RegistrationWorkspace workspace;
    cv::Mat shifted;  // the current image at the ω level, shifted
    cv::Mat zoomed;   // the current image at the coarse level, zoomed
  };

  void check_image(const cv::Mat& image, const char* what) const;
  // Computes the current image's reduced copies (coarse and ω levels) once per frame; called
  // before any comparison that may use them is dispatched, so the threads only read them.
  void ensure_reduced();
  // What comparisons in `mode` read of the current frame besides the image (ensure_reduced(),
  // and MI(I, I) at full resolution unless they run on the reduced images), made before they
  // are dispatched to the threads.
  void ensure_current(RegistrationMode mode);
  Comparison to_comparison(const RegistrationResult& r, double self_mi,
                           RegistrationMode mode) const;
  // A warm start older than this many frames is not trusted.
  static constexpr long kRecentFrames = 2;
  [[nodiscard]] bool recent(const Key& key) const;
  Translation initial_guess(std::size_t k, RegistrationMode mode, Lane& lane);
  // Registers key k (k > 0) to key k - 1 (Key::relative) unless it is done: it depends on the two
  // key images only, so any thread may do it ahead of the frame that needs it.
  void ensure_relative(std::size_t k, Lane& lane);
  Comparison compare_on(std::size_t reference, RegistrationMode mode, Lane& lane);
  OmegaDerivatives omega_on(std::size_t reference, Lane& lane);
  // Tracks the key image's zoom on this frame (zoom_compensation), once per frame; returns the
  // translation in full-resolution pixels after the zoom.
  Translation track_zoom(Key& key, Lane& lane);
  // Whether a comparison of key k on this frame (compare, or omega_derivatives when `compares`)
  // reads the state of key k - 1: its start is composed through the predecessor.
  [[nodiscard]] bool reads_predecessor(std::size_t k, RegistrationMode mode) const;
  // Drops the derivative arrays of the reduced key images before `first_in_use` (a coarse
  // comparison's lower target): the repeat is past them, and their memory goes to the key images
  // ahead. They are made again, with the same values, if the memory is walked again.
  void release_behind(std::size_t first_in_use);
  // Runs first() on the worker thread and second() here, or both here in order.
  template <class First, class Second>
  void run_pair(bool parallel, First&& first, Second&& second);

  CameraIntrinsics camera_;
  MiComparatorOptions options_;
  // A deque: adding a key image never moves (copies) the prepared ones. cv::Mat's move is not
  // noexcept, so a std::vector would copy every ReferenceImage on each reallocation.
  std::deque<Key> keys_;
  Lane lanes_[2];  // 0: this thread; 1: the worker of the pairs
  std::unique_ptr<internal::TaskThread> worker_;
  cv::Mat current_;
  cv::Mat second_;               // compare_frames: the second frame while the first is current
  cv::Mat current_omega_level_;  // current image at the ω level
  cv::Mat current_coarse_;       // current image at the coarse level
  double current_coarse_self_mi_ = 0.0;
  bool reduced_ready_ = false;
  int coarse_level_ = 0;  // pyramid level of the coarse registrations
  // options_.fine with its finest level raised by fine_min_width_px (full-resolution images).
  RegistrationOptions fine_full_;
  // The registrations of the neighbouring zooms in track_zoom(): options_.coarse on the finest
  // level of the reduced images only.
  RegistrationOptions zoom_neighbour_;
  CameraIntrinsics coarse_camera_;
  int omega_level_ = 0;  // effective ω level
  // The key images' transient level (ReferenceOptions::transient_level), set by the constructor.
  int transient_level_ = ReferenceOptions::kNoLevel;
  bool self_mi_ready_ = false;
  double current_self_mi_ = 0.0;
  long frame_ = -1;
  std::size_t released_below_ = 0;  // release_behind(): the reduced key images before it
};

}  // namespace minav::navigation
