#include "planner/figures/execution_figure.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "planner/figures/plot_axes.h"

namespace microdex {
namespace {

constexpr double kLeftPx = 110, kTopPx = 60, kPlotWidthPx = 760, kPlotHeightPx = 300;
constexpr double kBetweenPx = 110, kBottomPx = 80, kLegendGapPx = 20;
constexpr Rgb kPlanned{150, 150, 150};
constexpr Rgb kTrackedRotation{31, 119, 180};
constexpr Rgb kTrackedX{214, 39, 40};
constexpr Rgb kTrackedY{44, 160, 44};

using Value = std::function<double(const TimedPose&)>;

// [lo, hi] of `value` over both series, widened so that a constant series shows.
std::pair<double, double> Range(const ExecutionTrace& trace, const std::vector<Value>& values) {
  double lo = 0, hi = 0;
  bool first = true;
  for (const auto* series : {&trace.planned, &trace.tracked}) {
    for (const TimedPose& p : *series) {
      for (const Value& value : values) {
        const double v = value(p);
        lo = first ? v : std::min(lo, v);
        hi = first ? v : std::max(hi, v);
        first = false;
      }
    }
  }
  const double pad = std::max(0.05 * (hi - lo), 0.5);
  return {lo - pad, hi + pad};
}

void DrawSeries(Canvas& canvas, const PlotArea& area, const std::vector<TimedPose>& series,
                const Value& value, double width, Rgb colour) {
  for (std::size_t i = 1; i < series.size(); ++i) {
    canvas.Line(area.ToCanvas({series[i - 1].time_s, value(series[i - 1])}),
                area.ToCanvas({series[i].time_s, value(series[i])}), width, colour);
  }
}

PlotArea Area(double top_px, double t_max, std::pair<double, double> range) {
  PlotArea area;
  area.min_px = {kLeftPx, top_px};
  area.max_px = {kLeftPx + kPlotWidthPx, top_px + kPlotHeightPx};
  area.x_min = 0;
  area.x_max = t_max;
  area.y_min = range.first;
  area.y_max = range.second;
  return area;
}

}  // namespace

std::vector<TimedPose> PlannedPoses(std::span<const TrajectoryFrame> frames) {
  std::vector<TimedPose> poses;
  if (frames.empty()) return poses;
  poses.reserve(frames.size());
  for (const TrajectoryFrame& frame : frames) {
    poses.push_back({frame.time_s - frames.front().time_s,
                     (frame.theta_rad - frames.front().theta_rad) * 180.0 / std::numbers::pi,
                     {0, 0}});
  }
  return poses;
}

std::string ExecutionTitle(const std::string& object, double requested_deg, const std::string& mode,
                           double planned_reached_deg, double tracked_final_deg) {
  char text[300];
  std::snprintf(text, sizeof(text), "%s %.0f deg, %s: planned %.2f deg, tracked %.2f deg",
                object.c_str(), requested_deg, mode.c_str(), planned_reached_deg, tracked_final_deg);
  return text;
}

Figure ExecutionFigure(const ExecutionTrace& trace, const std::string& title) {
  if (trace.planned.empty() || trace.tracked.empty()) {
    throw std::invalid_argument("an execution figure needs planned and tracked poses, got " +
                                std::to_string(trace.planned.size()) + " and " +
                                std::to_string(trace.tracked.size()));
  }
  const auto data = std::make_shared<const ExecutionTrace>(trace);
  const std::vector<LegendEntry> legend = {{kPlanned, "planned"},
                                           {kTrackedRotation, "tracked rotation"},
                                           {kTrackedX, "tracked x"},
                                           {kTrackedY, "tracked y"}};
  const Vec2 legend_size = LegendSize(legend);
  Figure figure;
  figure.width = static_cast<int>(kLeftPx + kPlotWidthPx + kLegendGapPx + legend_size.x + 20);
  figure.height = static_cast<int>(kTopPx + 2 * kPlotHeightPx + kBetweenPx + kBottomPx);
  figure.draw = [data, legend, title](Canvas& canvas) {
    const ExecutionTrace& t = *data;
    double t_max = 0;
    for (const auto* series : {&t.planned, &t.tracked}) {
      for (const TimedPose& p : *series) t_max = std::max(t_max, p.time_s);
    }
    if (!(t_max > 0)) t_max = 1;
    const Value rotation = [](const TimedPose& p) { return p.rotation_deg; };
    const Value x = [](const TimedPose& p) { return p.position_um.x; };
    const Value y = [](const TimedPose& p) { return p.position_um.y; };

    const PlotArea top = Area(kTopPx, t_max, Range(t, {rotation}));
    DrawAxes(canvas, top, {title, "time (s)", "rotation (deg)"});
    DrawSeries(canvas, top, t.planned, rotation, 4.0, kPlanned);
    DrawSeries(canvas, top, t.tracked, rotation, 1.5, kTrackedRotation);

    const PlotArea bottom = Area(kTopPx + kPlotHeightPx + kBetweenPx, t_max, Range(t, {x, y}));
    DrawAxes(canvas, bottom,
             {"displacement from the start", "time (s)", "displacement (um)"});
    for (const Value& value : {x, y}) DrawSeries(canvas, bottom, t.planned, value, 4.0, kPlanned);
    DrawSeries(canvas, bottom, t.tracked, x, 1.5, kTrackedX);
    DrawSeries(canvas, bottom, t.tracked, y, 1.5, kTrackedY);
    DrawLegend(canvas, {kLeftPx + kPlotWidthPx + kLegendGapPx, kTopPx}, legend);
  };
  return figure;
}

}  // namespace microdex
