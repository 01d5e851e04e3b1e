// The repeat loop with scripted controllers: when a command takes effect
// (repeat.command_delay_frames) and how the phase ends.
#include "engine/scenario/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "engine/scenario/scenario_io.hpp"

namespace {

using namespace minav::engine;

// The room at a small camera: the loop, not the images, is under test.
Scenario room_scenario(int delay_frames, const std::string& faults = "[]") {
  const std::string text = std::string("name: loop\nworld: ") + MINAV_SOURCE_DIR +
                           "/worlds/room/room.glb\n"
                           "camera: {width: 64, height: 48}\n"
                           "teach: {waypoints: [[1.0, 3.0], [4.0, 3.0]]}\n"
                           "repeat:\n"
                           "  start: {x: 1.0, y: 3.0, yaw_deg: 0}\n"
                           "  camera_rate_hz: 5\n"
                           "  timeout_s: 30\n"
                           "  lost_timeout_s: 1.0\n"
                           "  command_delay_frames: " +
                           std::to_string(delay_frames) + "\n  faults: " + faults + "\n";
  return parse_scenario(text, "loop.yaml", MINAV_SOURCE_DIR);
}

// What the script says for a frame: forward, a turn from frame 3, lost on frames 5 and 6, the
// goal at frame `finish` (none when negative).
ControllerOutput script(int frame, int finish) {
  ControllerOutput out;
  out.command = {0.2, frame >= 3 ? 0.8 : 0.0};
  out.lost = frame == 5 || frame == 6;
  out.finished = frame == finish;
  return out;
}

class ScriptedController : public RepeatController {
 public:
  explicit ScriptedController(int finish, int shift = 0) : finish_(finish), shift_(shift) {}
  ControllerOutput on_frame(int frame, double t_s, const cv::Mat& gray, const Pose2D&) override {
    frames.push_back(frame);
    times.push_back(t_s);
    EXPECT_EQ(gray.cols, 64);
    EXPECT_EQ(gray.rows, 48);
    // Shifted: frame k answers what frame k - shift would have, and stands still before.
    if (frame < shift_)
      return ControllerOutput{};
    return script(frame - shift_, finish_);
  }
  std::vector<int> frames;
  std::vector<double> times;

 private:
  int finish_;
  int shift_;
};

PhaseResult repeat_with(const Scenario& scenario, RepeatController& controller) {
  std::mt19937_64 rng(scenario.seed);
  return run_repeat(scenario, controller, rng);
}

TEST(RepeatLoop, ADelayedCommandTakesEffectFramesLater) {
  // A delay of N frames drives the robot exactly as a controller without delay that answers each
  // frame with the command of N frames before: the same poses at the same times, bit for bit.
  for (const int delay : {1, 2}) {
    SCOPED_TRACE("delay " + std::to_string(delay));
    ScriptedController delayed(/*finish=*/9);
    const PhaseResult a = repeat_with(room_scenario(delay), delayed);
    ScriptedController shifted(/*finish=*/9, /*shift=*/delay);
    const PhaseResult b = repeat_with(room_scenario(0), shifted);

    EXPECT_EQ(a.end_reason, "finished");
    EXPECT_EQ(b.end_reason, "finished");
    ASSERT_EQ(a.ground_truth.size(), b.ground_truth.size());
    ASSERT_GT(a.ground_truth.size(), 10u);
    for (std::size_t i = 0; i < a.ground_truth.size(); ++i) {
      EXPECT_EQ(a.ground_truth[i].t_s, b.ground_truth[i].t_s) << i;
      EXPECT_EQ(a.ground_truth[i].position_m, b.ground_truth[i].position_m) << i;
      EXPECT_EQ(a.ground_truth[i].orientation.coeffs(), b.ground_truth[i].orientation.coeffs())
          << i;
    }
    // The goal seen on frame 9 stops the robot when frame 9 + delay is captured; the delayed
    // controller saw the frames before that one, in order, at the camera's times.
    EXPECT_NEAR(a.timing.sim_time_s, 0.2 * (9 + delay), 1e-9);
    ASSERT_EQ(delayed.frames.size(), static_cast<std::size_t>(9 + delay));
    for (std::size_t k = 0; k < delayed.frames.size(); ++k) {
      EXPECT_EQ(delayed.frames[k], static_cast<int>(k));
      EXPECT_NEAR(delayed.times[k], 0.2 * static_cast<double>(k), 1e-9);
    }
    EXPECT_EQ(a.frames, 9 + delay);
    EXPECT_EQ(a.lost_frames, 2);
  }
}

TEST(RepeatLoop, WithoutDelayTheCommandActsFromItsFrame) {
  // The robot stands still until frame 0's command; with a delay it waits one camera period.
  ScriptedController now(/*finish=*/4);
  const PhaseResult a = repeat_with(room_scenario(0), now);
  ScriptedController later(/*finish=*/4);
  const PhaseResult b = repeat_with(room_scenario(1), later);
  const auto x_at = [](const PhaseResult& r, double t) {
    for (const StampedPose& p : r.ground_truth) {
      if (p.t_s >= t - 1e-9)
        return p.position_m.x();
    }
    return r.ground_truth.back().position_m.x();
  };
  const double x0 = x_at(a, 0.0);
  EXPECT_GT(x_at(a, 0.15) - x0, 1e-3);            // moving before frame 1
  EXPECT_LT(std::abs(x_at(b, 0.15) - x0), 1e-4);  // parked until frame 1
  EXPECT_GT(x_at(b, 0.35) - x0, 1e-3);
  EXPECT_NEAR(a.timing.sim_time_s, 0.8, 1e-9);  // the goal on frame 4 ends at once
  EXPECT_NEAR(b.timing.sim_time_s, 1.0, 1e-9);  // ... or when frame 5 is captured
}

TEST(RepeatLoop, LostForTooLongEndsTheRunWithTheDelay) {
  // Lost on frames 5 and 6 only: with lost_timeout_s = 1.0 the run goes on. A controller lost
  // from frame 5 on ends it once it has been lost for a second of capture time, plus the delay.
  class LostController : public RepeatController {
   public:
    ControllerOutput on_frame(int frame, double, const cv::Mat&, const Pose2D&) override {
      ControllerOutput out;
      out.command = {0.1, 0.0};
      out.lost = frame >= 5;
      return out;
    }
  };
  LostController zero, one;
  const PhaseResult a = repeat_with(room_scenario(0), zero);
  const PhaseResult b = repeat_with(room_scenario(1), one);
  EXPECT_EQ(a.end_reason, "lost");
  EXPECT_EQ(b.end_reason, "lost");
  EXPECT_NEAR(a.timing.sim_time_s, 2.0, 1e-9);  // frame 10 (t = 2.0) is 1 s after frame 5
  EXPECT_NEAR(b.timing.sim_time_s, 2.2, 1e-9);  // its verdict acts on frame 11
  EXPECT_EQ(a.lost_frames, 6);
  EXPECT_EQ(b.lost_frames, 6);
}

// Keeps a copy of every frame it receives; drives as the script says, whatever it sees.
class RecordingController : public RepeatController {
 public:
  ControllerOutput on_frame(int frame, double, const cv::Mat& gray, const Pose2D&) override {
    images.push_back(gray.clone());
    return script(frame, /*finish=*/9);
  }
  std::vector<cv::Mat> images;
};

bool same_image(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

std::vector<RunEvent> fault_events(const PhaseResult& r) {
  std::vector<RunEvent> events;
  for (const RunEvent& e : r.events) {
    if (e.kind == RunEventKind::kFault)
      events.push_back(e);
  }
  return events;
}

TEST(RepeatFaults, ABlackoutHandsBlackFramesInItsInterval) {
  // Frames every 0.2 s: a blackout over [0.5, 1.1) s covers frames 3, 4 and 5. The script drives
  // the same whatever the controller sees, so the other frames are those of a run without it.
  RecordingController clean, faulty;
  const PhaseResult a = repeat_with(room_scenario(0), clean);
  const PhaseResult b =
      repeat_with(room_scenario(0, "[{type: blackout, start_s: 0.5, duration_s: 0.6}]"), faulty);
  ASSERT_EQ(clean.images.size(), 10u);
  ASSERT_EQ(faulty.images.size(), 10u);
  for (std::size_t k = 0; k < faulty.images.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    ASSERT_EQ(faulty.images[k].size(), cv::Size(64, 48));
    if (k >= 3 && k <= 5) {
      EXPECT_EQ(cv::countNonZero(faulty.images[k]), 0);
    } else {
      EXPECT_GT(cv::countNonZero(faulty.images[k]), 0);
      EXPECT_TRUE(same_image(faulty.images[k], clean.images[k]));
    }
  }
  // The frame statistics are those of what the controller received.
  EXPECT_LT(a.images.black_sum, 0.5);
  EXPECT_NEAR(b.images.black_sum - a.images.black_sum, 3.0, 0.5);
  // events.csv shows the interval: its first frame and the first frame after it.
  EXPECT_TRUE(fault_events(a).empty());
  const std::vector<RunEvent> events = fault_events(b);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].frame, 3);
  EXPECT_NEAR(events[0].t_s, 0.6, 1e-9);
  EXPECT_EQ(events[0].detail, "blackout start");
  EXPECT_EQ(events[1].frame, 6);
  EXPECT_NEAR(events[1].t_s, 1.2, 1e-9);
  EXPECT_EQ(events[1].detail, "blackout end");
  EXPECT_EQ(std::string(to_string(events[0].kind)), "fault");
  // The trajectory is the clean run's, bit for bit.
  ASSERT_EQ(a.ground_truth.size(), b.ground_truth.size());
  for (std::size_t i = 0; i < a.ground_truth.size(); ++i)
    EXPECT_EQ(a.ground_truth[i].position_m, b.ground_truth[i].position_m) << i;
}

TEST(RepeatFaults, AFrozenBlackoutRepeatsTheFrameBeforeIt) {
  // Frozen over [0.5, 1.1) s: frames 3 to 5 are frame 2 again. One from the start has no frame
  // before it and is black.
  RecordingController clean, frozen;
  (void)repeat_with(room_scenario(0), clean);
  const PhaseResult b =
      repeat_with(room_scenario(0,
                                "[{type: blackout, start_s: 0, duration_s: 0.1, frozen: true}, "
                                "{type: blackout, start_s: 0.5, duration_s: 0.6, frozen: true}]"),
                  frozen);
  ASSERT_EQ(clean.images.size(), 10u);
  ASSERT_EQ(frozen.images.size(), 10u);
  EXPECT_EQ(cv::countNonZero(frozen.images[0]), 0);
  for (std::size_t k = 1; k < frozen.images.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const std::size_t expected = k >= 3 && k <= 5 ? 2 : k;
    EXPECT_TRUE(same_image(frozen.images[k], clean.images[expected]));
  }
  EXPECT_FALSE(same_image(clean.images[2], clean.images[4]));  // the robot moved meanwhile
  const std::vector<RunEvent> events = fault_events(b);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].frame, 0);
  EXPECT_EQ(events[0].detail, "blackout (frozen) start");
  EXPECT_EQ(events[1].frame, 1);
  EXPECT_EQ(events[1].detail, "blackout (frozen) end");
  EXPECT_EQ(events[2].frame, 3);
  EXPECT_EQ(events[3].frame, 6);
}

// The room with camera fields and faults of its own (frames every 0.2 s, 64 x 48).
Scenario room_with(const std::string& camera, const std::string& faults) {
  const std::string text = std::string("name: loop\nworld: ") + MINAV_SOURCE_DIR +
                           "/worlds/room/room.glb\n"
                           "camera: {width: 64, height: 48" +
                           camera +
                           "}\n"
                           "teach: {waypoints: [[1.0, 3.0], [4.0, 3.0]]}\n"
                           "repeat:\n"
                           "  start: {x: 1.0, y: 3.0, yaw_deg: 0}\n"
                           "  camera_rate_hz: 5\n"
                           "  timeout_s: 30\n"
                           "  lost_timeout_s: 1.0\n"
                           "  faults: " +
                           faults + "\n";
  return parse_scenario(text, "loop.yaml", MINAV_SOURCE_DIR);
}

TEST(RepeatCamera, WithLatencyTheControllerGetsTheImageCapturedBefore) {
  // 0.4 s of latency at 5 Hz: frame k carries what frame k - 2 showed without latency (the
  // script drives the same whatever it sees); the first two carry the robot at rest at its
  // start.
  RecordingController clean, late;
  const PhaseResult a = repeat_with(room_with("", "[]"), clean);
  const PhaseResult b = repeat_with(room_with(", latency_s: 0.4", "[]"), late);
  ASSERT_EQ(clean.images.size(), 10u);
  ASSERT_EQ(late.images.size(), 10u);
  for (std::size_t k = 0; k < late.images.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_TRUE(same_image(late.images[k], clean.images[k < 2 ? 0 : k - 2]));
  }
  EXPECT_FALSE(same_image(clean.images[2], clean.images[4]));
  ASSERT_EQ(a.ground_truth.size(), b.ground_truth.size());
  for (std::size_t i = 0; i < a.ground_truth.size(); ++i)
    EXPECT_EQ(a.ground_truth[i].position_m, b.ground_truth[i].position_m) << i;
}

TEST(RepeatFaults, ALostFrameNeverReachesTheController) {
  // Every frame captured in [0.5, 1.1) s is lost: frames 3, 4 and 5. The controller is called
  // for the others, with their camera frame numbers; its command of frame 2 holds meanwhile.
  ScriptedController clean(/*finish=*/9), dropping(/*finish=*/9);
  const PhaseResult a = repeat_with(room_scenario(0), clean);
  const PhaseResult b = repeat_with(
      room_scenario(0, "[{type: frame_drop, start_s: 0.5, duration_s: 0.6, probability: 1}]"),
      dropping);
  EXPECT_EQ(dropping.frames, std::vector<int>({0, 1, 2, 6, 7, 8, 9}));
  EXPECT_EQ(b.frames, 10);
  EXPECT_EQ(b.images.frames, 7);
  EXPECT_EQ(b.end_reason, "finished");
  // The turn commanded from frame 3 on starts at frame 6 instead: a different path.
  EXPECT_NE(a.ground_truth.back().position_m, b.ground_truth.back().position_m);
  const std::vector<RunEvent> events = fault_events(b);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].detail, "frame_drop start: probability 1.00");
  EXPECT_EQ(events[0].frame, 3);
  EXPECT_EQ(events[1].detail, "frame_drop end: 3 of 3 frames lost");
  EXPECT_EQ(events[1].frame, 6);
  ASSERT_EQ(b.faults.size(), 1u);
  EXPECT_EQ(b.faults[0].frames_affected, 3);
}

// Everything a repeat hands on and records, for comparing two runs bit for bit.
struct RepeatRecord {
  PhaseResult result;
  std::vector<cv::Mat> images;
};

RepeatRecord record(const Scenario& scenario) {
  RecordingController controller;
  RepeatRecord r{repeat_with(scenario, controller), {}};
  r.images = std::move(controller.images);
  return r;
}

void expect_same_run(const RepeatRecord& a, const RepeatRecord& b) {
  ASSERT_EQ(a.images.size(), b.images.size());
  for (std::size_t k = 0; k < a.images.size(); ++k)
    EXPECT_TRUE(same_image(a.images[k], b.images[k])) << "frame " << k;
  ASSERT_EQ(a.result.ground_truth.size(), b.result.ground_truth.size());
  for (std::size_t i = 0; i < a.result.ground_truth.size(); ++i) {
    EXPECT_EQ(a.result.ground_truth[i].position_m, b.result.ground_truth[i].position_m) << i;
    EXPECT_EQ(a.result.odometry[i].position_m, b.result.odometry[i].position_m) << i;
  }
  ASSERT_EQ(a.result.events.size(), b.result.events.size());
  for (std::size_t i = 0; i < a.result.events.size(); ++i) {
    EXPECT_EQ(a.result.events[i].t_s, b.result.events[i].t_s) << i;
    EXPECT_EQ(a.result.events[i].detail, b.result.events[i].detail) << i;
  }
}

TEST(RepeatFaults, AFaultRunDependsOnlyOnItsScenarioAndSeed) {
  const struct {
    const char* name;
    const char* camera;
    const char* faults;
  } cases[] = {
      {"frame_drop", "", "[{type: frame_drop, start_s: 0, duration_s: 2, probability: 0.5}]"},
      {"occlusion with noise", ", noise_sigma: 6, motion_blur: true",
       "[{type: occlusion, start_s: 0.3, duration_s: 1, fraction: 0.4}]"},
      {"kidnap", "", "[{type: kidnap, start_s: 1, dx_m: 0.2, dy_m: -0.1, dyaw_deg: 5}]"},
  };
  const RepeatRecord clean = record(room_with("", "[]"));
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const Scenario scenario = room_with(c.camera, c.faults);
    const RepeatRecord a = record(scenario);
    const RepeatRecord b = record(scenario);
    expect_same_run(a, b);
    EXPECT_FALSE(fault_events(a.result).empty());
    // The fault changes the run (what the controller saw, or where the robot went).
    bool differs = a.images.size() != clean.images.size();
    for (std::size_t k = 0; !differs && k < a.images.size(); ++k)
      differs = !same_image(a.images[k], clean.images[k]);
    differs = differs || a.result.ground_truth.back().position_m !=
                             clean.result.ground_truth.back().position_m;
    EXPECT_TRUE(differs);
    // Another seed, another draw of the random faults.
    if (std::string(c.name) != "kidnap") {
      Scenario other = scenario;
      other.seed = 2;
      const RepeatRecord o = record(other);
      bool same = o.images.size() == a.images.size();
      for (std::size_t k = 0; same && k < a.images.size(); ++k)
        same = same_image(a.images[k], o.images[k]);
      EXPECT_FALSE(same);
    }
  }
}

TEST(RepeatFaults, AKidnapMovesTheRobotButNotItsOdometry) {
  const RepeatRecord r =
      record(room_with("", "[{type: kidnap, start_s: 1, dx_m: 0.3, dy_m: 0.2, dyaw_deg: 0}]"));
  // Trajectory samples every 0.05 s, each taken before its step's faults act: the one after
  // 1.0 s is the first after the put-down.
  const auto& gt = r.result.ground_truth;
  const auto& odo = r.result.odometry;
  std::size_t at = 0;
  while (at < gt.size() && gt[at].t_s < 1.0 + 1e-9)
    ++at;
  ASSERT_LT(at + 1, gt.size());
  const Eigen::Vector3d jump = gt[at].position_m - gt[at - 1].position_m;
  EXPECT_NEAR(jump.x(), 0.3, 0.03);
  EXPECT_NEAR(jump.y(), 0.2, 0.01);
  EXPECT_LT((odo[at].position_m - odo[at - 1].position_m).norm(), 0.03);
  const std::vector<RunEvent> events = fault_events(r.result);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].detail.rfind("kidnap: moved by (0.300, 0.200) m and 0.0 deg", 0), 0u);
  EXPECT_EQ(r.result.collisions, 0);
}

// Keeps a copy of every teach frame.
class RecordingSink : public TeachFrameSink {
 public:
  void on_teach_frame(int, double, const cv::Mat& gray, const StampedPose&,
                      const Pose2D&) override {
    images.push_back(gray.clone());
  }
  std::vector<cv::Mat> images;
};

TEST(TeachCamera, SensorEffectsActOnTheTeachFramesAndAreReproducible) {
  const auto teach = [](const Scenario& s) {
    RecordingSink sink;
    std::mt19937_64 rng(s.seed);
    (void)run_teach(s, sink, rng);
    return sink.images;
  };
  const std::vector<cv::Mat> clean = teach(room_with("", "[]"));
  const Scenario noisy = room_with(", noise_sigma: 4, vignetting: 0.3, motion_blur: 2", "[]");
  const std::vector<cv::Mat> a = teach(noisy);
  const std::vector<cv::Mat> b = teach(noisy);
  ASSERT_GT(clean.size(), 20u);
  ASSERT_EQ(a.size(), clean.size());
  ASSERT_EQ(b.size(), clean.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_TRUE(same_image(a[k], b[k])) << k;
    EXPECT_FALSE(same_image(a[k], clean[k])) << k;
  }
}

}  // namespace
