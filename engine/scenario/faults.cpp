#include "engine/scenario/faults.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace minav::engine {
namespace {

// Faults that act on the camera's frames, by their capture time.
bool is_camera_fault(FaultType type) {
  return type == FaultType::kBlackout || type == FaultType::kOcclusion ||
         type == FaultType::kLightsOff;
}

bool is_timed(FaultType type) {
  return type != FaultType::kKidnap && type != FaultType::kSlip;
}

// The first step at or after time t (as FrameClock counts steps: no accumulated time).
std::int64_t step_at(double t_s, double dt_s) {
  return static_cast<std::int64_t>(std::ceil(t_s / dt_s - 1e-9));
}

std::string fixed(double value, int decimals) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string pose_text(const Pose2D& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.1f deg)", p.x_m, p.y_m,
                p.yaw_rad * 180.0 / std::numbers::pi);
  return text;
}

const char* wheel_name(int wheel) {
  return wheel == 0 ? "left" : "right";
}

// The gray level of an occluding patch at brightness 1 (a dark object close to the lens, lit
// like the scene) and the amplitude of its blotchy texture, gray levels.
constexpr double kPatchGray = 40.0;
constexpr double kPatchTexture = 15.0;
// Width of the patch's blurred edge (out of focus), as a fraction of the image's width.
constexpr double kPatchEdgeFraction = 0.02;

}  // namespace

RepeatFaults::RepeatFaults(const std::vector<FaultConfig>& faults, const PioneerParams& params,
                           std::mt19937_64& rng, const PlacementChecker* placement)
    : faults_(faults),
      params_(params),
      placement_(placement),
      active_(faults.size(), 0),
      done_(faults.size(), 0),
      occluders_(faults.size()),
      dropped_(faults.size(), 0),
      held_for_(faults.size(), 0) {
  bool random = false;
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const FaultConfig& f = faults[i];
    FaultReport report;
    report.index = static_cast<int>(i);
    report.type = f.type;
    if (f.type != FaultType::kSlip)
      report.start_s = f.start_s;
    if (is_timed(f.type))
      report.end_s = f.start_s + f.duration_s;
    reports_.push_back(report);
    random = random || f.type == FaultType::kFrameDrop || f.type == FaultType::kOcclusion;
    keep_previous_ = keep_previous_ || (f.type == FaultType::kBlackout && f.frozen);
  }
  // One draw from the run's generator, only when a fault needs random numbers: a run without
  // them leaves the run's generator as it was.
  if (random)
    rng_.seed(rng());
}

bool RepeatFaults::in_window(const FaultConfig& f, double t_s) const {
  return f.start_s <= t_s && t_s < f.start_s + f.duration_s;
}

bool RepeatFaults::in_step_window(const FaultConfig& f, std::int64_t step) const {
  const double dt = params_.time_step_s;
  return step_at(f.start_s, dt) <= step && step < step_at(f.start_s + f.duration_s, dt);
}

double RepeatFaults::uniform() {
  // 53 random bits: a double in [0, 1) that is the same on every platform.
  return static_cast<double>(rng_() >> 11) * 0x1.0p-53;
}

RunEvent RepeatFaults::event(double t_s, int frame, std::string detail) {
  RunEvent e;
  e.t_s = t_s;
  e.phase = RunPhase::kRepeat;
  e.kind = RunEventKind::kFault;
  e.frame = frame;
  e.detail = std::move(detail);
  return e;
}

void RepeatFaults::begin_capture(CameraFrame& frame) const {
  frame.carries.assign(faults_.size(), 0);
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultConfig& f = faults_[i];
    frame.carries[i] = is_camera_fault(f.type) && in_window(f, frame.t_s);
  }
}

double RepeatFaults::lighting(const CameraFrame& frame, double base) const {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (frame.carries[i] && faults_[i].type == FaultType::kLightsOff)
      return faults_[i].lighting;
  }
  return base;
}

// The patch covers `fraction` of the view as a band along one side (drawn: left, right, top or
// bottom), like an object close to the lens: dark, with a blotchy texture, its inner edge out of
// focus.
void RepeatFaults::start_occluder(std::size_t i, const cv::Size& size) {
  Occluder& o = occluders_[i];
  const double fraction = faults_[i].fraction;
  const int side = std::min(3, static_cast<int>(4.0 * uniform()));
  static const char* const kSides[] = {"left", "right", "top", "bottom"};
  o.side = kSides[side];
  o.alpha.create(size, CV_32F);
  const double ramp = std::max(1.0, kPatchEdgeFraction * size.width);
  for (int y = 0; y < size.height; ++y) {
    float* row = o.alpha.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) {
      // Depth into the patch from its edge, pixels (the edge where the covered fraction ends).
      double depth = 0.0;
      switch (side) {
        case 0:
          depth = fraction * size.width - (x + 0.5);
          break;
        case 1:
          depth = (x + 0.5) - (1.0 - fraction) * size.width;
          break;
        case 2:
          depth = fraction * size.height - (y + 0.5);
          break;
        default:
          depth = (y + 0.5) - (1.0 - fraction) * size.height;
          break;
      }
      row[x] =
          fraction >= 1.0 ? 1.0f : static_cast<float>(std::clamp(depth / ramp + 0.5, 0.0, 1.0));
    }
  }
  // A coarse grid of random levels, smoothly interpolated over the image.
  const int grid_w = 6;
  const int grid_h = std::max(2, static_cast<int>(std::lround(6.0 * size.height / size.width)));
  cv::Mat grid(grid_h, grid_w, CV_32F);
  for (int y = 0; y < grid_h; ++y) {
    for (int x = 0; x < grid_w; ++x)
      grid.at<float>(y, x) =
          static_cast<float>(kPatchGray + kPatchTexture * (2.0 * uniform() - 1.0));
  }
  cv::resize(grid, o.gray, size, 0.0, 0.0, cv::INTER_CUBIC);
  o.ready = true;
}

void RepeatFaults::occlude(const CameraFrame& frame, cv::Mat& image, double brightness) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (!frame.carries[i] || faults_[i].type != FaultType::kOcclusion || faults_[i].fraction <= 0.0)
      continue;
    if (!occluders_[i].ready)
      start_occluder(i, image.size());
    const Occluder& o = occluders_[i];
    cv::Mat scene;
    image.convertTo(scene, CV_32F);
    cv::Mat patch = o.gray * brightness;
    cv::Mat covered = scene.mul(1.0 - o.alpha) + patch.mul(o.alpha);
    covered.convertTo(image, CV_8U);
  }
}

void RepeatFaults::black_out(CameraFrame& frame) {
  int which = -1;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (frame.carries[i] && faults_[i].type == FaultType::kBlackout)
      which = static_cast<int>(i);
  }
  cv::Mat original;
  if (keep_previous_ && which >= 0)
    original = frame.image.clone();
  if (which >= 0) {
    const FaultConfig& f = faults_[static_cast<std::size_t>(which)];
    if (f.frozen) {
      if (!held_for_[static_cast<std::size_t>(which)]) {
        held_ = previous_.empty() ? cv::Mat::zeros(frame.image.size(), frame.image.type())
                                  : previous_.clone();
        held_for_[static_cast<std::size_t>(which)] = 1;
      }
      held_.copyTo(frame.image);
    } else {
      frame.image.setTo(0);
    }
  }
  if (keep_previous_) {
    if (which >= 0)
      previous_ = original;
    else
      frame.image.copyTo(previous_);
  }
}

bool RepeatFaults::deliver(const CameraFrame& frame, double t_s, std::vector<RunEvent>& events) {
  if (faults_.empty())
    return true;
  // The camera's faults: their first frame and their first frame after, as captured.
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultConfig& f = faults_[i];
    if (!is_camera_fault(f.type) || !active_[i] || frame.carries[i])
      continue;
    const bool frozen = f.type == FaultType::kBlackout && f.frozen;
    events.push_back(event(frame.t_s, frame.frame,
                           std::string(to_string(f.type)) + (frozen ? " (frozen) end" : " end")));
    active_[i] = 0;
  }
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultConfig& f = faults_[i];
    if (!is_camera_fault(f.type) || active_[i] || !frame.carries[i])
      continue;
    std::string detail = to_string(f.type);
    if (f.type == FaultType::kBlackout) {
      detail += f.frozen ? " (frozen) start" : " start";
    } else if (f.type == FaultType::kOcclusion) {
      detail += " start: " + fixed(100.0 * f.fraction, 0) + " % of the view from the " +
                (occluders_[i].ready ? occluders_[i].side : "side");
    } else {
      detail += " start: lighting " + fixed(f.lighting, 2);
    }
    events.push_back(event(frame.t_s, frame.frame, detail));
    active_[i] = 1;
  }
  // Frame loss, by the time the frame is due.
  bool lost = false;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultConfig& f = faults_[i];
    if (f.type != FaultType::kFrameDrop)
      continue;
    const bool now = in_window(f, t_s);
    FaultReport& r = reports_[i];
    if (active_[i] && !now) {
      events.push_back(event(t_s, frame.frame,
                             "frame_drop end: " + std::to_string(r.frames_affected) + " of " +
                                 std::to_string(r.frames_in_window) + " frames lost"));
    } else if (!active_[i] && now) {
      events.push_back(
          event(t_s, frame.frame, "frame_drop start: probability " + fixed(f.probability, 2)));
    }
    active_[i] = now;
    if (now) {
      ++r.frames_in_window;
      if (uniform() < f.probability) {
        lost = true;
        ++r.frames_affected;
      }
    }
  }
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultConfig& f = faults_[i];
    FaultReport& r = reports_[i];
    if (is_camera_fault(f.type) && frame.carries[i]) {
      ++r.frames_in_window;
      if (!lost)
        ++r.frames_affected;
    } else if (f.type == FaultType::kWheelTorque && active_[i]) {
      ++r.frames_in_window;
      ++r.frames_affected;
    } else if (f.type == FaultType::kSlip &&
               (slip_[0] == static_cast<int>(i) || slip_[1] == static_cast<int>(i))) {
      ++r.frames_affected;
    } else if (f.type == FaultType::kKidnap && r.applied) {
      ++r.frames_affected;
    }
  }
  return !lost;
}

std::string RepeatFaults::before_step(PhysicsWorld& physics, int frame,
                                      std::vector<RunEvent>& events) {
  if (faults_.empty())
    return "";
  const std::int64_t step = physics.step_count();
  const double t = physics.time_s();
  // Kidnaps: the body is put down elsewhere at rest; the wheels did not turn, so the odometry
  // goes on from where it was.
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultConfig& f = faults_[i];
    if (f.type != FaultType::kKidnap || done_[i] || step < step_at(f.start_s, params_.time_step_s))
      continue;
    done_[i] = 1;
    const Pose2D from = physics.ground_truth_2d();
    const double dyaw = f.dyaw_deg * std::numbers::pi / 180.0;
    Pose2D to{from.x_m + f.dx_m, from.y_m + f.dy_m, from.yaw_rad + dyaw};
    to.yaw_rad = std::remainder(to.yaw_rad, 2.0 * std::numbers::pi);
    FaultReport& r = reports_[i];
    r.put_down = to;
    const std::string problem =
        placement_ != nullptr ? placement_->problem_at(to.x_m, to.y_m, to.yaw_rad) : "";
    if (!problem.empty()) {
      events.push_back(event(
          t, frame,
          "kidnap blocked: the robot cannot be put down at " + pose_text(to) + ": " + problem));
      return "kidnap_blocked";
    }
    physics.move_robot(f.dx_m, f.dy_m, dyaw);
    r.applied = true;
    events.push_back(event(t, frame,
                           "kidnap: moved by (" + fixed(f.dx_m, 3) + ", " + fixed(f.dy_m, 3) +
                               ") m and " + fixed(f.dyaw_deg, 1) + " deg, from " + pose_text(from) +
                               " to " + pose_text(to)));
  }
  // Weak motors: the torque limit of each wheel, from the fault active on it.
  double torque[2] = {1.0, 1.0};
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultConfig& f = faults_[i];
    if (f.type != FaultType::kWheelTorque)
      continue;
    const int wheel = f.wheel == WheelSide::kLeft ? 0 : 1;
    const bool now = in_step_window(f, step);
    if (now && !active_[i]) {
      events.push_back(event(t, frame,
                             std::string("wheel_torque start: ") + wheel_name(wheel) +
                                 " wheel at " + fixed(f.fraction, 2) + " of its torque limit"));
    } else if (!now && active_[i]) {
      events.push_back(
          event(t, frame, std::string("wheel_torque end: ") + wheel_name(wheel) + " wheel"));
    }
    active_[i] = now;
    if (now)
      torque[wheel] = f.fraction;
  }
  if (torque[0] != torque_[0] || torque[1] != torque_[1]) {
    physics.set_wheel_torque_fraction(torque[0], torque[1]);
    torque_[0] = torque[0];
    torque_[1] = torque[1];
  }
  // Slip regions: the friction of each tyre from the first region its contact point is in.
  bool any_slip = false;
  for (const FaultConfig& f : faults_)
    any_slip = any_slip || f.type == FaultType::kSlip;
  if (!any_slip)
    return "";
  const Pose2D base = physics.ground_truth_2d();
  const double half_track = 0.5 * params_.track_m;
  bool changed = false;
  for (int wheel = 0; wheel < 2; ++wheel) {
    const double left = wheel == 0 ? half_track : -half_track;
    const double x = base.x_m - std::sin(base.yaw_rad) * left;
    const double y = base.y_m + std::cos(base.yaw_rad) * left;
    int region = -1;
    for (std::size_t i = 0; i < faults_.size() && region < 0; ++i) {
      const FaultConfig& f = faults_[i];
      if (f.type == FaultType::kSlip && f.region[0].x <= x && x <= f.region[1].x &&
          f.region[0].y <= y && y <= f.region[1].y)
        region = static_cast<int>(i);
    }
    if (region == slip_[wheel])
      continue;
    if (slip_[wheel] >= 0) {
      events.push_back(event(t, frame,
                             std::string("slip leave: ") + wheel_name(wheel) + " wheel leaves " +
                                 "repeat.faults." + std::to_string(slip_[wheel])));
    }
    if (region >= 0) {
      const FaultConfig& f = faults_[static_cast<std::size_t>(region)];
      ++reports_[static_cast<std::size_t>(region)].entries;
      events.push_back(event(t, frame,
                             std::string("slip enter: ") + wheel_name(wheel) + " wheel enters " +
                                 "repeat.faults." + std::to_string(region) + " (friction " +
                                 fixed(f.friction, 2) + ")"));
    }
    slip_[wheel] = region;
    changed = true;
  }
  if (changed) {
    const auto friction = [&](int wheel) {
      return slip_[wheel] >= 0 ? faults_[static_cast<std::size_t>(slip_[wheel])].friction
                               : params_.wheel_friction;
    };
    physics.set_wheel_friction(friction(0), friction(1));
  }
  return "";
}

void RepeatFaults::finish(double t_s, int frame, std::vector<RunEvent>& events) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const FaultConfig& f = faults_[i];
    if (!is_timed(f.type) || !active_[i])
      continue;
    std::string detail = std::string(to_string(f.type)) +
                         (f.type == FaultType::kBlackout && f.frozen ? " (frozen) end" : " end");
    if (f.type == FaultType::kFrameDrop) {
      detail += ": " + std::to_string(reports_[i].frames_affected) + " of " +
                std::to_string(reports_[i].frames_in_window) + " frames lost";
    } else if (f.type == FaultType::kWheelTorque) {
      detail += std::string(": ") + wheel_name(f.wheel == WheelSide::kLeft ? 0 : 1) + " wheel";
    }
    detail += " (the phase ended)";
    events.push_back(event(t_s, frame, detail));
    active_[i] = 0;
  }
}

}  // namespace minav::engine
