// `microdex report`: the paper's two rotations executed on the simulated stage, open
// loop and closed loop, with the default error sources of issue 6, against the
// paper's figures (1.79 % for 132 degrees, 3.3 % for 206).
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "client/cli_options.h"
#include "client/commands.h"
#include "client/object_setup.h"
#include "client/progress_bar.h"
#include "device/core/sim_execution.h"
#include "device/core/stage_settle.h"
#include "planner/contact/grasp_model.h"
#include "planner/io/builtin_objects.h"
#include "planner/base/file_io.h"
#include "planner/figures/execution_figure.h"
#include "planner/maps/lazy_maps.h"
#include "planner/search/planner.h"
#include "planner/trajectory/plan_geometry.h"
#include "vision/camera_model.h"
#include "vision/pose_tracker.h"
#include "vision/stage_calibration.h"
#include "vision/synthetic_camera.h"

namespace microdex::cli {
namespace {

using device::ExecutionMode;
using device::ExecutionResult;

// The paper's scenarios: built-in object and its reported error in percent
// (129.64 of 132 degrees; 199.25 of 206).
struct PaperScenario {
  const char* object;
  double paper_error_percent;
};
constexpr PaperScenario kScenarios[] = {{"arbitrary", 100.0 * (132.0 - 129.64) / 132.0},
                                        {"polygon", 100.0 * (206.0 - 199.25) / 206.0}};

// The tracking noise of the "noisy" pose source (sd per axis and of the rotation).
constexpr double kTrackingSdUm = 0.1;
constexpr double kTrackingSdDeg = 0.02;
// The vision pose source's frame rate (virtual time).
constexpr double kVisionFramePeriodS = 0.01;
// The vision pose source's field of view (um): vision::DefaultCameraModel's.
constexpr double kVisionFieldOfViewUm = 400.0;

struct ReportOptions {
  bool json = false;
  std::optional<std::string> out;
  std::optional<int> seed;
  std::string pose = "vision";
  bool quiet = false;
  bool help = false;
};

// How the report measures the pose, and how often the measurement failed.
struct PoseMeasurement {
  device::PoseSource source;
  std::shared_ptr<int> failures = std::make_shared<int>(0);
};

// The camera's calibration against the stage as the report runs it: a copy of the
// execution's simulated stage (same calibration error, repeatability and backlash, so
// the execution itself is untouched) goes through vision::CalibrationTargets around the
// hand's homes; each frame shows the fingers at their true world centres, the stage
// points are the copy's own readings.
vision::HomographyEstimate CalibrateOnStageCopy(const device::SimulatedStage& stage,
                                                const vision::SyntheticCamera& camera,
                                                const HandModel& hand, std::uint64_t& seed) {
  device::SimulatedStage probe = stage;
  std::vector<Vec2> homes;
  for (int f = 0; f < hand.fingers(); ++f) homes.push_back(hand.HomeWorld(f));
  const auto move_and_capture = [&](std::span<const Vec2> targets) {
    device::MoveAndSettle(probe, targets);
    return vision::CalibrationView{camera.RenderFingers(probe.TrueFingerCentres(), seed++),
                                   probe.Read()};
  };
  const double px_per_um = camera.camera().width_px / kVisionFieldOfViewUm;
  return vision::CalibrateCameraFromFingers(
      move_and_capture, vision::CalibrationTargets(homes, hand.radius_um()),
      camera.camera().stage_to_image, camera.finger_radius_um() * px_per_um);
}

// The vision pipeline as the pose source: the camera (vision::SyntheticCamera, the
// default 1-megapixel camera, fingers of the true radius) looks at the simulated
// world: each frame shows the object at its true world pose and the fingers at their
// true world centres. On the first call the camera is calibrated against the stage
// (CalibrateOnStageCopy), so its homography maps into the stage frame with the
// simulated calibration error absorbed as the daemon's is, and vision::PoseTracker
// starts on the first frame from `start_stage`, the pose the plan placed the object
// at (the tracker measures motion relative to its first frame; its absolute pose
// comes from the placement, as in the daemon). The fingers are masked out where the
// stage reads them. A lost track keeps the last pose and counts as a failure.
PoseMeasurement VisionPoseSource(const Contour& object, const HandModel& hand,
                                 double finger_radius_um, const Pose2& start_stage,
                                 std::uint64_t seed) {
  PoseMeasurement measurement;
  auto camera = std::make_shared<vision::SyntheticCamera>(vision::DefaultCameraModel(kVisionFieldOfViewUm), object,
                                                          finger_radius_um);
  auto tracker = std::make_shared<std::optional<vision::PoseTracker>>();
  auto frame_seed = std::make_shared<std::uint64_t>(seed);
  vision::TrackerOptions options;
  options.object_radius_um = object.characteristic_length_um();
  options.finger_radius_um = finger_radius_um;
  std::shared_ptr<int> failures = measurement.failures;
  measurement.source = [=](const device::SimulatedWorld& world) {
    const std::vector<Vec2> fingers = world.Read();
    if (!*tracker) {
      const vision::HomographyEstimate calibration =
          CalibrateOnStageCopy(world.stage(), *camera, hand, *frame_seed);
      const cv::Mat first = camera->Render(world.ObjectPose(), world.stage().TrueFingerCentres(),
                                           (*frame_seed)++);
      tracker->emplace(first, start_stage, calibration.image_to_stage, options, fingers);
      return start_stage;
    }
    const cv::Mat frame =
        camera->Render(world.ObjectPose(), world.stage().TrueFingerCentres(), (*frame_seed)++);
    const vision::TrackResult result = (*tracker)->Track(frame, fingers);
    if (!result.ok) ++*failures;
    return result.pose_stage;
  };
  return measurement;
}

struct Row {
  std::string scenario;
  ExecutionMode mode;
  double paper_error_percent;
  ExecutionResult result;
  int tracking_failures = 0;
};

Row RunScenario(const PaperScenario& scenario, ExecutionMode mode,
                const device::SimulationErrors& errors, const std::string& pose) {
  const ObjectSetup setup =
      LoadObjectSetup(std::string(kBuiltinPrefix) + scenario.object, std::nullopt, std::nullopt);
  auto sampled = std::make_shared<const SampledContour>(Contour::Make(setup.shape), setup.params);
  const HandModel hand(setup.params.hand, setup.params.fingers, sampled->contour(),
                       setup.params.radius_um, setup.params.object_position_um);
  PlanRequest request;
  request.rotate_deg = BuiltinDefaultRotationDeg(scenario.object);
  const LazyMaps maps(std::make_shared<const GraspModel>(sampled, setup.params));
  const Plan plan = PlanRotation(maps, hand, request, StopCondition());
  if (plan.status != PlanStatus::kFound) {
    throw std::runtime_error(std::string("no plan for ") + scenario.object + ": " +
                             ToString(plan.status));
  }
  device::ExecutionOptions options;
  options.mode = mode;
  options.errors = errors;
  PoseMeasurement measurement;
  if (pose == "vision") {
    options.tracking_period_s = kVisionFramePeriodS;
    const Pose2 start{hand.object_position_um(),
                      RotationRad(*sampled, plan.steps.front().rotation_index)};
    measurement = VisionPoseSource(sampled->contour(), hand,
                                   errors.finger_radius_scale * setup.params.radius_um, start,
                                   errors.seed + 1);
  } else {
    measurement.source =
        device::NoisyTruthPoseSource(kTrackingSdUm, kTrackingSdDeg, errors.seed + 1);
  }
  ExecutionResult result =
      device::ExecuteInSimulation(plan, *sampled, hand, options, measurement.source);
  return {scenario.object, mode, scenario.paper_error_percent, std::move(result),
          *measurement.failures};
}

std::string ErrorSources(const device::SimulationErrors& e) {
  return "finger radius x" + fmt::format("{:.3f}", e.finger_radius_scale) + ", calibration scale " +
         fmt::format("{:+.2f}", 100 * e.calibration_scale_error) + " % and rotation " +
         fmt::format("{:.2f}", e.calibration_rotation_deg) + " deg, repeatability " +
         fmt::format("{:.2f}", 100 * e.repeatability_fraction_of_radius) + " % of r, seed " +
         std::to_string(e.seed);
}

std::string PoseSourceText(const std::string& pose) {
  if (pose == "vision") {
    return "vision: synthetic 1024 x 1024 frames tracked by ECC, " +
           fmt::format("{:.0f}", 1.0 / kVisionFramePeriodS) + " frames/s of stage time";
  }
  return "truth + Gaussian tracking noise (" + fmt::format("{:.2f}", kTrackingSdUm) + " um, " +
         fmt::format("{:.3f}", kTrackingSdDeg) + " deg sd)";
}

void PrintTable(const std::vector<Row>& rows, const device::SimulationErrors& errors,
                const std::string& pose, std::ostream& out) {
  out << "execution on the simulated stage\n"
      << "error sources  " << ErrorSources(errors) << "\n"
      << "pose source    " << PoseSourceText(pose) << "\n\n"
      << fmt::format("{:<10} {:<12} {:>9} {:>9} {:>9} {:>9} {:>10} {:>10} {:>7}\n", "scenario", "mode", "requested",
                "planned", "tracked", "true", "err/plan", "err/req", "paper");
  for (const Row& row : rows) {
    const ExecutionResult& r = row.result;
    out << fmt::format("{:<10} {:<12} {:9.2f} {:9.2f} {:9.2f} {:9.2f} {:8.3f} % {:8.3f} % {:5.2f} %\n",
                  row.scenario.c_str(), device::ToString(row.mode).c_str(), r.requested_deg,
                  r.planned_reached_deg, r.tracked_final_deg, r.true_final_deg,
                  r.ErrorVsPlannedPercent(), r.ErrorVsRequestedPercent(), row.paper_error_percent);
    if (!r.completed) out << "  not completed: " << r.reason << "\n";
    if (row.tracking_failures > 0) {
      out << "  tracking lost in " << row.tracking_failures << " frames\n";
    }
  }
  out << "\nrotations in degrees; errors of the tracked final rotation against the planned "
         "reached one and the requested one; paper: its reported error against the "
         "requested rotation (open loop on the real stage)\n";
}

nlohmann::json RowJson(const Row& row) {
  const ExecutionResult& r = row.result;
  nlohmann::json steps = nlohmann::json::array();
  for (const device::StepRecord& s : r.steps) {
    steps.push_back({{"step", s.step},
                     {"action", ToString(s.action)},
                     {"planned_deg", s.planned_deg},
                     {"true_deg", s.true_deg},
                     {"tracked_deg", s.measured_deg}});
  }
  return {{"scenario", row.scenario},
          {"mode", device::ToString(row.mode)},
          {"completed", r.completed},
          {"reason", r.reason},
          {"requested_deg", r.requested_deg},
          {"planned_reached_deg", r.planned_reached_deg},
          {"tracked_final_deg", r.tracked_final_deg},
          {"true_final_deg", r.true_final_deg},
          {"error_vs_planned_percent", r.ErrorVsPlannedPercent()},
          {"error_vs_requested_percent", r.ErrorVsRequestedPercent()},
          {"paper_error_percent", row.paper_error_percent},
          {"duration_s", r.duration_s},
          {"tracking_failures", row.tracking_failures},
          {"steps", steps}};
}

nlohmann::json ReportJson(const std::vector<Row>& rows, const device::SimulationErrors& errors,
                          const std::string& pose) {
  nlohmann::json results = nlohmann::json::array();
  for (const Row& row : rows) results.push_back(RowJson(row));
  return {{"error_sources",
           {{"finger_radius_scale", errors.finger_radius_scale},
            {"calibration_scale_error", errors.calibration_scale_error},
            {"calibration_rotation_deg", errors.calibration_rotation_deg},
            {"repeatability_fraction_of_radius", errors.repeatability_fraction_of_radius},
            {"seed", errors.seed}}},
          {"pose_source", PoseSourceText(pose)},
          {"results", results}};
}

// Each execution's tracked-against-planned figure (the paper's Fig. 17 and 19), as
// "arbitrary_open_loop_execution.svg" and ".png" in `dir`.
void WriteExecutionFigures(const std::vector<Row>& rows, const std::string& dir) {
  for (const Row& row : rows) {
    std::string mode = device::ToString(row.mode);
    std::replace(mode.begin(), mode.end(), ' ', '_');
    const Figure figure = ExecutionFigure(
        row.result.trace,
        ExecutionTitle(row.scenario, row.result.requested_deg, device::ToString(row.mode),
                       row.result.planned_reached_deg, row.result.tracked_final_deg));
    const std::filesystem::path stem = std::filesystem::path(dir) / (row.scenario + "_" + mode + "_execution");
    WriteFigure(figure, stem.string() + ".svg");
    WriteFigure(figure, stem.string() + ".png");
  }
}

}  // namespace

int RunReportCommand(std::span<const std::string> args) {
  ReportOptions o;
  FlagParser parser;
  parser.AddBool("json", &o.json, "print the report as JSON instead of the table");
  parser.AddString("out", &o.out, "DIR",
                   "also write report.txt, report.json and each execution's figure "
                   "(SCENARIO_MODE_execution.svg, .png: rotation and position over time, "
                   "planned and tracked) here");
  parser.AddInt("seed", &o.seed, "N", "seed of the simulated noise [1]", flags::NonNegative());
  parser.AddString("pose", &o.pose, "SOURCE",
                   "vision (rendered frames, ECC tracking) or noisy (truth + noise) [vision]");
  AddQuietFlag(parser, &o.quiet);
  parser.AddBool("help", &o.help, "print this help");
  const std::vector<std::string> positional = parser.Parse(args);
  if (o.help) {
    std::cout << "usage: microdex report [flags]\n\nExecutes the paper's two rotations "
                 "(arbitrary 132 deg, polygon 206 deg) open and closed loop on the simulated "
                 "stage with the default error sources, and compares the tracked errors with "
                 "the paper's.\nExits 8 (device_error) when an execution does not complete."
                 "\n\nflags:\n"
              << parser.Help() << kExitStatusHelp;
    return kExitOk;
  }
  if (!positional.empty()) throw UsageError("unexpected argument '" + positional[0] + "'");
  if (o.pose != "vision" && o.pose != "noisy") {
    throw UsageError("--pose must be vision or noisy, got '" + o.pose + "'");
  }
  device::SimulationErrors errors;
  if (o.seed) errors.seed = static_cast<std::uint64_t>(*o.seed);
  std::vector<Row> rows;
  {
    // Progress in whole executions (each reports nothing while it runs).
    ProgressBar bar("executing", ProgressWanted(o.quiet));
    constexpr double kRuns = 2.0 * std::size(kScenarios);
    for (const PaperScenario& scenario : kScenarios) {
      for (ExecutionMode mode : {ExecutionMode::kOpenLoop, ExecutionMode::kClosedLoop}) {
        rows.push_back(RunScenario(scenario, mode, errors, o.pose));
        bar.Update(static_cast<double>(rows.size()) / kRuns);
      }
    }
  }
  const nlohmann::json json = ReportJson(rows, errors, o.pose);
  if (o.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    PrintTable(rows, errors, o.pose, std::cout);
  }
  if (o.out) {
    std::filesystem::create_directories(*o.out);
    WriteFile((std::filesystem::path(*o.out) / "report.json").string(), json.dump(2) + "\n");
    std::ostringstream text;
    PrintTable(rows, errors, o.pose, text);
    WriteFile((std::filesystem::path(*o.out) / "report.txt").string(), text.str());
    WriteExecutionFigures(rows, *o.out);
  }
  const bool all_completed =
      std::all_of(rows.begin(), rows.end(), [](const Row& row) { return row.result.completed; });
  return all_completed ? kExitOk : kExitDeviceError;
}

}  // namespace microdex::cli
