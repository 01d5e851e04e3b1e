#include "navigation/localization/path_progress.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/error.hpp"

namespace minav::navigation {
namespace {

double wrap(double angle_rad) {
  return std::remainder(angle_rad, 2.0 * std::numbers::pi);
}

}  // namespace

void ProgressParameters::validate() const {
  for (const auto& [value, key] :
       {std::pair{switch_window_m, "switch_window_m"}, std::pair{pass_margin_m, "pass_margin_m"},
        std::pair{blind_distance_m, "blind_distance_m"},
        std::pair{heading_gate_rad, "heading_gate_rad"},
        std::pair{heading_gate_growth_rad_per_m, "heading_gate_growth_rad_per_m"},
        std::pair{turn_lookahead_m, "turn_lookahead_m"},
        std::pair{max_heading_deviation_rad, "max_heading_deviation_rad"},
        std::pair{min_key_information, "min_key_information"},
        std::pair{relocalize_check_m, "relocalize_check_m"},
        std::pair{relocalize_distance_m, "relocalize_distance_m"}}) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      throw InputError(std::string("progress.") + key + ": expected a finite value >= 0, got " +
                       std::to_string(value));
    }
  }
  for (const auto& [value, key] :
       {std::pair{heading_filter_gain, "heading_filter_gain"},
        std::pair{confident_nmi, "confident_nmi"}, std::pair{relocalize_nmi, "relocalize_nmi"}}) {
    if (!(value > 0.0 && value <= 1.0)) {
      throw InputError(std::string("progress.") + key + ": expected a value in (0, 1], got " +
                       std::to_string(value));
    }
  }
  if (!(heading_gate_rad > 0.0))
    throw InputError("progress.heading_gate_rad: expected a positive value");
}

PathProgress::PathProgress(const std::vector<KeyImageOdometry>& taught,
                           const ProgressParameters& parameters)
    : parameters_(parameters) {
  parameters_.validate();
  if (taught.size() < 2)
    throw std::invalid_argument("PathProgress: needs at least two key images");
  double heading = taught.front().pose.yaw_rad;
  for (std::size_t k = 0; k < taught.size(); ++k) {
    if (k > 0) {
      if (taught[k].distance_m < taught[k - 1].distance_m)
        throw std::invalid_argument("PathProgress: key image distances decrease");
      heading += wrap(taught[k].pose.yaw_rad - taught[k - 1].pose.yaw_rad);
    }
    distance_m_.push_back(taught[k].distance_m);
    heading_rad_.push_back(heading);
  }
}

void PathProgress::start(std::size_t key, const OdometryPose& odometry, double offset_rad) {
  s_m_ = distance_m_.at(key);
  heading_rad_now_ = heading_rad_.at(key) + offset_rad;
  filtered_rad_ = heading_rad_now_;
  blind_m_ = 0.0;
  measurements_ = 0;
  last_ = odometry;
}

void PathProgress::advance(const OdometryPose& odometry, bool blind) {
  if (!last_)
    throw std::logic_error("PathProgress: advance before start");
  const double dx = odometry.x_m - last_->x_m;
  const double dy = odometry.y_m - last_->y_m;
  const double turned = wrap(odometry.yaw_rad - last_->yaw_rad);
  // Signed along the mean heading of the step: a robot that backs up loses distance.
  const double mean_yaw = last_->yaw_rad + 0.5 * turned;
  const double ds = dx * std::cos(mean_yaw) + dy * std::sin(mean_yaw);
  s_m_ += ds;
  travelled_m_ += std::abs(ds);
  if (blind)
    blind_m_ += std::abs(ds);
  heading_rad_now_ += turned;
  filtered_rad_ += turned;
  last_ = odometry;
}

bool PathProgress::may_pass(std::size_t next) const {
  return s_m_ >= distance_m_.at(next) - parameters_.switch_window_m;
}

bool PathProgress::must_pass(std::size_t next) const {
  const double beyond = distance_m_.at(next) + parameters_.pass_margin_m;
  const double after = next + 1 < distance_m_.size() ? distance_m_[next + 1] : beyond;
  return s_m_ > std::max(beyond, after);
}

void PathProgress::on_switch(std::size_t next) {
  // The switch says the robot is between key image next - 1 and next, within what the crossing of
  // their MI can tell: where it crosses depends on the views, not only on the distance (on sparse
  // key images it can come before I_N's place; on dense ones, in a turn, after it), and the
  // odometry's distance is the better one within that.
  const double window = parameters_.switch_window_m;
  const double before = next > 0 ? distance_m_.at(next - 1) : distance_m_.at(next);
  s_m_ = std::clamp(s_m_, before - window, distance_m_.at(next) + window);
}

bool PathProgress::plausible(double heading_rad) const {
  if (std::abs(heading_rad - reference_heading_rad()) > parameters_.max_heading_deviation_rad)
    return false;
  if (measurements_ < kSettlingMeasurements)
    return true;
  const double gate =
      parameters_.heading_gate_rad + parameters_.heading_gate_growth_rad_per_m * blind_m_;
  return std::abs(heading_rad - filtered_rad_) <= gate;
}

void PathProgress::correct(double heading_rad) {
  // The filter starts as the mean of its first measurements (gain 1/n), then forgets at its gain.
  ++measurements_;
  const double gain =
      std::max(parameters_.heading_filter_gain, 1.0 / static_cast<double>(measurements_));
  heading_rad_now_ = heading_rad;
  filtered_rad_ += gain * (heading_rad - filtered_rad_);
  blind_m_ = 0.0;
}

std::size_t PathProgress::segment_at(double s_m) const {
  // The segment [k, k + 1] holding s (the first or the last one outside the path).
  const auto it = std::upper_bound(distance_m_.begin(), distance_m_.end(), s_m);
  const std::size_t upper = static_cast<std::size_t>(it - distance_m_.begin());
  return std::clamp<std::size_t>(upper == 0 ? 0 : upper - 1, 0, distance_m_.size() - 2);
}

double PathProgress::segment_curvature(std::size_t k) const {
  const double ds = distance_m_[k + 1] - distance_m_[k];
  return ds > 1e-6 ? (heading_rad_[k + 1] - heading_rad_[k]) / ds : 0.0;
}

double PathProgress::reference_heading_rad() const {
  const std::size_t k = segment_at(s_m_);
  const double ds = distance_m_[k + 1] - distance_m_[k];
  const double u = ds > 1e-6 ? std::clamp((s_m_ - distance_m_[k]) / ds, 0.0, 1.0)
                             : (s_m_ >= distance_m_[k + 1] ? 1.0 : 0.0);
  return heading_rad_[k] + u * (heading_rad_[k + 1] - heading_rad_[k]);
}

double PathProgress::curvature_per_m() const {
  if (s_m_ < distance_m_.front() || s_m_ > distance_m_.back())
    return 0.0;
  return segment_curvature(segment_at(s_m_));
}

double PathProgress::curvature_ahead_per_m() const {
  double most = 0.0;
  const double end = s_m_ + parameters_.turn_lookahead_m;
  for (std::size_t k = segment_at(std::max(s_m_, distance_m_.front()));
       k + 1 < distance_m_.size() && distance_m_[k] <= end; ++k) {
    most = std::max(most, std::abs(segment_curvature(k)));
  }
  return most;
}

}  // namespace minav::navigation
