#pragma once

namespace minav::navigation {

/// Parameters of the "lost" guard, a safety the paper leaves out: rather than steer blindly, the
/// navigator stops when the images no longer give a usable maximum of MI.
struct LostParameters {
  /// A frame is bad when the better registered normalized MI (to I_N or I_NN) is below this ...
  double nmi_floor = 0.05;
  /// ... or when no ω term has a maximum (H not negative). Lost after this many bad frames in a
  /// row.
  int lost_frames = 3;
  /// Navigation resumes after this many good frames in a row.
  int recover_frames = 2;

  /// Throws minav::InputError when a value is out of range.
  void validate() const;
};

/// Counts bad and good frames and says whether the navigator is lost. Copyable state.
class LostGuard {
 public:
  explicit LostGuard(const LostParameters& parameters);

  /// Feeds one frame; returns whether the navigator is lost after it.
  bool update(bool bad_frame);

  [[nodiscard]] bool lost() const { return lost_; }

 private:
  LostParameters parameters_;
  int bad_count_ = 0;
  int good_count_ = 0;
  bool lost_ = false;
};

}  // namespace minav::navigation
