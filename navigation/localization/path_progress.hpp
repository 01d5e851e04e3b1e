#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "navigation/odometry.hpp"

namespace minav::navigation {

/// How the navigator uses the robot's odometry (an addition to the paper, which navigates by
/// appearance alone; practical teach-and-repeat systems index the path by distance driven).
struct ProgressParameters {
  /// Use the odometry when the map has the teach's (KeyImageMap::has_odometry) and the frames
  /// come with the robot's. Off: the paper's navigator.
  bool enabled = true;
  /// The appearance may switch past I_N (or end at the last key image) only once the distance
  /// driven is within this of I_N's taught distance.
  double switch_window_m = 0.15;
  /// The robot has passed I_N, whatever the images say, once the distance driven is past I_NN's
  /// and at least this past I_N's: the target then moves on by odometry. At the last key image:
  /// the run ends when the distance driven passes it by this.
  double pass_margin_m = 0.1;
  /// A frame whose images say nothing (see Navigator) is driven through on the taught headings
  /// and the odometry ("blind"); after this distance without a confident frame the robot stops
  /// ("lost").
  double blind_distance_m = 1.0;
  /// A key image whose own information MI(I_k, I_k) is below this (nats) says next to nothing
  /// (a blank end wall): where I_N and I_NN both do, driving on the odometry is not blind.
  double min_key_information = 0.02;
  /// An appearance heading more than this from the odometry's prediction is a false MI maximum
  /// and is not used. The prediction is a filtered heading (heading_filter_gain) turned by the
  /// odometry: a registration stuck on a false maximum while the robot turns (its step does not
  /// follow the turn) drifts away from it, whereas one frame's jump would be followed at once
  /// by the unfiltered estimate ...
  double heading_gate_rad = 0.05;
  /// ... plus this per metre driven since the last confident frame (odometry drifts).
  double heading_gate_growth_rad_per_m = 0.03;
  /// ... and one more than this from the taught heading at the estimated distance (the repeat
  /// follows the taught path: its heading differs from the taught one by a few degrees).
  double max_heading_deviation_rad = 0.3;
  /// A confident frame moves the filtered heading the gate compares with this fraction of the
  /// way to its measurement (the heading that steers is the measurement itself, as in the paper).
  double heading_filter_gain = 0.05;
  /// A frame is confident only if I_N or I_NN matches it with at least this normalized M̂I (the
  /// paper's ε: below it, a key image says nothing of the current view).
  double confident_nmi = 0.15;
  /// The robot slows to the turn speed when the taught path turns within this distance ahead.
  double turn_lookahead_m = 0.3;
  /// Every this distance driven (more often while the frames are not confident, and on every
  /// frame while lost) the current image is registered coarsely to the whole memory. A key image
  /// more than relocalize_distance_m from the estimated distance that matches confidently and
  /// clearly better than any near it, on checks in a row that agree on the offset (within half
  /// this distance) while the robot drives this distance (one check while lost), means that the
  /// robot is not where the odometry says (it was carried): the navigator runs the initial
  /// localization again and, if its fine registrations confirm it, goes on from there.
  double relocalize_check_m = 1.0;
  double relocalize_distance_m = 0.5;
  /// ... "confidently": the key image elsewhere carries at least half the memory's median
  /// information MI(I_k, I_k) (a view that says little matches many) and matches with at least
  /// this normalized M̂I, coarse on the checks, and fine in the initial localization that confirms
  /// them, normalized by either image's information (the selection's threshold is 0.45: a frame
  /// at a key image's place matches it about that well or better).
  double relocalize_nmi = 0.4;

  /// Throws minav::InputError when a value is out of range.
  void validate() const;
};

/// Where the robot is along the memory by odometry, and which way it faces in the teach's
/// frame: the distance along the taught path grows with the odometry's and is bounded by the
/// key images the appearance switched to; the heading is the appearance's when a frame is
/// confident and the odometry's prediction in between. Copyable state.
class PathProgress {
 public:
  /// `taught`: the teach's odometry at each key image (at least two, distances not decreasing).
  PathProgress(const std::vector<KeyImageOdometry>& taught, const ProgressParameters& parameters);

  /// The taught distance and heading (unwrapped along the memory) of key image k.
  [[nodiscard]] double key_distance_m(std::size_t k) const { return distance_m_.at(k); }
  [[nodiscard]] double key_heading_rad(std::size_t k) const { return heading_rad_.at(k); }

  /// The initial localization put the robot at key image `key`: the distance starts there and
  /// the heading is taken to be the key image's plus `offset_rad` (what its registration says)
  /// until a frame measures it.
  void start(std::size_t key, const OdometryPose& odometry, double offset_rad = 0.0);
  /// Whether start() was called.
  [[nodiscard]] bool started() const { return last_.has_value(); }
  /// A new frame's odometry: the distance grows by the signed distance driven, the predicted
  /// heading by the odometry's turn. `blind`: whether the distance counts as driven blind (not
  /// where the memory itself has nothing to match: the teach saw nothing there either).
  void advance(const OdometryPose& odometry, bool blind = true);

  /// The estimated distance along the taught path.
  [[nodiscard]] double distance_m() const { return s_m_; }
  /// Distance driven since the last confident frame (or since start()).
  [[nodiscard]] double blind_m() const { return blind_m_; }
  /// Distance driven in all (either way), since the construction.
  [[nodiscard]] double travelled_m() const { return travelled_m_; }
  /// Whether a switch past key image `next` is allowed / forced (see ProgressParameters).
  [[nodiscard]] bool may_pass(std::size_t next) const;
  [[nodiscard]] bool must_pass(std::size_t next) const;
  /// After a switch to I_N = `next`: the appearance says the robot is between key images
  /// next - 1 and next; a distance more than the switch window outside that is brought to the
  /// window's edge.
  void on_switch(std::size_t next);

  /// The heading estimate in the teach's frame.
  [[nodiscard]] double heading_rad() const { return heading_rad_now_; }
  /// The filtered heading the gate compares with (see ProgressParameters::heading_gate_rad).
  [[nodiscard]] double predicted_heading_rad() const { return filtered_rad_; }
  /// The first measurements after start() settle the filtered heading: they are only checked
  /// against the taught heading (max_heading_deviation_rad), and the filter is their mean.
  static constexpr int kSettlingMeasurements = 5;
  /// Whether a measured heading agrees with the prediction (see kSettlingMeasurements).
  [[nodiscard]] bool plausible(double heading_rad) const;
  /// A confident frame measured this heading.
  void correct(double heading_rad);

  /// The taught heading and its rate per metre at the estimated distance, and the largest
  /// |rate| within the turn lookahead ahead.
  [[nodiscard]] double reference_heading_rad() const;
  [[nodiscard]] double curvature_per_m() const;
  [[nodiscard]] double curvature_ahead_per_m() const;

 private:
  [[nodiscard]] std::size_t segment_at(double s_m) const;
  [[nodiscard]] double segment_curvature(std::size_t k) const;

  ProgressParameters parameters_;
  std::vector<double> distance_m_;
  std::vector<double> heading_rad_;
  double s_m_ = 0.0;
  double blind_m_ = 0.0;
  double travelled_m_ = 0.0;
  double heading_rad_now_ = 0.0;
  double filtered_rad_ = 0.0;
  int measurements_ = 0;  // confident frames since start()
  std::optional<OdometryPose> last_;
};

}  // namespace minav::navigation
