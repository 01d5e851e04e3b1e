#pragma once

#include <cstddef>
#include <optional>

#include "navigation/memory/image_comparator.hpp"

namespace minav::navigation {

/// Parameters of key-image switching (section II.E) and of the end of the memory.
struct SwitchingParameters {
  /// Both normalized MI values below ε also switch (the paper's second criterion; 0.15).
  double epsilon = 0.15;
  /// The criterion must hold for this many consecutive frames (the paper: I_a and I_a+1).
  int hold_frames = 2;
  /// With I_N the last key image, the robot has arrived when M̂I(I_a, I_N) has fallen this
  /// fraction below its running maximum (it passed the place of the last image) ...
  double end_mi_drop_fraction = 0.03;
  /// ... for hold_frames consecutive frames, or when its normalized value is below ε for as long.
  /// A third switching criterion (an addition to the paper): the robot has passed I_N when
  /// M̂I(I_a, I_N) has fallen this fraction below its maximum since I_N became the target.
  /// Without it a robot that lags in a turn keeps matching I_N's heading better than I_NN's and
  /// drives on past the turn (the MI order never flips). 0 disables it.
  double passed_mi_drop_fraction = 0.05;
  /// The arrival rule only counts a maximum that stands this fraction above the first
  /// M̂I(I_a, I_N) seen after the last key image became the target: the robot has approached
  /// its place and left it. Without it the frame-to-frame jitter of M̂I (a few percent while the
  /// robot is still far from it and its heading swings after the switch) reads as a passed
  /// maximum and ends the memory early (seen in the room scenarios half a metre before the end).
  double end_min_rise_fraction = 0.1;
  /// The same for the passed-maximum switching rule (0: any maximum counts). In the shipped
  /// scenarios it keeps the jitter of a far I_N from skipping key images (corridor_people: 5.0 cm
  /// with it, lost at 42 cm without). Where consecutive key images are only a degree or two
  /// apart and the robot lags in a turn, M̂I(I_a, I_N) may fall without such a rise; the
  /// panorama test of the navigator turns it off for that reason.
  double passed_min_rise_fraction = 0.1;
  /// For the arrival rule, a maximum whose normalized M̂I reached this counts whatever its rise:
  /// the views matched, the robot was at the place (the last key image of a path is often a few
  /// centimetres after the one before, and its M̂I starts near its maximum).
  double end_reached_nmi = 0.9;
  /// With I_N the last key image, the robot has also arrived when M̂I(I_a, I_N) has fallen this
  /// fraction below its maximum (for hold_frames consecutive frames), risen or not: the last key
  /// image became the target at its place, so M̂I only falls from there (a circuit that closes
  /// in a curve, where the selection leaves its last key images a few centimetres apart; without
  /// this rule such a run drove 3 m past the end before M̂I fell below ε). The jitter the rise
  /// rule guards against is a few percent. 0 disables it.
  double end_mi_fall_fraction = 0.2;

  /// Throws minav::InputError when a value is out of range.
  void validate() const;
};

/// What the switching rule decided on one frame.
enum class SwitchDecision {
  kKeep,            ///< I_N stays the target.
  kSwitchMi,        ///< M̂I(I_a, I_NN) > M̂I(I_a, I_N) held: I_N becomes I_P, I_NN becomes I_N.
  kSwitchBothLow,   ///< Both normalized MI below ε held: the same switch.
  kSwitchPassed,    ///< M̂I(I_a, I_N) fell below its maximum (I_N passed): the same switch.
  kSwitchOdometry,  ///< The odometry has driven past I_N (SwitchBounds::must_pass).
  kEnd,             ///< I_N is the last key image and the robot has reached it: stop.
};

/// What the odometry allows on one frame (PathProgress); the default allows anything and forces
/// nothing, the paper's rules alone.
struct SwitchBounds {
  bool may_pass = true;    ///< The appearance may switch past I_N (or end at the last one).
  bool must_pass = false;  ///< Past I_N by odometry: switch (or end) whatever the images say.
};

/// Key-image switching along the memory (section II.E): holds (I_P, I_N) and applies, once per
/// frame, the criteria on the coarse registrations of I_a to I_N and I_NN. Copyable state.
///
/// One addition to the paper: the ε criterion alone cannot fire twice in a row. After a switch on
/// "both low", another one needs a frame where the better of the two normalized MI values
/// reaches ε again; otherwise a robot that sees nothing (camera covered, blank wall) would skip
/// through the whole memory, two frames per key image.
class KeyImageSwitcher {
 public:
  KeyImageSwitcher(const SwitchingParameters& parameters, std::size_t key_count,
                   std::size_t previous);

  [[nodiscard]] std::size_t previous() const { return previous_; }
  [[nodiscard]] std::size_t next() const { return previous_ + 1; }
  /// I_NN, absent when I_N is the last key image.
  [[nodiscard]] std::optional<std::size_t> next_next() const;

  /// Applies the rules to this frame's registrations: to I_N, and to I_NN when it exists
  /// (ignored otherwise), within the odometry's bounds. Updates (I_P, I_N) on a switch.
  SwitchDecision update(const Comparison& to_next, const std::optional<Comparison>& to_next_next,
                        const SwitchBounds& bounds = {});

  /// Forgets the partial evidence (consecutive-frame counts, running maximum), e.g. after the
  /// navigator was lost.
  void reset_evidence();

 private:
  // Follows M̂I(I_a, I_N): true when it has fallen drop_fraction below a maximum that rose at
  // least min_rise_fraction above its first value.
  bool track_peak(const Comparison& c, double drop_fraction, double min_rise_fraction,
                  double reached_nmi);

  SwitchingParameters parameters_;
  std::size_t key_count_ = 0;
  std::size_t previous_ = 0;
  int switch_count_ = 0;        // consecutive frames meeting a switching criterion
  int end_count_ = 0;           // consecutive frames meeting the arrival criterion
  double next_peak_mi_ = 0.0;   // maximum of M̂I(I_a, I_N) since I_N became the target
  double next_peak_nmi_ = 0.0;  // its normalized value
  double next_start_mi_ = 0.0;  // the first finite M̂I(I_a, I_N) since then (0 = none yet)
  bool blind_switch_armed_ = true;
};

}  // namespace minav::navigation
