#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "engine/physics/odometry.hpp"
#include "engine/scenario/drift.hpp"
#include "engine/scenario/frame_stats.hpp"
#include "engine/scenario/scenario.hpp"
#include "engine/scenario/teach_driver.hpp"

namespace minav::engine {

/// The phases of a run.
enum class RunPhase { kTeach, kMapping, kRepeat };
[[nodiscard]] const char* to_string(RunPhase phase);

/// Simulated and wall-clock time spent in one phase (mapping is offline: no simulated time).
struct PhaseTiming {
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  /// sim / wall; NaN (null in JSON) when either is zero.
  [[nodiscard]] double real_time_factor() const {
    return sim_time_s > 0.0 && wall_time_s > 0.0 ? sim_time_s / wall_time_s
                                                 : std::numeric_limits<double>::quiet_NaN();
  }
};

/// Wall-clock time spent in each part of a phase's loop (for profiling; never part of a result
/// that must be reproducible).
struct PhaseProfile {
  double physics_s = 0.0;  ///< Bullet steps, walkers, command shaping.
  double render_s = 0.0;   ///< Rendering and readback.
  double client_s = 0.0;   ///< The sink (mapping) or the controller (navigation).
  double setup_s = 0.0;    ///< Loading the world, creating the GL context and uploading.
};

/// What one fault did during a repeat (metrics.json "faults").
struct FaultReport {
  int index = 0;  ///< Its index in repeat.faults.
  FaultType type = FaultType::kBlackout;
  double start_s = std::numeric_limits<double>::quiet_NaN();  ///< NaN for slip.
  double end_s = std::numeric_limits<double>::quiet_NaN();    ///< NaN for slip and kidnap.
  /// Camera frames in the fault's interval (timed faults): by their capture time for the
  /// camera's faults, by the time they were due at the controller for frame_drop and
  /// wheel_torque.
  int frames_in_window = 0;
  /// The frames it acted on: the frames the controller received carrying it (blackout,
  /// occlusion, lights_off), the frames lost (frame_drop), the camera frames taken while it
  /// acted on a wheel (slip, wheel_torque), the camera frames after it (kidnap).
  int frames_affected = 0;
  int entries = 0;       ///< slip: how many times a drive wheel entered the region.
  bool applied = false;  ///< kidnap: whether the robot was moved.
  Pose2D put_down;       ///< kidnap: where the base was put down (applied or blocked).
};

/// Everything metrics.json reports about a run.
struct RunMetrics {
  std::string scenario;  ///< Scenario name.
  std::uint64_t seed = 0;
  bool passed = false;                ///< judge_run(...).passed
  std::vector<std::string> failures;  ///< judge_run(...).failures
  std::string end_reason;             ///< finished | timeout | collision | lost
  bool reached_end = false;
  DriftStats lateral_drift;
  int key_images = 0;
  int teach_frames = 0;
  int repeat_frames = 0;
  PhaseTiming teach;
  PhaseTiming mapping;
  PhaseTiming repeat;
  PhaseProfile teach_profile;  ///< Where the teach phase's wall time went (client: mapping).
  /// Wall time of the mapping thread, which runs alongside the teach loop.
  double mapping_thread_s = 0.0;
  PhaseProfile repeat_profile;  ///< Where the repeat phase's wall time went (client: navigation).
  /// Wall time of the whole run, from reading the scenario to writing the outputs (the plots
  /// excepted); 0: the sum of the phases.
  double run_wall_time_s = 0.0;
  /// CPU time of the process over the same span, all threads (user + system): steadier than the
  /// wall time on a shared machine. 0: not measured.
  double run_cpu_time_s = 0.0;
  int collisions = 0;
  int lost_frames = 0;
  FrameStats teach_images;          ///< What the teach's camera frames were like.
  FrameStats repeat_images;         ///< The same for the repeat's.
  PassConfig thresholds;            ///< The pass block used.
  std::vector<FaultReport> faults;  ///< What each of repeat.faults did (none: no "faults" key).
};

/// metrics.json as text (2-space indented JSON object, keys in the documented order).
[[nodiscard]] std::string metrics_json_text(const RunMetrics& metrics);
/// Writes metrics.json. Throws minav::InputError naming the file when it cannot be written.
void write_metrics_json(const std::filesystem::path& file, const RunMetrics& metrics);

/// What happened, for events.csv.
enum class RunEventKind {
  kKeyImage,   ///< mapping: key image key_n selected (detail: first | mi | shift | last)
  kLocalized,  ///< repeat: initial localization chose key_p, key_n (mi_p, mi_n: their MI)
  kSwitch,     ///< repeat: switched; the new key_p, key_n, key_nn (detail: the criterion)
  kLost,       ///< repeat: the navigator reports being lost
  kBlind,      ///< repeat: the images say nothing; driving on the taught headings and odometry
  kRecovered,  ///< repeat: navigating again after being blind or lost
  kCollision,  ///< teach or repeat: the robot touched something (detail: what)
  kEnd,        ///< end of a phase (detail: finished | timeout | collision | lost)
  kWarning,    ///< the run may not mean what it should (detail: what was seen, likely causes)
  kFault,      ///< repeat: a fault's start and end (detail: "<type> start[: ...]", "<type>
               ///< end[: ...]"; "kidnap: ...", "kidnap blocked: ..."; "slip enter: ...", "slip
               ///< leave: ..."), see docs/faults.md
};
[[nodiscard]] const char* to_string(RunEventKind kind);

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

/// One line of events.csv. Key-image indices are -1 and MI values NaN where not applicable
/// (written as empty cells).
struct RunEvent {
  double t_s = 0.0;  ///< Simulated time within the phase.
  RunPhase phase = RunPhase::kRepeat;
  RunEventKind kind = RunEventKind::kEnd;
  int frame = -1;  ///< Camera frame index within the phase.
  int key_p = -1;
  int key_n = -1;
  int key_nn = -1;
  double mi_p = kNoValue;   ///< MI(I_a, I_P) (or, for key_image, MI with the previous key image)
  double mi_n = kNoValue;   ///< MI(I_a, I_N)
  double mi_nn = kNoValue;  ///< MI(I_a, I_NN)
  std::string detail;
};

/// One key image of the memory (keyimages.csv).
struct KeyImageRecord {
  int index = 0;  ///< Key-image index in the memory (0 = first).
  int frame = 0;  ///< Teach frame it was taken from.
  double t_s = 0.0;
  Pose2D pose;        ///< Ground-truth robot pose at that frame.
  std::string image;  ///< PNG path relative to the run folder (keyimages/0000.png).
};

/// The MI of the first repeat image with one key image (localization.csv).
struct LocalizationScore {
  int key_image = 0;
  double mi = 0.0;
  std::string role;  ///< "P", "N" or "" (the chosen I_P and I_N).
};

/// What the navigator decided on one repeat camera frame (navigation.csv).
struct NavigationFrame {
  double t_s = 0.0;
  int frame = 0;
  std::string state;  ///< "localizing", "navigating", "blind", "lost" or "finished".
  int key_p = -1;
  int key_n = -1;
  int key_nn = -1;
  double mi_n = kNoValue;  ///< Registered MI(I_a, I_N), nats.
  double nmi_n = kNoValue;
  double mi_nn = kNoValue;
  double nmi_nn = kNoValue;
  double step_n_rad = kNoValue;   ///< Heading step toward the MI maximum of I_N (eq. 26).
  double step_nn_rad = kNoValue;  ///< ... of I_NN.
  double v_mps = 0.0;             ///< Commanded forward velocity.
  double omega_radps = 0.0;
  /// With odometry: the estimated distance along the taught path, the heading error to the
  /// taught heading there (rad, positive = the path is to the left) and the distance driven
  /// since the last confident frame; empty without.
  double distance_m = kNoValue;
  double heading_error_rad = kNoValue;
  double blind_m = kNoValue;
};

/// A walker's ground-truth position during the repeat (walkers.csv).
struct WalkerSample {
  double t_s = 0.0;
  int walker = 0;  ///< Index in repeat.walkers.
  double x_m = 0.0;
  double y_m = 0.0;
};

// CSV writers: a header line, then one line per record; numbers as the shortest text that
// reads back exactly (deterministic bytes). Each throws minav::InputError naming the file when
// it cannot be written.

/// events.csv: t_s,phase,event,frame,key_p,key_n,key_nn,mi_p,mi_n,mi_nn,detail
void write_events_csv(const std::filesystem::path& file, const std::vector<RunEvent>& events);
/// keyimages.csv: index,frame,t_s,x_m,y_m,yaw_rad,image
void write_keyimages_csv(const std::filesystem::path& file,
                         const std::vector<KeyImageRecord>& key_images);
/// localization.csv: key_image,mi,role
void write_localization_csv(const std::filesystem::path& file,
                            const std::vector<LocalizationScore>& scores);
/// navigation.csv: t_s,frame,state,key_p,key_n,key_nn,mi_n,nmi_n,mi_nn,nmi_nn,step_n_rad,
/// step_nn_rad,v_mps,omega_radps
void write_navigation_csv(const std::filesystem::path& file,
                          const std::vector<NavigationFrame>& frames);
/// walkers.csv: t_s,walker,x_m,y_m
void write_walkers_csv(const std::filesystem::path& file, const std::vector<WalkerSample>& samples);
/// drift.csv: t_s,travelled_m,along_m,lateral_m (the samples of score_lateral_drift)
void write_drift_csv(const std::filesystem::path& file, const std::vector<DriftSample>& samples);

}  // namespace minav::engine
