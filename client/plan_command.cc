// `microdex plan`: the optimal in-hand rotation of an object (docs/model.md section 6), a
// readable summary or the plan JSON, a storyboard like the paper's Fig. 7-10, an
// animation and a timed finger trajectory.
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "client/cli_options.h"
#include "client/compare_sides.h"
#include "client/commands.h"
#include "client/lib/remote_client.h"
#include "client/object_setup.h"
#include "client/progress_bar.h"
#include "client/server_flags.h"
#include "planner/contact/grasp_model.h"
#include "planner/experiment/experiment_spec.h"
#include "planner/figures/animation_html.h"
#include "planner/io/builtin_objects.h"
#include "planner/base/file_io.h"
#include "planner/figures/plan_comparison.h"
#include "planner/io/plan_json.h"
#include "planner/figures/storyboard.h"
#include "planner/maps/lazy_maps.h"
#include "planner/search/planner.h"
#include "planner/trajectory/finger_trajectory.h"
#include "planner/trajectory/plan_geometry.h"

namespace microdex::cli {
namespace {

struct PlanOptions {
  std::string object = "builtin:arbitrary";
  DrawingFlags drawing;
  std::optional<std::string> config;
  std::optional<double> step_um;
  std::optional<double> rotate_deg;
  std::string start = "best";
  std::optional<std::uint64_t> max_expansions;
  std::optional<double> time_limit_s;
  std::optional<std::int64_t> max_search_mb;
  bool json = false;
  std::string out = "microdex-out";
  bool no_files = false;
  std::optional<std::string> svg, png, html, csv;
  std::optional<double> speed_um_per_s;
  std::optional<std::string> compare;
  ServerFlags remote;
  bool quiet = false;
  bool help = false;
};

FlagParser MakeParser(PlanOptions& o) {
  FlagParser p;
  p.AddString("object", &o.object, "SPEC", "builtin:NAME or an object file [builtin:arbitrary]");
  AddDrawingFlags(p, o.drawing);
  p.AddString("config", &o.config, "FILE", "configuration JSON over the object's defaults");
  p.AddDouble("step-um", &o.step_um, "X", "sampling step in um (overrides the config)");
  p.AddDouble("rotate", &o.rotate_deg, "DEG",
              "rotation, counter-clockwise positive [the built-in's scenario, else 90]");
  p.AddString("start", &o.start, "SPEC",
              "best | random | random:SEED | finger:sample,finger:sample [best]");
  p.AddInt("max-expansions", &o.max_expansions, "N", "expansion budget [none]", flags::Positive());
  p.AddDouble("time-limit", &o.time_limit_s, "S", "time budget in seconds [none]", flags::Positive());
  p.AddInt("max-search-mb", &o.max_search_mb, "N",
           "memory bound of the search in MiB, 0 for none (in-process; a server applies its own) [" +
               std::to_string(kDefaultMaxSearchBytes >> 20) + "]",
           flags::NonNegative());
  p.AddBool("json", &o.json, "print the plan JSON instead of the summary");
  p.AddString("out", &o.out, "DIR", "directory for the storyboard and animation [microdex-out]");
  p.AddBool("no-files", &o.no_files, "write no storyboard or animation into --out");
  p.AddString("svg", &o.svg, "FILE", "write the storyboard as SVG here");
  p.AddString("png", &o.png, "FILE", "write the storyboard as PNG here");
  p.AddString("html", &o.html, "FILE", "write the animation (HTML) here");
  p.AddString("csv", &o.csv, "FILE", "write the timed finger trajectory (CSV) here");
  p.AddDouble("speed-um-s", &o.speed_um_per_s, "X", "largest finger speed for the CSV [100]");
  p.AddString("compare", &o.compare, "A,B",
              "plan twice and compare: each of A, B is sticky, non-sticky or a configuration "
              "file; prints a table and writes the storyboards side by side "
              "(NAME_compare.svg, .png)");
  AddServerFlags(p, o.remote, "plan");
  AddQuietFlag(p, &o.quiet);
  p.AddBool("help", &o.help, "print this help");
  return p;
}

double DefaultRotationDeg(const std::string& spec) {
  if (spec.starts_with(kBuiltinPrefix)) {
    return BuiltinDefaultRotationDeg(spec.substr(kBuiltinPrefix.size()));
  }
  return 90.0;
}

std::string Contacts(const PlanStep& step) {
  std::string out;
  for (const PlanContact& c : step.contacts) {
    out += (out.empty() ? "" : ", ") + std::string("finger ") + std::to_string(c.finger) +
           " @ " + std::to_string(c.sample) + " (s " + fmt::format("{:.1f}", c.s_um) + ")";
  }
  return out;
}

// The steps, with each run of rolls folded into one line.
void PrintSteps(const Plan& plan, std::ostream& out) {
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& step = plan.steps[k];
    if (step.action == StepAction::kRoll) {
      std::size_t last = k;
      while (last + 1 < plan.steps.size() && plan.steps[last + 1].action == StepAction::kRoll) ++last;
      out << "  roll x" << (last - k + 1) << " to " << fmt::format("{:.2f}", plan.steps[last].rotation_deg)
          << " deg\n";
      k = last;
      continue;
    }
    out << "  " << ToString(step.action);
    if (step.finger >= 0) out << " finger " << step.finger;
    out << " at " << fmt::format("{:.2f}", step.rotation_deg) << " deg: " << Contacts(step) << "\n";
  }
}

void PrintSummary(const ObjectSetup& setup, const Plan& plan, std::ostream& out) {
  const ModelParams& p = setup.params;
  out << "object    " << setup.name << " (" << setup.spec << "), " << plan.samples
      << " samples at step " << fmt::format("{:.4g}", plan.step_um) << " um\n"
      << "fingers   " << p.fingers << ", radius " << p.radius_um << " um, mu " << p.mu
      << ", pull-off " << p.pull_off_uN << " uN, hand " << p.hand.preset << "\n"
      << "rotation  requested " << fmt::format("{:.2f}", plan.rotation_deg_requested) << " deg, goal "
      << plan.goal_index << " steps of " << fmt::format("{:.3f}", plan.rotation_step_deg) << " deg = "
      << fmt::format("{:.2f}", plan.rotation_deg_reached) << " deg\n"
      << "status    " << ToString(plan.status);
  if (!plan.stop_reason.empty()) out << " (" << plan.stop_reason << " budget)";
  if (!plan.reason.empty()) out << ": " << plan.reason;
  out << "\n";
  if (plan.status == PlanStatus::kFound) {
    out << "cost      " << fmt::format("{:.3f}", plan.cost_um) << " um: " << plan.roll_steps << " rolls, "
        << plan.add_steps << " adds, " << plan.readd_steps << " re-adds, " << plan.remove_steps
        << " removes (" << plan.gaiting_steps << " gaiting steps)\n"
        << "margin    " << fmt::format("{:.4g}", plan.min_margin) << " (smallest along the plan)\n"
        << "drift     " << fmt::format("{:.3g}", plan.max_contact_drift_um)
        << " um (largest contact drift of equal rolling steps)\n"
        << "steps:\n";
    PrintSteps(plan, out);
  }
  out << "search    " << plan.expansions << " expansions, " << fmt::format("{:.3g}", plan.seconds) << " s\n";
}

// Writes the storyboard, animation and trajectory that the options ask for; returns
// the paths written.
std::vector<std::string> WriteFiles(const PlanOptions& o, const std::string& name, const Plan& plan,
                                    const SampledContour& sampled, const HandModel& hand,
                                    const ModelParams& params) {
  std::optional<std::string> svg = o.svg, png = o.png, html = o.html;
  if (!o.no_files) {
    std::filesystem::create_directories(o.out);
    const std::string stem = (std::filesystem::path(o.out) / (FileStem(name) + "_plan")).string();
    if (!svg) svg = stem + ".svg";
    if (!png) png = stem + ".png";
    if (!html) html = stem + ".html";
  }
  std::vector<std::string> written;
  StoryboardOptions board;
  board.mu = params.mu;
  board.title = StoryboardTitle(name, plan, params);
  for (const auto& path : {svg, png}) {
    if (!path) continue;
    WriteFigure(StoryboardFigure(plan, sampled, hand, board), *path);
    written.push_back(*path);
  }
  AnimationOptions animation;
  animation.title = name + ": " + fmt::format("{:.1f}", plan.rotation_deg_reached) + " deg";
  if (o.speed_um_per_s) animation.trajectory.max_speed_um_per_s = *o.speed_um_per_s;
  if (html) {
    WriteFile(*html, AnimationHtml(plan, sampled, hand, animation));
    written.push_back(*html);
  }
  if (o.csv) {
    std::ostringstream csv;
    WriteTrajectoryCsv(BuildTrajectory(plan, sampled, hand, animation.trajectory), csv);
    WriteFile(*o.csv, csv.str());
    written.push_back(*o.csv);
  }
  return written;
}

Plan PlanInProcess(std::shared_ptr<const SampledContour> sampled, const ModelParams& params,
                   const HandModel& hand, const PlanRequest& request, const StopCondition& stop) {
  const LazyMaps maps(std::make_shared<const GraspModel>(std::move(sampled), params));
  return PlanRotation(maps, hand, request, stop);
}

// The same request through microdex-server: the server sees exactly these parameters,
// so the plan (and all that is printed of it) is the in-process one.
Plan PlanRemotely(const PlanOptions& o, const ModelParams& params, const PlanRequest& request) {
  std::vector<std::string> warnings;
  Plan plan = ConnectToServer(o.remote)->PlanRotation(
      client::ObjectRefFor(o.object, o.drawing.Options()), params, request, &warnings);
  PrintObjectWarnings(warnings);
  return plan;
}

// `plan --compare A,B`: both sides planned for the same rotation and start, the table
// printed (or both plans as JSON), and the side-by-side storyboards written.
int RunComparison(const PlanOptions& o, const ObjectSetup& setup, const PlanRequest& request) {
  std::vector<ComparedPlan> sides;
  for (const CompareSide& side : ParseCompareSides(*o.compare, o.object, setup.params, o.step_um)) {
    auto sampled = std::make_shared<const SampledContour>(Contour::Make(setup.shape), side.params);
    const HandModel hand(side.params.hand, side.params.fingers, sampled->contour(),
                         side.params.radius_um, side.params.object_position_um);
    const StopCondition stop =
        o.time_limit_s ? StopCondition::After(*o.time_limit_s) : StopCondition();
    Plan plan;
    {
      const ProgressBar spinner("planning " + side.label, ProgressWanted(o.quiet));
      plan = o.remote.server ? PlanRemotely(o, side.params, request)
                             : PlanInProcess(sampled, side.params, hand, request, stop);
    }
    if (plan.status == PlanStatus::kFound) FillPlanGeometry(plan, *sampled, hand);
    sides.push_back({side.label, std::move(plan), side.params, *sampled, hand});
  }
  std::vector<std::string> written;
  std::optional<std::string> svg = o.svg, png = o.png;
  if (!o.no_files) {
    std::filesystem::create_directories(o.out);
    const std::string stem =
        (std::filesystem::path(o.out) / (FileStem(setup.name) + "_compare")).string();
    if (!svg) svg = stem + ".svg";
    if (!png) png = stem + ".png";
  }
  for (const auto& path : {svg, png}) {
    if (!path) continue;
    WriteFigure(ComparisonFigure(setup.name, sides[0], sides[1]), *path);
    written.push_back(*path);
  }
  if (o.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const ComparedPlan& side : sides) {
      out.push_back({{"label", side.label}, {"plan", PlanToJson(side.plan)}});
    }
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "object    " << setup.name << " (" << setup.spec << "), rotation "
              << fmt::format("{:.2f}", request.rotate_deg) << " deg, start " << o.start << "\n"
              << ComparisonTableText(ComparisonRows(sides[0], sides[1]));
    if (!written.empty()) std::cout << "files written:\n";
    for (const std::string& path : written) std::cout << "  " << path << "\n";
  }
  for (const ComparedPlan& side : sides) {
    if (side.plan.status != PlanStatus::kFound) return ExitCodeFor(side.plan.status);
  }
  return kExitOk;
}

}  // namespace

int RunPlanCommand(std::span<const std::string> args) {
  PlanOptions o;
  const FlagParser parser = MakeParser(o);
  const std::vector<std::string> positional = parser.Parse(args);
  if (o.help) {
    std::cout << "usage: microdex plan [flags]\n\nPlans the optimal in-hand rotation (A* over "
                 "the maps, docs/model.md section 6).\nExits 0 when a plan is found, 3 for "
                 "no_path, 4 for a budget stop, 5 for an invalid start.\n\nBy default no budget of time "
                 "or expansions decides the answer: the search runs to the exact plan,\nbounded "
                 "only by --max-search-mb, which protects the machine (a search that would\n"
                 "exceed it stops as timeout, reason memory, exit 4).\n\nflags:\n"
              << parser.Help() << kExitStatusHelp;
    return kExitOk;
  }
  if (!positional.empty()) throw UsageError("unexpected argument '" + positional[0] + "'");

  const ObjectSetup setup = LoadObjectSetup(o.object, o.config, o.step_um, o.drawing.Options(),
                                            !o.remote.server);
  const ModelParams& params = setup.params;
  auto sampled = std::make_shared<const SampledContour>(Contour::Make(setup.shape), params);
  const HandModel hand(params.hand, params.fingers, sampled->contour(), params.radius_um,
                       params.object_position_um);
  PlanRequest request;
  request.rotate_deg = o.rotate_deg.value_or(DefaultRotationDeg(o.object));
  request.start = ParseStartSpec(o.start);
  if (o.max_expansions) request.max_expansions = *o.max_expansions;
  request.max_search_bytes =
      o.max_search_mb ? static_cast<std::uint64_t>(*o.max_search_mb) << 20 : kDefaultMaxSearchBytes;
  const StopCondition stop = o.time_limit_s ? StopCondition::After(*o.time_limit_s) : StopCondition();
  if (o.compare) {
    if (o.html || o.csv) throw UsageError("--compare writes no animation or trajectory (--html, --csv)");
    return RunComparison(o, setup, request);
  }

  Plan plan;
  {
    // The search reports no progress: a spinner with the elapsed time.
    const ProgressBar spinner("planning", ProgressWanted(o.quiet));
    plan = o.remote.server ? PlanRemotely(o, params, request)
                           : PlanInProcess(sampled, params, hand, request, stop);
  }
  std::vector<std::string> written;
  if (plan.status == PlanStatus::kFound) {
    FillPlanGeometry(plan, *sampled, hand);
    written = WriteFiles(o, setup.name, plan, *sampled, hand, params);
  }
  if (o.json) {
    std::cout << PlanToJson(plan).dump(2) << "\n";
  } else {
    PrintSummary(setup, plan, std::cout);
    if (!written.empty()) std::cout << "files written:\n";
    for (const std::string& path : written) std::cout << "  " << path << "\n";
  }
  return ExitCodeFor(plan.status);
}

}  // namespace microdex::cli
