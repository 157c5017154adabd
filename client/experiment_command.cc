// `microdex experiment`: Monte-Carlo studies of sticky against non-sticky fingers (the
// paper's section V.D, Fig. 11-14; docs/model.md section 9), sharded runs and their merge.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "client/cli_options.h"
#include "client/commands.h"
#include "client/object_setup.h"
#include "client/progress_bar.h"
#include "client/server_flags.h"
#include "planner/experiment/cost_figure.h"
#include "planner/experiment/experiment_csv.h"
#include "planner/experiment/experiment_report.h"
#include "planner/experiment/run_experiment.h"
#include "planner/experiment/study_figures.h"
#include "planner/base/file_io.h"
#include "planner/io/check_config.h"
#include "planner/io/json_values.h"
#include "planner/figures/map_figures.h"

namespace microdex::cli {
namespace {

constexpr const char* kPaperObjects = "builtin:arbitrary,builtin:polygon";

struct ExperimentFlags {
  std::string objects = kPaperObjects;
  DrawingFlags drawing;
  std::optional<std::string> config;
  std::optional<double> step_um;
  std::string rotations = "45,90,135,180";
  std::optional<int> trials;
  std::uint64_t seed = 1;
  std::string conditions = "sticky,non-sticky";
  std::optional<std::uint64_t> max_expansions;
  std::optional<int> threads;
  std::optional<std::string> shard;
  std::string out = "microdex-out";
  bool json = false;
  bool no_images = false;
  ServerFlags remote;
  bool quiet = false;
  bool help = false;
};

FlagParser MakeParser(ExperimentFlags& o) {
  FlagParser parser;
  parser.AddString("object", &o.objects, "SPECS",
                   "comma-separated objects, builtin:NAME or files [" + std::string(kPaperObjects) + "]");
  AddDrawingFlags(parser, o.drawing);
  parser.AddString("config", &o.config, "FILE", "configuration JSON over each object's defaults");
  parser.AddDouble("step-um", &o.step_um, "X", "sampling step in um (overrides the config)");
  parser.AddString("rotations", &o.rotations, "LIST", "rotation amplitudes in degrees [45,90,135,180]");
  parser.AddInt("trials", &o.trials, "N", "random initial grasps per amplitude [50]");
  parser.AddInt("seed", &o.seed, "N", "seed of the random streams, a 64-bit unsigned integer [1]");
  parser.AddString("conditions", &o.conditions, "LIST", "sticky and/or non-sticky [sticky,non-sticky]");
  parser.AddInt("max-expansions", &o.max_expansions, "N",
                   "expansion budget per plan, 0 for none [none]");
  parser.AddInt("threads", &o.threads, "N", "worker threads [all cores]");
  parser.AddString("shard", &o.shard, "i/N", "run only part i of N (merge the parts with 'merge')");
  parser.AddString("out", &o.out, "DIR", "directory for the JSON, CSV and figures [microdex-out]");
  parser.AddBool("json", &o.json, "print the Experiment JSON instead of the summary");
  parser.AddBool("no-images", &o.no_images, "write no figures");
  AddServerFlags(parser, o.remote, "run the study");
  AddQuietFlag(parser, &o.quiet);
  parser.AddBool("help", &o.help, "print this help");
  return parser;
}

struct MergeFlags {
  std::string out = "microdex-out";
  bool json = false;
  bool no_images = false;
  bool help = false;
};

FlagParser MakeMergeParser(MergeFlags& o) {
  FlagParser parser;
  parser.AddString("out", &o.out, "DIR", "directory for the merged JSON, CSV and figures [microdex-out]");
  parser.AddBool("json", &o.json, "print the merged Experiment JSON instead of the summary");
  parser.AddBool("no-images", &o.no_images, "write no figures");
  parser.AddBool("help", &o.help, "print this help");
  return parser;
}

// Taken out of the arguments before the parser sees them (TakeCheckConfigFlag).
constexpr const char* kCheckConfigHelp =
    "  --check-config[=secrets-later]  check the flags and the files they name, run nothing\n";

std::string Usage(const FlagParser& parser) {
  return "usage: microdex experiment [flags]\n"
         "       microdex experiment merge [--out DIR] [--json] SHARD.json...\n\n"
         "Plans, for every object, rotation amplitude and trial, one rotation from an initial\n"
         "grasp drawn uniformly from the object's non-sticky I_2, under every condition (the\n"
         "same grasp for each: paired), and reports per object, condition and amplitude the\n"
         "convergence rate with its 95 % Wilson interval, the cost distribution and the\n"
         "gaiting steps, and the paired cost savings (the paper's Fig. 13 and 14). Without\n"
         "flags it runs the paper's study: both scenario objects, 4 amplitudes x 50 trials x\n"
         "2 conditions. Results depend only on the flags (not on threads, shards or the\n"
         "machine). Writes DIR/experiment.json, trials.csv, results.csv, paired.csv and\n"
         "figures (costs, M_2 overlay, D_3 slice); a shard writes only\n"
         "DIR/experiment.shard-I-of-N.json.\n\nflags:\n" +
         parser.Help() + kCheckConfigHelp + std::string(kExitStatusHelp);
}

std::string MergeUsage(const FlagParser& parser) {
  return "usage: microdex experiment merge [flags] SHARD.json...\n\n"
         "Combines the shard files of one study (every part 0/N .. N-1/N exactly once) into\n"
         "the result of the whole study: the same JSON as the unsharded run, but for\n"
         "\"timing\", which sums the parts. Writes the JSON, CSV and cost figures (the map\n"
         "figures need the maps: run the study without --shard for them).\n\nflags:\n" +
         parser.Help() + kCheckConfigHelp + std::string(kExitStatusHelp);
}

std::vector<std::string> SplitObjects(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    if (item.empty()) throw UsageError("--object has an empty entry in '" + text + "'");
    out.push_back(item);
  }
  if (out.empty()) throw UsageError("--object needs at least one object");
  return out;
}

ExperimentSpec MakeSpec(const ExperimentFlags& o) {
  ExperimentSpec spec;
  for (const std::string& source : SplitObjects(o.objects)) {
    // With --server, the server's warnings are printed (RunRemotely).
    ObjectSetup setup =
        LoadObjectSetup(source, o.config, o.step_um, o.drawing.Options(), !o.remote.server);
    setup.shape.name = setup.name;
    spec.objects.push_back({source, std::move(setup.shape), setup.params});
  }
  spec.rotations_deg = ParseRotations(o.rotations);
  if (o.trials) spec.trials = *o.trials;
  spec.seed = o.seed;
  spec.conditions = ParseConditions(o.conditions);
  if (o.max_expansions) spec.max_expansions = *o.max_expansions;
  if (o.shard) spec.shard = ParseShard(*o.shard);
  ValidateExperimentSpec(spec);
  return spec;
}

// Writes both forms of `figure` as `stem`.png and .svg, adding the paths to `written`.
void WriteBoth(const Figure& figure, const std::filesystem::path& stem, std::vector<std::string>& written) {
  for (const char* extension : {".png", ".svg"}) {
    const std::string path = stem.string() + extension;
    WriteFigure(figure, path);
    written.push_back(path);
  }
}

// The figures of Fig. 11 and 12 (maps of a run) for every object.
void WriteMapFigures(const ExperimentRun& run, const ExperimentSpec& spec, const std::filesystem::path& dir,
                     std::vector<std::string>& written) {
  for (const StudyFigure& figure : StudyMapFigures(run, spec)) {
    WriteBoth(figure.figure, dir / (FileStem(figure.object) + figure.suffix), written);
  }
}

// The same figures as the server drew them.
void WriteMapFigures(const std::vector<v1::StudyFigure>& figures, const std::filesystem::path& dir,
                     std::vector<std::string>& written) {
  for (const v1::StudyFigure& figure : figures) {
    const std::string stem = (dir / (FileStem(figure.object()) + figure.suffix())).string();
    WriteFile(stem + ".png", figure.png());
    WriteFile(stem + ".svg", figure.svg());
    written.insert(written.end(), {stem + ".png", stem + ".svg"});
  }
}

// The JSON, CSV and cost figures of a whole study.
void WriteReport(const ExperimentReport& report, const std::filesystem::path& dir, bool images,
                 std::vector<std::string>& written) {
  const auto text = [&](const std::string& name, const std::string& content) {
    WriteFile((dir / name).string(), content);
    written.push_back((dir / name).string());
  };
  text("experiment.json", ExperimentReportToJson(report).dump(2) + "\n");
  text("trials.csv", RecordsCsv(report));
  text("results.csv", ResultsCsv(report));
  text("paired.csv", PairedCsv(report));
  if (!images) return;
  for (const std::string& object : report.layout.objects) {
    WriteBoth(CostDistributionFigure(report, object, "cost of " + object + " by rotation amplitude"),
              dir / (FileStem(object) + "_costs"), written);
  }
}

// `value` in `format`, or "-" when there is no data.
std::string OrDash(bool present, fmt::format_string<double> format, double value) {
  return present ? fmt::vformat(fmt::string_view(format), fmt::make_format_args(value)) : std::string("-");
}

void PrintObjects(const ExperimentReport& report, std::ostream& out) {
  const nlohmann::json& study = report.study;
  out << "study     seed " << study.at("seed") << ", " << report.layout.trials
      << " trials per amplitude, expansion budget ";
  const std::uint64_t budget = study.at("max_expansions").get<std::uint64_t>();
  if (budget == 0) {
    out << "none";
  } else {
    out << budget << " per plan";
  }
  if (report.shard) out << ", shard " << report.shard->index << "/" << report.shard->count;
  out << "\n";
  for (const nlohmann::json& object : study.at("objects")) {
    out << "object    " << object.at("name").get<std::string>() << " ("
        << object.at("source").get<std::string>() << "): " << object.at("samples")
        << " samples at step " << fmt::format("{:.4g}", object.at("step_um").get<double>()) << " um, "
        << object.at("initial_grasps") << " initial grasps";
    for (const auto& [condition, maps] : object.at("maps").items()) {
      if (!maps.value("full", false)) continue;
      out << "; " << condition << " |M_2| " << maps.at("M").at("2");
      if (maps.contains("d3_among_m2")) {
        out << ", D_3 among M_2 "
            << fmt::format("{:.1f} %", 100 * maps.at("d3_among_m2").at("fraction").get<double>());
      }
    }
    out << "\n";
  }
}

void PrintResults(const ExperimentReport& report, std::ostream& out) {
  out << fmt::format("\n{:<12}{:<11}{:>6}{:>10}{:>18}{:>11}{:>8}{:>9}{:>9}{:>8}{:>8}\n", "object", "condition", "rot",
                "converged", "rate [95% CI]", "cost mean", "sd", "median", "gaiting", "no path",
                "budget");
  for (const ConditionSummary& r : report.summary.results) {
    const SampleStats& c = r.cost_um;
    const std::string converged = std::to_string(r.converged) + "/" + std::to_string(r.trials);
    out << fmt::format("{:<12}{:<11}{:6g}{:>10}", r.object.c_str(), ToString(r.condition).c_str(),
                  r.rotation_deg, converged.c_str())
        << fmt::format("{:6.1f}% [{:4.1f},{:5.1f}]", 100 * r.convergence_rate, 100 * r.convergence_ci95.lo,
                  100 * r.convergence_ci95.hi)
        << fmt::format("{:>11}{:>8}{:>9}{:>9}", OrDash(c.count > 0, "{:.1f}", c.mean).c_str(),
                  OrDash(c.count > 1, "{:.1f}", c.sd).c_str(),
                  OrDash(c.count > 0, "{:.1f}", c.median).c_str(),
                  OrDash(c.count > 0, "{:.2f}", r.gaiting_steps_mean).c_str())
        << fmt::format("{:8}{:8}\n", static_cast<unsigned long long>(r.no_path),
                  static_cast<unsigned long long>(r.budget_hit));
  }
  if (report.summary.paired.empty()) return;
  out << "\npaired over the trials that converged in both conditions: non-sticky - sticky cost\n"
      << fmt::format("{:<12}{:>6}{:>7}{:>12}{:>9}{:>13}{:>17}\n", "object", "rot", "pairs", "diff mean", "sd",
                "saving mean", "saving of means");
  for (const PairedSummary& p : report.summary.paired) {
    const bool any = p.pairs > 0;
    out << fmt::format("{:<12}{:>6}{:7}", p.object.c_str(),
                  p.rotation_deg ? fmt::format("{:g}", *p.rotation_deg).c_str() : "all",
                  static_cast<unsigned long long>(p.pairs))
        << fmt::format("{:>12}{:>9}{:>13}{:>17}\n", OrDash(any, "{:.1f}", p.cost_difference_um.mean).c_str(),
                  OrDash(p.pairs > 1, "{:.1f}", p.cost_difference_um.sd).c_str(),
                  OrDash(any, "{:.1f} %", 100 * p.relative_saving.mean).c_str(),
                  OrDash(any, "{:.1f} %", 100 * p.saving_of_means).c_str());
  }
}

void PrintSummary(const ExperimentReport& report, const std::vector<std::string>& written,
                  std::ostream& out) {
  PrintObjects(report, out);
  PrintResults(report, out);
  out << "\nwall time " << fmt::format("{:.2f} s", report.timing.wall_seconds);
  if (report.parts > 1) out << " (summed over " << report.parts << " parts)";
  out << ": maps " << fmt::format("{:.2f} s", report.timing.maps_seconds) << ", plans "
      << fmt::format("{:.2f} s", report.timing.plan_seconds) << " summed over threads\n";
  if (!written.empty()) {
    out << "\nfiles written:\n";
    for (const std::string& path : written) out << "  " << path << "\n";
  }
}

// With --check-config: the shard files are not checked, since they are what the
// shards of the same deployment write.
int RunMerge(std::span<const std::string> all_args) {
  std::vector<std::string> args(all_args.begin(), all_args.end());
  const bool check = TakeCheckConfigFlag(args).has_value();
  MergeFlags options;
  const FlagParser parser = MakeMergeParser(options);
  const std::vector<std::string> files = parser.Parse(args);
  if (options.help) {
    std::cout << MergeUsage(parser);
    return kExitOk;
  }
  if (files.empty()) throw UsageError("merge needs the shard files (see 'microdex experiment merge --help')");
  if (check) {
    std::cout << "microdex experiment merge: config OK (" << files.size() << " shard files)\n";
    return kExitOk;
  }
  std::vector<ExperimentReport> shards;
  for (const std::string& file : files) {
    shards.push_back(ParseExperimentReport(internal::ReadJsonFile(file, "shard file"), "'" + file + "'"));
  }
  const ExperimentReport merged = MergeExperimentReports(shards);
  std::filesystem::create_directories(options.out);
  std::vector<std::string> written;
  WriteReport(merged, options.out, !options.no_images, written);
  if (options.json) {
    std::cout << ExperimentReportToJson(merged).dump(2) << "\n";
  } else {
    PrintSummary(merged, written, std::cout);
  }
  return kExitOk;
}

// Writes the files of `report` into the directory of `options`: the shard file, or
// the JSON, CSV and cost figures of a whole study.
void WriteStudyFiles(const ExperimentFlags& options, const ExperimentSpec& spec,
                     const ExperimentReport& report, std::vector<std::string>& written) {
  const std::filesystem::path dir(options.out);
  std::filesystem::create_directories(dir);
  if (report.shard) {
    const std::string name = "experiment.shard-" + std::to_string(spec.shard.index) + "-of-" +
                             std::to_string(spec.shard.count) + ".json";
    WriteFile((dir / name).string(), ExperimentReportToJson(report).dump(2) + "\n");
    written.push_back((dir / name).string());
  } else {
    WriteReport(report, dir, !options.no_images, written);
  }
}

ExperimentReport RunInProcess(const ExperimentFlags& options, int threads, const ExperimentSpec& spec,
                              std::vector<std::string>& written) {
  ExperimentRun run;
  {
    ProgressBar bar("experiment", ProgressWanted(options.quiet));
    ExperimentOptions run_options;
    run_options.threads = threads;
    run_options.progress = [&bar](double f) { bar.Update(f); };
    run = RunExperiment(spec, run_options);
  }
  ExperimentReport report = MakeExperimentReport(spec, run);
  WriteStudyFiles(options, spec, report, written);
  if (!report.shard && !options.no_images) WriteMapFigures(run, spec, options.out, written);
  return report;
}

// The study run by microdex-server: the same report (but for its timing) and the same
// map figures, drawn there from the maps it computed.
ExperimentReport RunRemotely(const ExperimentFlags& options, const ExperimentSpec& spec,
                             std::vector<std::string>& written) {
  client::RemoteExperiment remote;
  {
    ProgressBar bar("experiment", ProgressWanted(options.quiet));
    remote = ConnectToServer(options.remote)->RunExperiment(spec, [&bar](double f) { bar.Update(f); });
  }
  PrintObjectWarnings(remote.warnings);
  ExperimentReport report = ParseExperimentReport(
      internal::ParseJson(remote.report_json, "the server's Experiment JSON"), "the server's Experiment JSON");
  WriteStudyFiles(options, spec, report, written);
  if (!report.shard && !options.no_images) WriteMapFigures(remote.figures, options.out, written);
  return report;
}

}  // namespace

ExperimentSpec ExperimentSpecFromArgs(std::span<const std::string> args) {
  ExperimentFlags options;
  const std::vector<std::string> positional = MakeParser(options).Parse(args);
  if (!positional.empty()) throw UsageError("unexpected argument '" + positional[0] + "'");
  return MakeSpec(options);
}

int RunExperimentCommand(std::span<const std::string> all_args) {
  if (!all_args.empty() && all_args[0] == "merge") return RunMerge(all_args.subspan(1));
  std::vector<std::string> args(all_args.begin(), all_args.end());
  const std::optional<SecretFiles> check = TakeCheckConfigFlag(args);
  ExperimentFlags options;
  const FlagParser parser = MakeParser(options);
  const std::vector<std::string> positional = parser.Parse(args);
  if (options.help) {
    std::cout << Usage(parser);
    return kExitOk;
  }
  if (!positional.empty()) {
    throw UsageError("unexpected argument '" + positional[0] + "' (see 'microdex experiment --help')");
  }
  const int threads = options.threads.value_or(std::max(1u, std::thread::hardware_concurrency()));
  if (threads < 1) throw UsageError("--threads must be at least 1, got " + std::to_string(threads));
  const ExperimentSpec spec = MakeSpec(options);
  if (check) {
    CheckNamedFiles({{"token file", options.remote.token_file.value_or(""), true},
                     {"CA file", options.remote.ca_file.value_or(""), true}},
                    *check);
    std::cout << "microdex experiment: config OK (" << spec.objects.size() << " objects";
    std::cout << ", shard " << spec.shard.index << "/" << spec.shard.count << ")\n";
    return kExitOk;
  }

  std::vector<std::string> written;
  const ExperimentReport report = options.remote.server ? RunRemotely(options, spec, written)
                                                        : RunInProcess(options, threads, spec, written);
  if (options.json) {
    std::cout << ExperimentReportToJson(report).dump(2) << "\n";
  } else {
    PrintSummary(report, written, std::cout);
  }
  return kExitOk;
}

}  // namespace microdex::cli
