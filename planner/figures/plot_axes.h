#pragma once

#include <span>
#include <string>
#include <vector>

#include "planner/geometry/vec.h"
#include "planner/figures/canvas.h"

namespace microdex {

/// A plot area: the data rectangle [x_min, x_max] x [y_min, y_max] (y up) shown in
/// the canvas rectangle [min_px, max_px] (y down).
struct PlotArea {
  Vec2 min_px;
  Vec2 max_px;
  double x_min = 0;
  double x_max = 1;
  double y_min = 0;
  double y_max = 1;

  /// The canvas point of data point `p`.
  Vec2 ToCanvas(Vec2 p) const;
};

/// Round tick values inside [lo, hi]: the multiples of the finest spacing of 1, 2 or
/// 5 times a power of ten that gives at most max(2, max_ticks) of them (at least one).
/// @throws std::invalid_argument when lo > hi or a bound is not finite, naming it.
std::vector<double> NiceTicks(double lo, double hi, int max_ticks);

/// `value` printed with as many decimals as the tick spacing `spacing` needs.
std::string FormatTick(double value, double spacing);

/// `text` broken at spaces into lines of at most `width_px` in the font of `scale`
/// (a word longer than a line stays whole on its own line).
std::vector<std::string> WrapText(const std::string& text, double width_px, int scale);

/// The text around a plot.
struct AxesLabels {
  std::string title;
  std::string x_label;
  std::string y_label;
};

/// The lines that DrawAxes breaks `title` into above a frame `frame_width_px` wide.
std::vector<std::string> TitleLines(const std::string& title, double frame_width_px);

/// How much higher than one line the title of DrawAxes is above such a frame (0 for a
/// title on one line), so that a figure can leave room for it.
double ExtraTitleHeightPx(const std::string& title, double frame_width_px);

/// Draws the frame of `area`, outward ticks with their values on the left and bottom
/// edges, the axis labels and the title above the frame (wrapped onto more lines,
/// upwards, when it is wider than the frame).
void DrawAxes(Canvas& canvas, const PlotArea& area, const AxesLabels& labels);

/// One line of a legend: a colour swatch and its label.
struct LegendEntry {
  Rgb colour;
  std::string label;
};

/// The size of the legend box that `DrawLegend` draws for `entries`.
Vec2 LegendSize(std::span<const LegendEntry> entries);

/// Draws a framed legend with its top-left corner at `top_left`.
void DrawLegend(Canvas& canvas, Vec2 top_left, std::span<const LegendEntry> entries);

}  // namespace microdex
