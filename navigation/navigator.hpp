#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "navigation/camera_intrinsics.hpp"
#include "navigation/control/lost_guard.hpp"
#include "navigation/control/omega_law.hpp"
#include "navigation/localization/initial_localization.hpp"
#include "navigation/localization/key_image_switching.hpp"
#include "navigation/localization/path_progress.hpp"
#include "navigation/memory/image_comparator.hpp"
#include "navigation/memory/key_image_map.hpp"
#include "navigation/memory/mi_comparator.hpp"
#include "navigation/odometry.hpp"

namespace minav::navigation {

/// Everything the navigator does not change while it runs.
struct NavigatorParameters {
  SwitchingParameters switching;
  ControlParameters control;
  LostParameters lost;
  ProgressParameters progress;
  /// A frame says nothing when its own information MI(I_a, I_a) (nats, at the map's bins) is
  /// below this: a flat, black or saturated view (an addition to the paper); a key image below it
  /// leaves the robot to its odometry where it was taken.
  double min_image_information = 0.005;
  /// Pyramid level of the ω derivatives (see MiComparatorOptions::omega_level); the map
  /// constructor only. Bins and registration levels come from the map.
  int omega_level = MiComparatorOptions::kCoarsestLevel;
  /// Iterations per level of the coarse registrations of switching (the map constructor only).
  int switch_iterations = 4;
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
  /// The images say nothing (or only false maxima): driving on the taught headings and the
  /// odometry, for a bounded distance (ProgressParameters::blind_distance_m).
  kBlind,
  kLost,      ///< No usable MI maximum for too long: stopped until the images recover.
  kFinished,  ///< Reached the last key image: stopped for good.
};

/// Name of a state as written in logs and files ("localizing", "navigating", "blind", "lost",
/// "finished").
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
  /// This frame ran the initial localization again: the appearance and the odometry disagreed
  /// (localization_mi holds its result).
  bool relocalized = false;
  /// The heading steps of eq. (26) toward the MI maxima of I_N and I_NN (offset - L/H, rad,
  /// positive = left); NaN where the term has no maximum (H >= 0) or does not exist.
  double step_next_rad = kNan;
  double step_next_next_rad = kNan;
  /// Registered M̂I with every key image; filled on the frame of the initial localization only.
  std::vector<double> localization_mi;
  /// With odometry (PathProgress): the estimated distance along the taught path, the heading
  /// error to the taught heading there (taught - estimated, rad, positive = the path is to the
  /// left), and the distance driven since the last confident frame. NaN without.
  double distance_m = kNan;
  double heading_error_rad = kNan;
  double blind_m = kNan;
};

/// The navigation stack: one call per camera frame, image in, velocity command out (sections
/// II.D-II.F). The first frame localizes the robot in the memory (fine registration against every
/// key image); every following frame registers (coarse) to I_N and I_NN, applies the switching
/// rule, and commands ω by eq. (26) and a constant v reduced in turns. When no usable MI maximum
/// is seen for a few frames it stops ("lost") and resumes when the images recover; at the end of
/// the memory it stops ("finished").
///
/// With odometry (a map holding the teach's, frames coming with the robot's, and
/// ProgressParameters::enabled) it also tracks its distance along the taught path: switching is
/// bounded by it, the run ends when appearance says so near the last key image or when the
/// odometry has passed it, and ω is the taught turn rate at that distance plus λ times the
/// heading error, the heading measured by the registrations (θ_k - step_k) on confident frames
/// and predicted by odometry otherwise. A frame is confident when its image carries
/// information, one of I_N, I_NN matches it (normalized M̂I at least
/// ProgressParameters::confident_nmi) with a maximum, and that maximum's heading agrees with the
/// prediction. Without a confident frame it drives on ("blind") for a bounded distance, then stops
/// ("lost").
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
  /// (at least two); `camera` is the size every frame must have; `taught`: the teach's odometry
  /// at each key image, or none.
  Navigator(std::unique_ptr<ImageComparator> comparator, const CameraIntrinsics& camera,
            const NavigatorParameters& parameters, std::vector<KeyImageOdometry> taught = {});

  ~Navigator();
  Navigator(Navigator&&) noexcept;
  Navigator& operator=(Navigator&&) noexcept;

  /// Processes one camera frame (8-bit gray, camera-sized; time not decreasing) with the robot's
  /// odometry then, when it has one (give it on every frame or on none). Throws
  /// minav::InputError for an image of the wrong type or size or a time going back.
  NavigationCommand step(const cv::Mat& image, double time_s,
                         const std::optional<OdometryPose>& odometry = std::nullopt);

  /// Whether the navigator uses odometry (the map has the teach's and it is enabled).
  [[nodiscard]] bool uses_odometry() const { return taught_.size() == key_count_; }

  [[nodiscard]] NavigatorState state() const { return state_; }
  [[nodiscard]] std::size_t key_count() const { return key_count_; }

 private:
  // The initial localization (section II.D), or the one given, applied: the pair, the start of
  // the progress along the memory, zero velocity on this frame.
  NavigationCommand localize(NavigationCommand command, const std::optional<OdometryPose>& odometry,
                             std::optional<InitialLocalization> given = std::nullopt);
  NavigationCommand step_with_odometry(NavigationCommand command, const OdometryPose& odometry);
  // Whether the whole memory, registered coarsely now, says the robot is far from where the
  // odometry puts it (see ProgressParameters::relocalize_check_m).
  bool relocalization_wanted(bool confident);
  // The initial localization of this frame if it confirms that the robot is elsewhere.
  std::optional<InitialLocalization> relocalization();
  // The key image elsewhere along the memory that these MI values say the robot is at, if any
  // (see ProgressParameters::relocalize_check_m).
  [[nodiscard]] std::optional<std::size_t> match_elsewhere(const std::vector<double>& mi,
                                                           const std::vector<double>& nmi) const;
  // Whether key image k is one the robot may be at by the estimate (see near_estimate()).
  [[nodiscard]] bool near_estimate(std::size_t k) const;
  // Coarse registration of the current image to I_N and I_NN, written into the command.
  std::pair<Comparison, std::optional<Comparison>> register_targets(NavigationCommand& command);
  // The command's I_P, I_N, I_NN from the switcher.
  void name_targets(NavigationCommand& command) const;
  // Applies a switching decision to the state and the command; true when the memory ended.
  bool apply_switch(SwitchDecision decision, NavigationCommand& command);

  NavigatorParameters parameters_;
  CameraIntrinsics camera_;
  std::unique_ptr<ImageComparator> comparator_;
  std::size_t key_count_ = 0;
  NavigatorState state_ = NavigatorState::kLocalizing;
  std::optional<KeyImageSwitcher> switcher_;
  LostGuard lost_guard_;
  std::vector<KeyImageOdometry> taught_;
  std::optional<PathProgress> progress_;  // with odometry; started at the localization
  std::vector<double> key_information_;   // MI(I_k, I_k) of each key image, with odometry
  double typical_information_ = 0.0;      // their median
  int good_frames_ = 0;        // confident frames in a row (recovery from lost, with odometry)
  double last_check_m_ = 0.0;  // PathProgress::travelled_m() at the last memory check
  struct Suspicion {
    double offset_m = 0.0;  // the key image elsewhere's distance less the estimate
    double since_m = 0.0;   // PathProgress::travelled_m() when checks began to agree on it
  };
  std::optional<Suspicion> suspected_;  // the memory checks that put the robot elsewhere
  std::optional<double> last_time_s_;
};

}  // namespace minav::navigation
