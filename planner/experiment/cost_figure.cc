#include "planner/experiment/cost_figure.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "planner/figures/figure_colours.h"
#include "planner/figures/plot_axes.h"

namespace microdex {
namespace {

constexpr Rgb kInk{0, 0, 0};
constexpr Rgb kGrid{225, 225, 225};

// Layout, in canvas units (PNG pixels).
constexpr double kLeftPx = 100, kTopPx = 122, kBottomPx = 96, kGapPx = 20;
// The plot is never narrower than its two-line caption.
constexpr double kMinPlotWidthPx = 420;
constexpr double kPlotHeightPx = 420, kGroupPx = 190, kBoxPx = 56;
constexpr int kTextScale = 2;

Rgb ColourOf(Condition c) { return c == Condition::kSticky ? kStickyColour : kNonStickyColour; }

Rgb Darker(Rgb c) {
  return {static_cast<std::uint8_t>(c.r * 0.6), static_cast<std::uint8_t>(c.g * 0.6),
          static_cast<std::uint8_t>(c.b * 0.6)};
}

// One box of the figure: a condition at an amplitude.
struct Box {
  Condition condition = Condition::kSticky;
  int group = 0;
  ConditionSummary summary;
  std::vector<std::pair<int, double>> points;  // (trial, cost) of the converged trials
};

struct Layout {
  std::vector<double> rotations_deg;
  int conditions = 0;
  std::vector<Box> boxes;
  double y_max = 1;
};

Layout Collect(const ExperimentReport& report, const std::string& object) {
  const StudyLayout& study = report.layout;
  if (std::find(study.objects.begin(), study.objects.end(), object) == study.objects.end()) {
    throw std::invalid_argument("object '" + object + "' is not part of the study");
  }
  Layout layout;
  layout.rotations_deg = study.rotations_deg;
  layout.conditions = static_cast<int>(study.conditions.size());
  for (const ConditionSummary& s : report.summary.results) {
    if (s.object != object) continue;
    Box box;
    box.condition = s.condition;
    box.group = static_cast<int>(std::find(study.rotations_deg.begin(), study.rotations_deg.end(),
                                           s.rotation_deg) - study.rotations_deg.begin());
    box.summary = s;
    for (const TrialRecord& r : report.records) {
      if (r.object == object && r.condition == s.condition && r.rotation_deg == s.rotation_deg &&
          r.status == PlanStatus::kFound) {
        box.points.emplace_back(r.trial, r.cost_um);
      }
    }
    if (s.cost_um.count > 0) layout.y_max = std::max(layout.y_max, s.cost_um.max);
    layout.boxes.push_back(std::move(box));
  }
  return layout;
}

// The width of one amplitude's group of boxes.
double GroupPx(const PlotArea& area, const Layout& layout) {
  return (area.max_px.x - area.min_px.x) / static_cast<double>(layout.rotations_deg.size());
}

// A deterministic horizontal offset in [-0.5, 0.5) for trial `trial` (golden-ratio steps).
double Jitter(int trial) {
  const double x = trial * 0.6180339887498949;
  return x - std::floor(x) - 0.5;
}

void DrawBox(Canvas& canvas, const PlotArea& area, double centre_x, const Box& box) {
  const SampleStats& c = box.summary.cost_um;
  const Rgb colour = ColourOf(box.condition), edge = Darker(colour);
  const auto y = [&area](double cost) { return area.ToCanvas({0, cost}).y; };
  const double half = 0.5 * kBoxPx;
  if (c.count > 0) {
    canvas.Line({centre_x, y(c.min)}, {centre_x, y(c.max)}, 1.5, edge);
    for (const double v : {c.min, c.max}) {
      canvas.Line({centre_x - 0.3 * half, y(v)}, {centre_x + 0.3 * half, y(v)}, 1.5, edge);
    }
    const std::vector<Vec2> rect = {{centre_x - half, y(c.q3)}, {centre_x + half, y(c.q3)},
                                    {centre_x + half, y(c.q1)}, {centre_x - half, y(c.q1)}};
    canvas.Polygon(rect, colour, edge, 1.5);
    canvas.Line({centre_x - half, y(c.median)}, {centre_x + half, y(c.median)}, 2.5, edge);
    // Each converged trial, white-ringed so that it shows on the box and on a box
    // collapsed to a line.
    for (const auto& [trial, cost] : box.points) {
      const Vec2 at{centre_x + 0.8 * kBoxPx * Jitter(trial), y(cost)};
      canvas.FillCircle(at, 3.5, {255, 255, 255});
      canvas.FillCircle(at, 2.5, edge);
    }
    canvas.FillCircle({centre_x, y(c.mean)}, 4.5, kInk);
  }
  const ConditionSummary& s = box.summary;
  canvas.Text({centre_x, area.max_px.y + 14},
              "n = " + std::to_string(s.converged) + " of " + std::to_string(s.trials),
              {1, TextAlign::kCenter, false, edge});
  canvas.Text({centre_x, area.min_px.y - 30}, fmt::format("{:.0f}%", 100 * s.convergence_rate),
              {kTextScale, TextAlign::kCenter, false, edge});
  canvas.Text({centre_x, area.min_px.y - 12},
              fmt::format("[{:.0f}-", 100 * s.convergence_ci95.lo) + fmt::format("{:.0f}]", 100 * s.convergence_ci95.hi),
              {1, TextAlign::kCenter, false, edge});
}

void DrawFrame(Canvas& canvas, const PlotArea& area, const Layout& layout, const std::string& title) {
  const std::vector<double> ticks = NiceTicks(area.y_min, area.y_max, 8);
  const double spacing = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  int widest = 0;
  for (const double t : ticks) {
    const double y = area.ToCanvas({0, t}).y;
    canvas.Line({area.min_px.x, y}, {area.max_px.x, y}, 1, kGrid);
    canvas.Line({area.min_px.x - 6, y}, {area.min_px.x, y}, 1.5, kInk);
    const std::string text = FormatTick(t, spacing);
    widest = std::max(widest, TextWidthPx(text, kTextScale));
    canvas.Text({area.min_px.x - 12, y}, text, {kTextScale, TextAlign::kRight, false, kInk});
  }
  const std::vector<Vec2> frame = {area.min_px, {area.max_px.x, area.min_px.y}, area.max_px,
                                   {area.min_px.x, area.max_px.y}};
  canvas.Polygon(frame, std::nullopt, kInk, 1.5);
  const TextStyle centred{kTextScale, TextAlign::kCenter, false, kInk};
  for (std::size_t g = 0; g < layout.rotations_deg.size(); ++g) {
    const double x = area.min_px.x + (g + 0.5) * GroupPx(area, layout);
    canvas.Text({x, area.max_px.y + 36}, fmt::format("{:g} deg", layout.rotations_deg[g]), centred);
  }
  const double mid_x = 0.5 * (area.min_px.x + area.max_px.x);
  canvas.Text({mid_x, area.max_px.y + 66}, "rotation amplitude", centred);
  canvas.Text({area.min_px.x - 24 - widest, 0.5 * (area.min_px.y + area.max_px.y)},
              "trajectory cost (um)", {kTextScale, TextAlign::kCenter, true, kInk});
  canvas.Text({mid_x, area.min_px.y - 104}, title, centred);
  const TextStyle small{1, TextAlign::kCenter, false, kInk};
  canvas.Text({mid_x, area.min_px.y - 82},
              "above each box: convergence rate and its 95 % Wilson interval", small);
  canvas.Text({mid_x, area.min_px.y - 70},
              "box: quartiles of the converged trials' costs; dots: each trial", small);
  canvas.Text({mid_x, area.min_px.y - 58}, "below each box: n = converged of all trials", small);
}

}  // namespace

Figure CostDistributionFigure(const ExperimentReport& report, const std::string& object,
                              const std::string& title) {
  auto layout = std::make_shared<const Layout>(Collect(report, object));
  std::vector<LegendEntry> legend;
  for (const Condition c : report.layout.conditions) legend.push_back({ColourOf(c), ToString(c)});
  legend.push_back({kInk, "mean"});
  const Vec2 legend_size = LegendSize(legend);
  const double plot_width =
      std::max(kMinPlotWidthPx, kGroupPx * static_cast<double>(layout->rotations_deg.size()));
  Figure figure;
  figure.width = static_cast<int>(kLeftPx + plot_width + 2 * kGapPx + legend_size.x);
  figure.height = static_cast<int>(kTopPx + std::max(kPlotHeightPx, legend_size.y) + kBottomPx);
  figure.draw = [layout, legend, plot_width, title](Canvas& canvas) {
    PlotArea area;
    area.min_px = {kLeftPx, kTopPx};
    area.max_px = {kLeftPx + plot_width, kTopPx + kPlotHeightPx};
    const std::vector<double> ticks = NiceTicks(0, 1.08 * layout->y_max, 8);
    area.y_min = 0;
    area.y_max = std::max(1.08 * layout->y_max, ticks.back());
    DrawFrame(canvas, area, *layout, title);
    for (const Box& box : layout->boxes) {
      const int slot = box.condition == Condition::kSticky || layout->conditions == 1 ? 0 : 1;
      const double offset = layout->conditions == 1 ? 0.0 : (slot == 0 ? -0.5 : 0.5) * (kBoxPx + 14);
      DrawBox(canvas, area, area.min_px.x + (box.group + 0.5) * GroupPx(area, *layout) + offset,
              box);
    }
    DrawLegend(canvas, {area.max_px.x + kGapPx, area.min_px.y}, legend);
  };
  return figure;
}

}  // namespace microdex
