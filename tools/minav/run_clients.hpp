#pragma once
// The two places where a simulated run meets the navigation stack: the teach frames feed the
// key-image selection (mapping), and the repeat frames feed the Navigator, whose command drives
// the simulated robot.

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "engine/scenario/run_outputs.hpp"
#include "engine/scenario/runner.hpp"
#include "engine/scenario/scenario.hpp"
#include "navigation/memory/key_image_map.hpp"
#include "navigation/memory/key_image_selection.hpp"
#include "navigation/memory/mi_comparator.hpp"
#include "navigation/navigator.hpp"

namespace minav::cli {

/// The navigation stack's camera for a scenario's camera block.
[[nodiscard]] navigation::CameraIntrinsics camera_intrinsics(const engine::CameraConfig& camera);

/// The navigation parameters a scenario asks for (navigation and repeat blocks).
[[nodiscard]] navigation::MappingParameters mapping_parameters(const engine::Scenario& scenario);
[[nodiscard]] navigation::NavigatorParameters navigator_parameters(
    const engine::Scenario& scenario);

/// Selects key images from the teach frames as they are rendered (section II.C), on a thread of
/// its own: the teach loop (physics, rendering) goes on while the frames are registered. Frames
/// are processed in their order, in pairs fixed by their numbers ((0, 1), (2, 3), ...; both of a
/// pair registered at once, KeyImageSelector::add_frames), so every run selects the same key
/// images; a queue of a few frames bounds the memory, and the teach loop waits when it is full.
class MappingSink final : public engine::TeachFrameSink {
 public:
  explicit MappingSink(const engine::Scenario& scenario);
  ~MappingSink() override;
  MappingSink(const MappingSink&) = delete;
  MappingSink& operator=(const MappingSink&) = delete;

  void on_teach_frame(int frame, double t_s, const cv::Mat& gray, const engine::StampedPose& robot,
                      const engine::Pose2D& odometry) override;

  /// Waits for the queued frames, ends the sequence and returns the memory (the last frame
  /// becomes a key image). Rethrows what the selection threw on a frame (e.g. InputError). The
  /// prepared key images are kept for the navigator (take_prepared); the rest of the mapping's
  /// state is released.
  [[nodiscard]] navigation::KeyImageMap finish();
  /// The key images as the mapping prepared them (pyramids, derivatives), one per key image of
  /// the map finish() returned; moved out, so the second call returns none.
  [[nodiscard]] std::vector<std::shared_ptr<const navigation::PreparedKeyImage>> take_prepared() {
    return std::move(prepared_);
  }

  /// One key_image event per selected frame (the last one is added by finish()); complete after
  /// finish().
  [[nodiscard]] const std::vector<engine::RunEvent>& events() const { return events_; }
  /// Wall time the caller spent waiting for the mapping: in on_teach_frame when the queue was
  /// full, and in finish().
  [[nodiscard]] double wait_time_s() const { return wait_time_s_; }
  /// Wall time the mapping thread spent selecting key images (alongside the teach loop).
  [[nodiscard]] double busy_time_s() const { return busy_time_s_; }

 private:
  struct Frame {
    int index = 0;
    double t_s = 0.0;
    cv::Mat gray;
    navigation::KeyImagePose pose;
    std::optional<navigation::OdometryPose> odometry;
  };
  void work();
  void select(const std::vector<Frame>& frames);

  navigation::CameraIntrinsics camera_;
  std::unique_ptr<navigation::MiComparator> comparator_;
  std::optional<navigation::KeyImageSelector> selector_;
  std::vector<std::shared_ptr<const navigation::PreparedKeyImage>> prepared_;
  std::vector<engine::RunEvent> events_;
  std::vector<double> frame_times_s_;
  bool use_odometry_ = true;  // navigation.odometry: the map keeps the teach's odometry
  double wait_time_s_ = 0.0;
  double busy_time_s_ = 0.0;

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Frame> queue_;
  std::vector<cv::Mat> spare_;  // image buffers of processed frames, reused
  bool closing_ = false;
  std::exception_ptr failure_;
  std::thread worker_;
};

/// Drives the repeat with the Navigator and records what it decides (events.csv).
class NavigatorController final : public engine::RepeatController {
 public:
  /// `prepared`: the key images as the mapping prepared them (MappingSink::take_prepared), or
  /// none to prepare them here.
  NavigatorController(
      const navigation::KeyImageMap& map, const engine::Scenario& scenario,
      const std::vector<std::shared_ptr<const navigation::PreparedKeyImage>>& prepared = {});

  engine::ControllerOutput on_frame(int frame, double t_s, const cv::Mat& gray,
                                    const engine::Pose2D& odometry) override;

  [[nodiscard]] const std::vector<engine::RunEvent>& events() const { return events_; }
  /// One record per camera frame (navigation.csv).
  [[nodiscard]] const std::vector<engine::NavigationFrame>& frames() const { return frames_; }
  /// The registered MI of the first frame with every key image, and the chosen I_P, I_N.
  [[nodiscard]] const std::vector<engine::LocalizationScore>& localization() const {
    return localization_;
  }

 private:
  navigation::Navigator navigator_;
  std::vector<engine::RunEvent> events_;
  std::vector<engine::LocalizationScore> localization_;
  std::vector<engine::NavigationFrame> frames_;
  navigation::NavigatorState last_state_ = navigation::NavigatorState::kLocalizing;
};

}  // namespace minav::cli
