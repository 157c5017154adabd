// `microdex maps`: the maps M_k, D_k, I_k of one object (docs/model.md section 5), their
// sizes, the share of D_3 among M_2, and figures like the paper's Fig. 4, 5, 11, 12.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "client/cli_options.h"
#include "client/commands.h"
#include "client/object_setup.h"
#include "client/progress_bar.h"
#include "client/server_flags.h"
#include "planner/contact/grasp_model.h"
#include "planner/geometry/sampling.h"
#include "planner/figures/map_figures.h"
#include "planner/figures/parameters_text.h"
#include "planner/maps/d3_share.h"
#include "planner/io/maps_json.h"
#include "planner/maps/combinatorics.h"
#include "planner/maps/full_maps.h"
#include "planner/maps/map_sizes.h"

namespace microdex::cli {
namespace {

// The most memory that the full maps of one run (sticky and non-sticky) may take.
constexpr std::uint64_t kMaxMapsBytes = std::uint64_t{4} << 30;

struct MapsOptions {
  std::string object = "builtin:arbitrary";
  DrawingFlags drawing;
  std::optional<std::string> config;
  std::optional<double> step_um;
  std::optional<int> threads;
  bool json = false;
  std::string out = "microdex-out";
  bool no_images = false;
  std::optional<int> d3_removed_sample;
  ServerFlags remote;
  bool quiet = false;
  bool help = false;
};

FlagParser MakeParser(MapsOptions& options) {
  FlagParser parser;
  parser.AddString("object", &options.object, "SPEC",
                   "builtin:NAME or an object file (.json, .svg, .dxf) [builtin:arbitrary]");
  AddDrawingFlags(parser, options.drawing);
  parser.AddString("config", &options.config, "FILE",
                   "configuration JSON over the object's defaults (docs/formats.md)");
  parser.AddDouble("step-um", &options.step_um, "X", "sampling step in um (overrides the config)");
  parser.AddInt("threads", &options.threads, "N", "worker threads [all cores]");
  parser.AddBool("json", &options.json, "print the Maps JSON instead of the summary");
  parser.AddString("out", &options.out, "DIR", "directory for the images [microdex-out]");
  parser.AddBool("no-images", &options.no_images, "write no images");
  parser.AddInt("d3-removed-sample", &options.d3_removed_sample, "N",
                "removed contact of the D_3 slice [the one with most D_3 entries]");
  AddServerFlags(parser, options.remote, "compute (or fetch cached) maps");
  AddQuietFlag(parser, &options.quiet);
  parser.AddBool("help", &options.help, "print this help");
  return parser;
}

std::string Usage(const FlagParser& parser) {
  return "usage: microdex maps [flags]\n\n"
         "Computes the maps M_1..M_3, D_2, D_3 and I_1..I_3 of an object (docs/model.md section 5),\n"
         "with sticky fingers and, for comparison, without adhesion (pull_off_uN = 0); prints\n"
         "their sizes and the share of D_3 among M_2, and writes figures of M_2 and of a\n"
         "D_3 slice (PNG and SVG) and of the object's samples (SVG).\n\nflags:\n" +
         parser.Help() + std::string(kExitStatusHelp);
}

std::string Percent(double fraction) {
  if (fraction > 0 && fraction < 0.001) return fmt::format("{:.2g} %", 100 * fraction);
  return fmt::format("{:.1f} %", 100 * fraction);
}

std::string Bytes(std::uint64_t bytes) {
  return fmt::format("{:.1f} GiB", static_cast<double>(bytes) / (1u << 30));
}

// Fills its last argument with the full maps up to k = 3 of a model, reporting progress.
using MapsSource = std::function<void(const GraspModel&, const ProgressFn&, FullMaps&)>;

// The maps computed in-process on `threads` threads.
MapsSource LocalMaps(int threads) {
  return [threads](const GraspModel& model, const ProgressFn& progress, FullMaps& maps) {
    ComputeFullMaps(model, kMaxFullK, threads, StopCondition(), progress, maps);
  };
}

// The maps of `object_spec` from microdex-server (computed there or its cache's): the
// same maps, since the server sees every parameter.
MapsSource RemoteMaps(const ServerFlags& flags, const std::string& object_spec,
                      const ObjectReadOptions& drawing) {
  std::shared_ptr<const client::RemoteClient> remote = ConnectToServer(flags);
  auto warned = std::make_shared<bool>(false);  // the second (non-sticky) call warns alike
  return [remote, warned, object = client::ObjectRefFor(object_spec, drawing)](
             const GraspModel& model, const ProgressFn& progress, FullMaps& maps) {
    client::RemoteMaps answer = remote->ComputeMaps(object, model.params(), true, progress);
    if (!*warned) {
      PrintObjectWarnings({answer.summary.warnings().begin(), answer.summary.warnings().end()});
      *warned = true;
    }
    maps = std::move(answer.maps.value());
  };
}

// Has `source` fill the maps of `model` and computes their statistics, reporting
// progress on [lo, hi] of `bar`.
MapsStats ComputeStats(const GraspModel& model, const MapsSource& source, ProgressBar& bar,
                       double lo, double hi, FullMaps& maps, D3ShareTable& shares) {
  const auto start = std::chrono::steady_clock::now();
  source(model, bar.Segment(lo, hi), maps);
  MapsStats stats;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.sizes = CountSizes(maps);
  shares = ComputeD3Share(maps);
  stats.total_share = shares.total;
  return stats;
}

void CheckRemovedSample(int removed, const SampledContour& sampled) {
  if (removed < 0 || removed >= sampled.size()) {
    throw std::invalid_argument("--d3-removed-sample must be a sample index in [0, " +
                                std::to_string(sampled.size()) + "), got " + std::to_string(removed));
  }
  if (!sampled.sample(removed).admissible) {
    const std::string why =
        sampled.sample(removed).vertex ? "a vertex sample" : "the finger would enter the object";
    throw std::invalid_argument("--d3-removed-sample " + std::to_string(removed) +
                                " is not an admissible sample (" + why +
                                "); see the object figure for admissible samples");
  }
}

struct MapsRun {
  std::shared_ptr<const SampledContour> sampled;
  FullMaps maps;
  std::optional<FullMaps> non_sticky;
  MapsReport report;
};

// Writes the figures into `dir` and records them in `run.report.images`.
void WriteImages(const std::string& dir, MapsRun& run) {
  std::filesystem::create_directories(dir);
  const std::string name = run.report.object_name;
  const std::string stem = (std::filesystem::path(dir) / FileStem(name)).string();
  const auto write = [&run](const Figure& figure, const std::string& kind, const std::string& path) {
    WriteFigure(figure, path);
    run.report.images.emplace_back(kind, path);
  };
  const auto both = [&write](const Figure& figure, const std::string& kind, const std::string& path) {
    write(figure, kind + "_png", path + ".png");
    write(figure, kind + "_svg", path + ".svg");
  };
  const ModelParams& params = run.report.params;
  const std::string parameters = "; " + ParametersText(params);
  both(M2Figure(run.maps, M2Title(name, params)), "m2", stem + "_m2");
  if (run.non_sticky) {
    both(M2OverlayFigure(run.maps, *run.non_sticky,
                         "M_2 of " + name + ": sticky vs non-sticky" + parameters),
         "m2_overlay", stem + "_m2_overlay");
  }
  const int removed = run.report.d3_removed_sample;
  if (removed >= 0) {
    const std::string title = D3SliceTitle(name, run.report.d3_removed_s_um, params);
    both(D3SliceFigure(run.maps, run.non_sticky ? &*run.non_sticky : nullptr, removed, title),
         "d3_slice", stem + "_d3_slice_" + std::to_string(removed));
  }
  write(ObjectFigure(*run.sampled, name + ": " + std::to_string(run.report.samples) +
                                       " samples, step " + fmt::format("{:.3g}", run.report.step_um) +
                                       " um; " + ParametersText(params)),
        "object_svg", stem + "_object.svg");
}

void PrintSummary(const MapsRun& run, std::ostream& out) {
  const MapsReport& r = run.report;
  const ModelParams& p = r.params;
  const Contour& contour = run.sampled->contour();
  out << "object    " << r.object_name << " (" << r.object << "), perimeter "
      << fmt::format("{:.1f}", contour.perimeter_um()) << " um\n"
      << "samples   " << r.samples << " at step " << fmt::format("{:.4g}", r.step_um) << " um: "
      << r.admissible_samples << " admissible, " << r.vertex_samples << " vertex samples\n"
      << "fingers   radius " << p.radius_um << " um, mu " << p.mu << ", pull-off " << p.pull_off_uN
      << " uN\n\n";

  const auto column = [](const std::string& text) {
    return text + std::string(text.size() < 30 ? 30 - text.size() : 1, ' ');
  };
  const auto count = [&r](std::uint64_t n, int k) {
    return std::to_string(n) + " (" + Percent(static_cast<double>(n) / Binomial(r.samples, k)) + ")";
  };
  const MapsStats* columns[2] = {&r.maps, r.non_sticky ? &*r.non_sticky : nullptr};
  out << column("") << (r.non_sticky ? column("sticky") + "non-sticky (pull-off 0)" : "non-sticky")
      << "\n";
  const auto row = [&](const std::string& label, auto cell) {
    std::string line = column(label);
    for (const MapsStats* stats : columns) {
      if (stats != nullptr) line += column(cell(*stats));
    }
    out << line.substr(0, line.find_last_not_of(' ') + 1) << "\n";
  };
  for (int k = 1; k <= r.max_k; ++k) {
    row("|M_" + std::to_string(k) + "| (of C(S," + std::to_string(k) + "))",
        [&](const MapsStats& s) { return count(s.sizes.M[k], k); });
  }
  for (int k = 2; k <= r.max_k; ++k) {
    row("|D_" + std::to_string(k) + "|",
        [&](const MapsStats& s) { return std::to_string(s.sizes.D[k]); });
  }
  row("|I_2|", [&](const MapsStats& s) { return count(s.sizes.I[2], 2); });
  row("seconds", [](const MapsStats& s) { return fmt::format("{:.2f}", s.seconds); });
  const auto share = [](const D3Share& s) {
    return Percent(s.fraction()) + " (" + std::to_string(s.removable) + "/" +
           std::to_string(s.compatible) + ")";
  };
  if (r.d3_removed_sample >= 0) {
    row("D_3 among M_2, sample " + std::to_string(r.d3_removed_sample),
        [&](const MapsStats& s) { return share(s.slice_share); });
  }
  row("D_3 among M_2, all samples", [&](const MapsStats& s) { return share(s.total_share); });
  out << "\nD_3 among M_2: of the pairs {a, b} in M_2 with {a, b, i} in M_3, the share from which\n"
         "the finger on i can be removed (({a, b, i}, i) in D_3)";
  if (r.d3_removed_sample >= 0) {
    out << ", for the removed sample i = " << r.d3_removed_sample << " (s = "
        << fmt::format("{:.1f}", r.d3_removed_s_um) << " um) and";
  }
  out << " over all i.\n";
  if (!r.images.empty()) {
    out << "\nimages written:\n";
    for (const auto& [kind, path] : r.images) out << "  " << path << "\n";
  }
}

}  // namespace

int RunMapsCommand(std::span<const std::string> args) {
  MapsOptions options;
  const FlagParser parser = MakeParser(options);
  const std::vector<std::string> positional = parser.Parse(args);
  if (options.help) {
    std::cout << Usage(parser);
    return kExitOk;
  }
  if (!positional.empty()) {
    throw UsageError("unexpected argument '" + positional[0] + "' (see 'microdex maps --help')");
  }
  const int threads =
      options.threads.value_or(std::max(1u, std::thread::hardware_concurrency()));
  if (threads < 1) throw UsageError("--threads must be at least 1, got " + std::to_string(threads));

  MapsRun run;
  MapsReport& report = run.report;
  const ObjectSetup setup = LoadObjectSetup(options.object, options.config, options.step_um,
                                            options.drawing.Options(), !options.remote.server);
  const ObjectShape& shape = setup.shape;
  const ModelParams& params = setup.params;
  run.sampled = std::make_shared<const SampledContour>(Contour::Make(shape), params);
  const SampledContour& sampled = *run.sampled;
  auto model = std::make_shared<const GraspModel>(run.sampled, params);
  std::shared_ptr<const GraspModel> non_sticky_model;
  if (model->sticky()) {
    ModelParams non_sticky_params = params;
    non_sticky_params.pull_off_uN = 0;
    non_sticky_model = std::make_shared<const GraspModel>(run.sampled, non_sticky_params);
  }
  const std::uint64_t bytes = FullMapsBytes(*model, kMaxFullK) +
                              (non_sticky_model ? FullMapsBytes(*non_sticky_model, kMaxFullK) : 0);
  if (bytes > kMaxMapsBytes) {
    throw std::invalid_argument("step_um " + fmt::format("{:g}", params.step_um) + " gives " +
                                std::to_string(sampled.size()) + " samples, whose full maps need " +
                                Bytes(bytes) + ", more than the limit of " + Bytes(kMaxMapsBytes) +
                                "; choose a larger step");
  }
  if (options.d3_removed_sample) CheckRemovedSample(*options.d3_removed_sample, sampled);

  report.object = options.object;
  report.object_name = setup.name;
  report.params = params;
  report.samples = sampled.size();
  report.step_um = sampled.step_um();
  report.max_k = kMaxFullK;
  for (const Sample& sample : sampled.samples()) {
    report.admissible_samples += sample.admissible;
    report.vertex_samples += sample.vertex;
  }

  const MapsSource source =
      options.remote.server
          ? RemoteMaps(options.remote, options.object, options.drawing.Options())
          : LocalMaps(threads);
  D3ShareTable shares, non_sticky_shares;
  {
    ProgressBar bar("computing maps", ProgressWanted(options.quiet));
    const double split = non_sticky_model ? 0.5 : 1.0;
    report.maps = ComputeStats(*model, source, bar, 0.0, split, run.maps, shares);
    if (non_sticky_model) {
      run.non_sticky.emplace();
      report.non_sticky =
          ComputeStats(*non_sticky_model, source, bar, split, 1.0, *run.non_sticky,
                       non_sticky_shares);
    }
  }
  const int removed = options.d3_removed_sample.value_or(DefaultD3RemovedSample(shares, sampled));
  report.d3_removed_sample = removed;
  if (removed >= 0) {
    report.d3_removed_s_um = sampled.sample(removed).s_um;
    report.maps.slice_share = shares.per_sample[removed];
    if (report.non_sticky) report.non_sticky->slice_share = non_sticky_shares.per_sample[removed];
  }

  if (!options.no_images) WriteImages(options.out, run);
  if (options.json) {
    std::cout << MapsToJson(report).dump(2) << "\n";
  } else {
    PrintSummary(run, std::cout);
  }
  return kExitOk;
}

}  // namespace microdex::cli
