#pragma once
// The repeat's faults (repeat.faults): what they do to the camera's frames, to the frames that
// reach the controller and to the simulated robot, the events that mark them and what
// metrics.json reports of each. The controller is told nothing: it sees what a real robot's
// navigator would (dark or covered images, frames that do not come, a world that jumped while
// its wheel odometry did not).

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <random>
#include <string>
#include <vector>

#include "engine/physics/odometry.hpp"
#include "engine/physics/physics_world.hpp"
#include "engine/physics/placement.hpp"
#include "engine/scenario/run_outputs.hpp"
#include "engine/scenario/scenario.hpp"

namespace minav::engine {

/// A camera frame on its way from the camera to the controller.
struct CameraFrame {
  int frame = 0;              ///< The camera frame index at which the controller receives it.
  double t_s = 0.0;           ///< When it was captured (repeat time).
  double exposure = 1.0;      ///< The exposure it was taken at.
  cv::Mat image;              ///< 8-bit gray, what the controller is handed.
  std::vector<char> carries;  ///< Per fault: whether the image carries that fault's effect.
};

/// The faults of one repeat. With no faults every call does nothing and draws nothing: the
/// repeat runs as it would without them, bit for bit.
///
/// The camera's faults act on the frame captured in their interval (start_s <= capture time <
/// start_s + duration_s): lights_off on the scene's lighting, occlusion on the image after its
/// motion blur and before the sensor's noise, blackout on the finished image. frame_drop acts on
/// delivery: each frame due while it is active is lost with its probability. kidnap, slip and
/// wheel_torque act on the robot before each physics step. Random draws (which frames are lost,
/// the occluding patch) come from one generator forked from the run's RNG when the faults need
/// one.
class RepeatFaults {
 public:
  /// `faults` and `placement` must outlive this object; `placement` may be null (no kidnap is
  /// then checked). `rng`: the run's generator, drawn from once when a fault is random.
  RepeatFaults(const std::vector<FaultConfig>& faults, const PioneerParams& params,
               std::mt19937_64& rng, const PlacementChecker* placement);

  /// Sets `frame.carries` from its capture time.
  void begin_capture(CameraFrame& frame) const;
  /// The scene's lighting scale for `frame` (a lights_off it carries), else `base`.
  [[nodiscard]] double lighting(const CameraFrame& frame, double base) const;
  /// Covers part of `image` with the patch of each occlusion `frame` carries; `brightness`
  /// scales the patch as the renderer scales the scene (lighting times exposure).
  void occlude(const CameraFrame& frame, cv::Mat& image, double brightness);
  /// Replaces `frame.image` by black, or by the frame before the fault (frozen), when it carries
  /// a blackout; keeps a copy of each captured image when a frozen blackout needs it.
  void black_out(CameraFrame& frame);

  /// At the camera frame step where `frame` is due, `t_s`: events for the first frame of each
  /// camera fault and the first frame after it, frame_drop's window and draw. Returns false when
  /// the frame is lost (the controller is not called for it).
  bool deliver(const CameraFrame& frame, double t_s, std::vector<RunEvent>& events);

  /// Before each physics step: kidnaps due, the wheels' friction in slip regions, the motors'
  /// torque limits. `frame`: the last camera frame, for the events. Returns "" or why the phase
  /// ends: "kidnap_blocked" when a kidnap would put the robot down in a wall or off the floor.
  std::string before_step(PhysicsWorld& physics, int frame, std::vector<RunEvent>& events);

  /// At the end of the phase: an end event for each timed fault still active.
  void finish(double t_s, int frame, std::vector<RunEvent>& events);

  /// What each fault did, in repeat.faults order.
  [[nodiscard]] const std::vector<FaultReport>& reports() const { return reports_; }

 private:
  // The patch of one occlusion, drawn when its first frame is captured.
  struct Occluder {
    bool ready = false;
    const char* side = "";
    cv::Mat alpha;  // CV_32F, 1 where the patch covers the view
    cv::Mat gray;   // CV_32F, the patch's gray level at brightness 1
  };
  [[nodiscard]] bool in_window(const FaultConfig& f, double t_s) const;
  [[nodiscard]] bool in_step_window(const FaultConfig& f, std::int64_t step) const;
  [[nodiscard]] static RunEvent event(double t_s, int frame, std::string detail);
  void start_occluder(std::size_t i, const cv::Size& size);
  double uniform();

  const std::vector<FaultConfig>& faults_;
  PioneerParams params_;
  const PlacementChecker* placement_;
  std::mt19937_64 rng_;
  std::vector<FaultReport> reports_;
  std::vector<char> active_;         // per fault: active at the last delivered frame (timed)
  std::vector<char> done_;           // per kidnap: performed (or blocked)
  std::vector<Occluder> occluders_;  // per fault (used by occlusions)
  std::vector<int> dropped_;         // per frame_drop: frames lost in its window so far
  bool keep_previous_ = false;       // a frozen blackout needs the frame before it
  cv::Mat previous_;                 // the previous captured frame
  cv::Mat held_;                     // what a frozen blackout hands on
  std::vector<char> held_for_;       // per fault: held_ was taken for it
  int slip_[2] = {-1, -1};           // per wheel (left, right): the slip region it is in
  double torque_[2] = {1.0, 1.0};    // per wheel: the torque fraction set
};

}  // namespace minav::engine
