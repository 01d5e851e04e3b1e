#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "navigation/camera_intrinsics.hpp"
#include "navigation/control/lost_guard.hpp"
#include "navigation/control/omega_law.hpp"
#include "navigation/localization/key_image_switching.hpp"
#include "navigation/memory/image_comparator.hpp"
#include "navigation/memory/key_image_map.hpp"
#include "navigation/memory/mi_comparator.hpp"

namespace minav::navigation {

/// Everything the navigator does not change while it runs.
struct NavigatorParameters {
  SwitchingParameters switching;
  ControlParameters control;
  LostParameters lost;
  /// Pyramid level of the ω derivatives (see MiComparatorOptions::omega_level); the map
  /// constructor only. Bins and registration levels come from the map.
  int omega_level = MiComparatorOptions::kCoarsestLevel;
  /// Iterations per level of the coarse registrations of switching (the map constructor only).
  int switch_iterations = 4;
  /// MiComparatorOptions::zoom_in_switching (the map constructor only).
  bool zoom_in_switching = false;
  /// A memory that ends where it starts (a circuit): when the initial localization puts the
  /// current image between the last two key images, the run would end at once. If the last key
  /// image registers to the first with at least this normalized M̂I (the selection's threshold:
  /// they are one key-image step apart), the memory is closed and the robot starts from its
  /// beginning, (I_P, I_N) = (0, 1). 0 disables.
  double closed_memory_nmi = 0.45;

  /// Throws minav::InputError when a value is out of range.
  void validate() const;
};

/// What the navigator is doing.
enum class NavigatorState {
  kLocalizing,  ///< This frame ran the initial localization; the robot waits.
  kNavigating,  ///< Following the memory.
  kLost,        ///< No usable MI maximum for several frames: stopped until the images recover.
  kFinished,    ///< Reached the last key image: stopped for good.
};

/// Name of a state as written in logs and files ("localizing", "navigating", "lost", "finished").
[[nodiscard]] const char* to_string(NavigatorState state);

/// The answer to one camera frame.
struct NavigationCommand {
  static constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  static constexpr int kNone = -1;

  double time_s = 0.0;
  double v_mps = 0.0;        ///< Forward velocity (x forward).
  double omega_radps = 0.0;  ///< Rotational velocity, positive = turn left (z up).
  NavigatorState state = NavigatorState::kLocalizing;
  int previous = kNone;   ///< I_P (key-image number), kNone before localization.
  int next = kNone;       ///< I_N.
  int next_next = kNone;  ///< I_NN, kNone at the end of the memory.
  double mi_next = kNan;  ///< Coarse-registered M̂I(I_a, I_N) of this frame.
  double nmi_next = kNan;
  double mi_next_next = kNan;
  double nmi_next_next = kNan;
  bool switched = false;  ///< The key images advanced on this frame.
  bool turning = false;   ///< Reduced speed because of the commanded ω.
  /// The heading steps of eq. (26) toward the MI maxima of I_N and I_NN (offset - L/H, rad,
  /// positive = left); NaN where the term has no maximum (H >= 0) or does not exist.
  double step_next_rad = kNan;
  double step_next_next_rad = kNan;
  /// Registered M̂I with every key image; filled on the frame of the initial localization only.
  std::vector<double> localization_mi;
};

/// The navigation stack: one call per camera frame, image in, velocity command out (sections
/// II.D-II.F). The first frame localizes the robot in the memory (fine registration against every
/// key image); every following frame registers (coarse) to I_N and I_NN, applies the switching
/// rule, and commands ω by eq. (26) and a constant v reduced in turns. When no usable MI maximum
/// is seen for a few frames it stops ("lost") and resumes when the images recover; at the end of
/// the memory it stops ("finished").
class Navigator {
 public:
  /// Navigates the given map with the MI comparator (navigation/mi and navigation/registration).
  Navigator(const KeyImageMap& map, const NavigatorParameters& parameters);
  /// The same with the key images already prepared (MiComparator::prepared of the comparator the
  /// mapping used, one per key image of the map, in order), which saves preparing them again.
  /// Key images prepared for other options than the navigator's are prepared again.
  Navigator(const KeyImageMap& map, const NavigatorParameters& parameters,
            const std::vector<std::shared_ptr<const PreparedKeyImage>>& prepared);

  /// Navigates with any comparator that already holds the key images as references 0..n-1
  /// (at least two); `camera` is the size every frame must have.
  Navigator(std::unique_ptr<ImageComparator> comparator, const CameraIntrinsics& camera,
            const NavigatorParameters& parameters);

  ~Navigator();
  Navigator(Navigator&&) noexcept;
  Navigator& operator=(Navigator&&) noexcept;

  /// Processes one camera frame (8-bit gray, camera-sized; time not decreasing). Throws
  /// minav::InputError for an image of the wrong type or size or a time going back.
  NavigationCommand step(const cv::Mat& image, double time_s);

  [[nodiscard]] NavigatorState state() const { return state_; }
  [[nodiscard]] std::size_t key_count() const { return key_count_; }

 private:
  NavigationCommand localize(NavigationCommand command);

  NavigatorParameters parameters_;
  CameraIntrinsics camera_;
  std::unique_ptr<ImageComparator> comparator_;
  std::size_t key_count_ = 0;
  NavigatorState state_ = NavigatorState::kLocalizing;
  std::optional<KeyImageSwitcher> switcher_;
  LostGuard lost_guard_;
  std::optional<double> last_time_s_;
};

}  // namespace minav::navigation
