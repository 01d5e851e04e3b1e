#include "tools/minav/run_clients.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace minav::cli {
namespace {

using navigation::NavigatorState;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

navigation::MiComparatorOptions comparator_options(const engine::Scenario& scenario) {
  navigation::MiComparatorOptions options;
  options.bins = scenario.navigation.bins;
  options.levels = scenario.navigation.levels;
  return options;
}

// The mapping runs beside the teach's renderer and physics, which keep both cores busy: its
// second thread sleeps between tasks instead of polling.
navigation::MiComparatorOptions mapping_comparator_options(const engine::Scenario& scenario) {
  navigation::MiComparatorOptions options = comparator_options(scenario);
  options.worker_spin = std::chrono::microseconds{0};
  return options;
}

const char* selection_detail(navigation::SelectionReason reason) {
  switch (reason) {
    case navigation::SelectionReason::kFirst:
      return "first";
    case navigation::SelectionReason::kLowMi:
      return "mi";
    case navigation::SelectionReason::kLargeTransform:
      return "shift";
    case navigation::SelectionReason::kOdometryTurn:
      return "turn";
    case navigation::SelectionReason::kLast:
      return "last";
    case navigation::SelectionReason::kNone:
      break;
  }
  return "";
}

}  // namespace

navigation::CameraIntrinsics camera_intrinsics(const engine::CameraConfig& camera) {
  return navigation::CameraIntrinsics::from_hfov(camera.width, camera.height, camera.hfov_deg);
}

navigation::MappingParameters mapping_parameters(const engine::Scenario& scenario) {
  navigation::MappingParameters mapping;
  mapping.nmi_threshold = scenario.navigation.mapping.min_normalized_mi;
  mapping.max_heading_change_deg = scenario.navigation.mapping.max_shift_deg;
  mapping.bins = scenario.navigation.bins;
  mapping.levels = scenario.navigation.levels;
  mapping.validate();
  return mapping;
}

navigation::NavigatorParameters navigator_parameters(const engine::Scenario& scenario) {
  const engine::NavigationConfig& nav = scenario.navigation;
  navigation::NavigatorParameters parameters;
  parameters.switching.epsilon = nav.epsilon;
  parameters.control.lambda = nav.lambda;
  parameters.control.h1 = nav.h1;
  parameters.control.h2 = nav.h2;
  parameters.control.speed_mps = scenario.repeat.speed_mps;
  parameters.control.turn_speed_mps = scenario.repeat.turn_speed_mps;
  parameters.control.turn_omega_threshold_radps = nav.turn_omega_radps;
  parameters.switch_iterations = nav.switch_iterations;
  parameters.progress.enabled = nav.odometry;
  parameters.closed_memory_nmi = nav.mapping.min_normalized_mi;
  parameters.validate();
  return parameters;
}

namespace {

// Frames waiting for the mapping thread at most (640 x 480: 300 kB each). The selection works in
// bursts (a new key image is prepared on one thread while the other waits), and a renderer
// blocked on a full queue leaves a core idle meanwhile: on room_corridor, 32 frames took the
// teach and the mapping 0.28 s less than 8 (a mean over eight alternating runs); 64 did no
// better than 32.
constexpr std::size_t kQueuedFrames = 32;

}  // namespace

MappingSink::MappingSink(const engine::Scenario& scenario)
    : camera_(camera_intrinsics(scenario.camera)),
      comparator_(std::make_unique<navigation::MiComparator>(camera_,
                                                             mapping_comparator_options(scenario))),
      selector_(std::in_place, mapping_parameters(scenario), camera_, *comparator_),
      use_odometry_(scenario.navigation.odometry),
      worker_([this] { work(); }) {}

MappingSink::~MappingSink() {
  {
    const std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable())
    worker_.join();
}

void MappingSink::on_teach_frame(int frame, double t_s, const cv::Mat& gray,
                                 const engine::StampedPose& robot, const engine::Pose2D& odometry) {
  if (!selector_)
    throw std::logic_error("MappingSink: a teach frame after finish");
  const auto start = std::chrono::steady_clock::now();
  Frame f;
  f.index = frame;
  f.t_s = t_s;
  f.pose.time_s = t_s;
  f.pose.x_m = robot.position_m.x();
  f.pose.y_m = robot.position_m.y();
  f.pose.z_m = robot.position_m.z();
  f.pose.qx = robot.orientation.x();
  f.pose.qy = robot.orientation.y();
  f.pose.qz = robot.orientation.z();
  f.pose.qw = robot.orientation.w();
  if (use_odometry_)
    f.odometry = navigation::OdometryPose{odometry.x_m, odometry.y_m, odometry.yaw_rad};
  frame_times_s_.push_back(t_s);
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return queue_.size() < kQueuedFrames || failure_; });
    if (failure_)
      std::rethrow_exception(failure_);
    if (!spare_.empty()) {
      f.gray = std::move(spare_.back());
      spare_.pop_back();
    }
    gray.copyTo(f.gray);  // the renderer reuses its image
    queue_.push_back(std::move(f));
  }
  changed_.notify_all();
  wait_time_s_ += seconds_since(start);
}

void MappingSink::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    // Frames go in pairs, (0, 1), (2, 3), ...: both are registered at once on two threads. The
    // pairing depends only on the frame numbers, so every run selects the same key images.
    changed_.wait(lock, [&] { return closing_ || queue_.size() >= 2; });
    if (queue_.empty())
      return;  // closing, nothing left
    const std::size_t count = std::min<std::size_t>(queue_.size(), 2);
    std::vector<Frame> frames;
    for (std::size_t i = 0; i < count; ++i)
      frames.push_back(std::move(queue_[i]));
    lock.unlock();
    const auto start = std::chrono::steady_clock::now();
    std::exception_ptr failure;
    try {
      select(frames);
    } catch (...) {
      failure = std::current_exception();
    }
    const double busy = seconds_since(start);
    lock.lock();
    busy_time_s_ += busy;
    // Popped only once processed: an empty queue means all are done.
    for (Frame& frame : frames) {
      queue_.pop_front();
      spare_.push_back(std::move(frame.gray));
    }
    if (failure) {
      failure_ = failure;
      queue_.clear();
    }
    changed_.notify_all();
  }
}

void MappingSink::select(const std::vector<Frame>& frames) {
  std::vector<bool> keys;
  if (frames.size() == 2) {
    const auto [a, b] =
        selector_->add_frames(frames[0].gray, frames[0].pose, frames[1].gray, frames[1].pose,
                              frames[0].odometry, frames[1].odometry);
    keys = {a, b};
  } else {
    keys = {selector_->add_frame(frames[0].gray, frames[0].pose, frames[0].odometry)};
  }
  const std::vector<navigation::SelectionRecord>& records = selector_->records();
  int key = static_cast<int>(comparator_->reference_count()) -
            static_cast<int>(std::count(keys.begin(), keys.end(), true));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!keys[i])
      continue;
    const navigation::SelectionRecord& record = records[records.size() - frames.size() + i];
    engine::RunEvent event;
    event.t_s = frames[i].t_s;
    event.phase = engine::RunPhase::kMapping;
    event.kind = engine::RunEventKind::kKeyImage;
    event.frame = frames[i].index;
    event.key_n = key++;
    event.key_p = record.reason == navigation::SelectionReason::kFirst
                      ? -1
                      : static_cast<int>(record.key_reference);
    event.mi_p =
        record.reason == navigation::SelectionReason::kFirst ? engine::kNoValue : record.nmi;
    event.detail = selection_detail(record.reason);
    events_.push_back(event);
  }
}

navigation::KeyImageMap MappingSink::finish() {
  if (!selector_)
    throw std::logic_error("MappingSink: finish called twice");
  const auto start = std::chrono::steady_clock::now();
  {
    // The worker drains the queue (a last odd frame alone) and ends.
    const std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  worker_.join();
  if (failure_)
    std::rethrow_exception(failure_);
  const std::size_t keys_before = comparator_->reference_count();
  navigation::KeyImageMap map = selector_->finish();
  selector_.reset();
  for (std::size_t k = 0; k < comparator_->reference_count(); ++k)
    prepared_.push_back(comparator_->prepared(k));
  comparator_.reset();
  if (map.key_images.size() > keys_before && !frame_times_s_.empty()) {
    engine::RunEvent event;
    event.t_s = frame_times_s_.back();
    event.phase = engine::RunPhase::kMapping;
    event.kind = engine::RunEventKind::kKeyImage;
    event.frame = static_cast<int>(frame_times_s_.size()) - 1;
    event.key_n = static_cast<int>(map.key_images.size()) - 1;
    event.key_p = event.key_n - 1;
    event.detail = "last";
    events_.push_back(event);
  }
  wait_time_s_ += seconds_since(start);
  return map;
}

NavigatorController::NavigatorController(
    const navigation::KeyImageMap& map, const engine::Scenario& scenario,
    const std::vector<std::shared_ptr<const navigation::PreparedKeyImage>>& prepared)
    : navigator_(map, navigator_parameters(scenario), prepared) {}

engine::ControllerOutput NavigatorController::on_frame(int frame, double t_s, const cv::Mat& gray,
                                                       const engine::Pose2D& odometry) {
  const navigation::NavigationCommand command = navigator_.step(
      gray, t_s, navigation::OdometryPose{odometry.x_m, odometry.y_m, odometry.yaw_rad});

  engine::RunEvent event;
  event.t_s = t_s;
  event.phase = engine::RunPhase::kRepeat;
  event.frame = frame;
  event.key_p = command.previous;
  event.key_n = command.next;
  event.key_nn = command.next_next;
  event.mi_n = command.mi_next;
  event.mi_nn = command.mi_next_next;
  if (!command.localization_mi.empty()) {
    event.kind = engine::RunEventKind::kLocalized;
    event.mi_p = command.localization_mi[static_cast<std::size_t>(command.previous)];
    if (command.relocalized)
      event.detail = "relocalized";
    events_.push_back(event);
    event.detail.clear();
    // localization.csv: the initial localization's scores (a relocalization has its event).
    for (std::size_t k = 0; !command.relocalized && k < command.localization_mi.size(); ++k) {
      const int key = static_cast<int>(k);
      localization_.push_back({key, command.localization_mi[k],
                               key == command.previous ? "P"
                               : key == command.next   ? "N"
                                                       : ""});
    }
  }
  if (command.switched) {
    event.kind = engine::RunEventKind::kSwitch;
    events_.push_back(event);
  }
  const bool lost = command.state == NavigatorState::kLost;
  const auto troubled = [](NavigatorState s) {
    return s == NavigatorState::kLost || s == NavigatorState::kBlind;
  };
  if (command.state != last_state_ && troubled(command.state)) {
    event.kind = lost ? engine::RunEventKind::kLost : engine::RunEventKind::kBlind;
    events_.push_back(event);
  } else if (command.state == NavigatorState::kNavigating && troubled(last_state_)) {
    event.kind = engine::RunEventKind::kRecovered;
    events_.push_back(event);
  }
  last_state_ = command.state;

  engine::NavigationFrame record;
  record.t_s = t_s;
  record.frame = frame;
  record.state = navigation::to_string(command.state);
  record.key_p = command.previous;
  record.key_n = command.next;
  record.key_nn = command.next_next;
  record.mi_n = command.mi_next;
  record.nmi_n = command.nmi_next;
  record.mi_nn = command.mi_next_next;
  record.nmi_nn = command.nmi_next_next;
  record.step_n_rad = command.step_next_rad;
  record.step_nn_rad = command.step_next_next_rad;
  record.v_mps = command.v_mps;
  record.omega_radps = command.omega_radps;
  record.distance_m = command.distance_m;
  record.heading_error_rad = command.heading_error_rad;
  record.blind_m = command.blind_m;
  frames_.push_back(std::move(record));

  engine::ControllerOutput output;
  output.command = {command.v_mps, command.omega_radps};
  output.finished = command.state == NavigatorState::kFinished;
  output.lost = lost;
  return output;
}

}  // namespace minav::cli
