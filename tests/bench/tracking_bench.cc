// Object pose tracking on 1-megapixel frames (issue 6: at least 30 frames/s).
//
// A sequence of 1024 x 1024 frames of the built-in object `arbitrary` (default
// camera: 400 um field, 3 degree rotation, slight perspective, noise 2 gray levels,
// blur 0.8 px) rotating back and forth through 60 degrees in 1-degree steps, three
// fingers touching it, is rendered once. Then, one frame per iteration:
// - BM_PoseTracker: vision::PoseTracker (rectified region around the predicted pose,
//   2-level pyramid, ECC Euclidean, fingers masked);
// - BM_FullFrameEcc (baseline): cv::findTransformECC with a Euclidean warp between the
//   first frame and the whole current frame, started from the previous warp, with the
//   same iteration limit (no region of interest, no pyramid, no rectification);
// - BM_Render: SyntheticCamera::Render of one frame, for information (the simulated
//   device renders one per tracked frame);
// - BM_LocaliseObject: vision::LocaliseObject of the same frames with no prior pose
//   (what the device does once per scene), against BM_PoseTracker's per-frame cost.
// Counters: frames_per_s (wall), frames_per_s_cpu (process CPU time, which includes
// OpenCV's worker threads) and, for the
// tracker, the worst position and angle errors against the rendered truth. On a
// shared machine compare the CPU figures; the load average is printed at the end.
//
// Run: tracking_bench [--benchmark_min_time=2]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/video/tracking.hpp>

#include "tests/bench/bench_clock.h"
#include "tests/vision/scene.h"
#include "vision/camera_model.h"
#include "vision/object_localisation.h"
#include "vision/pose_tracker.h"
#include "vision/synthetic_camera.h"

namespace microdex::vision {
namespace {

using test::ProcessCpuSeconds;

constexpr double kFingerRadiusUm = 5.0;
constexpr int kHalfCycleFrames = 60;
constexpr double kTrackingTargetFps = 30.0;

// Process CPU time: OpenCV may run parts of a call on its worker threads.

struct Frame {
  Pose2 pose;
  std::vector<Vec2> fingers;
  cv::Mat image;
};

struct Sequence {
  Contour object = testing::BuiltinContour("arbitrary");
  CameraModel camera = DefaultCameraModel();
  SyntheticCamera renderer{camera, object, kFingerRadiusUm};
  std::vector<Frame> frames;
};

const Sequence& TheSequence() {
  static const Sequence* sequence = [] {
    auto* s = new Sequence;
    for (int k = 0; k < 2 * kHalfCycleFrames; ++k) {
      const int degrees = k <= kHalfCycleFrames ? k : 2 * kHalfCycleFrames - k;
      const Pose2 pose{{0.3 * degrees, -0.2 * degrees}, degrees * std::numbers::pi / 180.0};
      const std::vector<Vec2> fingers = testing::TouchingFingers(s->object, pose, kFingerRadiusUm, {0.05, 0.38, 0.71});
      s->frames.push_back({pose, fingers, s->renderer.Render(pose, fingers, k)});
    }
    return s;
  }();
  return *sequence;
}

void SetRates(benchmark::State& state, double cpu_seconds) {
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["frames_per_s_cpu"] = static_cast<double>(state.iterations()) / cpu_seconds;
}

void BM_PoseTracker(benchmark::State& state) {
  const Sequence& s = TheSequence();
  const TrackerOptions options = testing::TrackerOptionsFor(s.object, kFingerRadiusUm);
  PoseTracker tracker(s.frames[0].image, s.frames[0].pose, s.camera.stage_to_image.inv(), options, s.frames[0].fingers);
  std::size_t k = 0;
  double worst_um = 0, worst_deg = 0, lost = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    k = (k + 1) % s.frames.size();
    const Frame& frame = s.frames[k];
    const TrackResult result = tracker.Track(frame.image, frame.fingers);
    lost += result.ok ? 0 : 1;
    worst_um = std::max(worst_um, Norm(result.pose_stage.position_um - frame.pose.position_um));
    worst_deg = std::max(worst_deg, std::abs(result.pose_stage.theta_rad - frame.pose.theta_rad) * 180 / std::numbers::pi);
  }
  SetRates(state, ProcessCpuSeconds() - cpu_start);
  state.counters["worst_um"] = worst_um;
  state.counters["worst_deg"] = worst_deg;
  state.counters["lost"] = lost;
}
BENCHMARK(BM_PoseTracker)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

void BM_FullFrameEcc(benchmark::State& state) {
  const Sequence& s = TheSequence();
  const TrackerOptions defaults;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, defaults.max_iterations,
                                  defaults.epsilon);
  cv::Mat warp = cv::Mat::eye(2, 3, CV_32F);
  std::size_t k = 0;
  double failures = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    k = (k + 1) % s.frames.size();
    try {
      cv::findTransformECC(s.frames[0].image, s.frames[k].image, warp, cv::MOTION_EUCLIDEAN, criteria, cv::noArray(), 5);
    } catch (const cv::Exception&) {
      failures += 1;
      warp = cv::Mat::eye(2, 3, CV_32F);
    }
  }
  SetRates(state, ProcessCpuSeconds() - cpu_start);
  state.counters["failures"] = failures;
}
BENCHMARK(BM_FullFrameEcc)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

void BM_Render(benchmark::State& state) {
  const Sequence& s = TheSequence();
  std::size_t k = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    k = (k + 1) % s.frames.size();
    benchmark::DoNotOptimize(s.renderer.Render(s.frames[k].pose, s.frames[k].fingers, k));
  }
  SetRates(state, ProcessCpuSeconds() - cpu_start);
}
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

void BM_LocaliseObject(benchmark::State& state) {
  const Sequence& s = TheSequence();
  const TrackerOptions options = testing::TrackerOptionsFor(s.object, kFingerRadiusUm);
  std::size_t k = 0;
  double worst_um = 0, worst_deg = 0, not_found = 0;
  const double cpu_start = ProcessCpuSeconds();
  for (auto _ : state) {
    k = (k + 1) % s.frames.size();
    const Frame& frame = s.frames[k];
    const Localisation found =
        LocaliseObject(frame.image, s.camera.stage_to_image.inv(), s.object, options, frame.fingers);
    not_found += found.found ? 0 : 1;
    worst_um = std::max(worst_um, Norm(found.pose_stage.position_um - frame.pose.position_um));
    worst_deg = std::max(worst_deg, std::abs(found.pose_stage.theta_rad - frame.pose.theta_rad) * 180 / std::numbers::pi);
  }
  SetRates(state, ProcessCpuSeconds() - cpu_start);
  state.counters["worst_um"] = worst_um;
  state.counters["worst_deg"] = worst_deg;
  state.counters["not_found"] = not_found;
}
BENCHMARK(BM_LocaliseObject)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

}  // namespace
}  // namespace microdex::vision

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::ifstream load("/proc/loadavg");
  std::string one, five;
  load >> one >> five;
  std::printf("target: PoseTracker >= %.0f frames/s on 1024 x 1024 frames; load average %s (1 min), %s (5 min)\n",
              microdex::vision::kTrackingTargetFps, one.c_str(), five.c_str());
  return 0;
}
