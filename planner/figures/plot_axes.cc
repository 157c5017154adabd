#include "planner/figures/plot_axes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace microdex {
namespace {

constexpr Rgb kInk{0, 0, 0};
constexpr int kTextScale = 2;
constexpr double kTickPx = 6;
constexpr double kGapPx = 6;
constexpr double kTextHeightPx = kGlyphHeightPx * kTextScale;

// Legend metrics.
constexpr double kPaddingPx = 8;
constexpr double kSwatchPx = 14;
constexpr double kLinePx = 22;

}  // namespace

Vec2 PlotArea::ToCanvas(Vec2 p) const {
  const double u = (p.x - x_min) / (x_max - x_min);
  const double v = (p.y - y_min) / (y_max - y_min);
  return {min_px.x + u * (max_px.x - min_px.x), max_px.y - v * (max_px.y - min_px.y)};
}

std::vector<double> NiceTicks(double lo, double hi, int max_ticks) {
  if (!std::isfinite(lo)) throw std::invalid_argument("tick range start must be finite, got " + fmt::format("{:g}", lo));
  if (!std::isfinite(hi)) throw std::invalid_argument("tick range end must be finite, got " + fmt::format("{:g}", hi));
  if (lo > hi) throw std::invalid_argument("tick range is empty: " + fmt::format("{:g}", lo) + " > " + fmt::format("{:g}", hi));
  if (lo == hi) return {lo};
  const int most = std::max(2, max_ticks);
  const double slack = 1e-9 * (hi - lo);
  const auto count = [&](double spacing) {
    return std::floor((hi + slack) / spacing) - std::ceil((lo - slack) / spacing) + 1;
  };
  // Round spacing number i: {1, 2, 5}[i mod 3] * 10^floor(i / 3).
  const auto spacing_of = [](int i) {
    const int decade = i >= 0 ? i / 3 : -((2 - i) / 3);
    constexpr double kFactors[] = {1, 2, 5};
    return kFactors[i - 3 * decade] * std::pow(10.0, decade);
  };
  int index = 3 * (static_cast<int>(std::floor(std::log10((hi - lo) / most))) - 1);
  while (count(spacing_of(index)) > most) ++index;
  const double spacing = spacing_of(index);
  std::vector<double> ticks;
  for (double k = std::ceil((lo - slack) / spacing); k * spacing <= hi + slack; k += 1) {
    ticks.push_back(k * spacing);
  }
  return ticks;
}

std::string FormatTick(double value, double spacing) {
  const int decimals =
      spacing > 0 ? std::max(0, static_cast<int>(-std::floor(std::log10(spacing) + 1e-9))) : 0;
  std::string out = fmt::format("{:.{}f}", value, decimals);
  if (out.find_first_not_of("-0.") == std::string::npos && out[0] == '-') out.erase(0, 1);
  return out;
}

std::vector<std::string> WrapText(const std::string& text, double width_px, int scale) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && TextWidthPx(longer, scale) > width_px) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
    start = end + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::vector<std::string> TitleLines(const std::string& title, double frame_width_px) {
  return WrapText(title, frame_width_px + 60, kTextScale);
}

double ExtraTitleHeightPx(const std::string& title, double frame_width_px) {
  const std::size_t lines = TitleLines(title, frame_width_px).size();
  return lines > 1 ? static_cast<double>(lines - 1) * (kTextHeightPx + kGapPx) : 0.0;
}

void DrawAxes(Canvas& canvas, const PlotArea& area, const AxesLabels& labels) {
  const Vec2 lo = area.min_px, hi = area.max_px;
  const std::vector<Vec2> frame = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  canvas.Polygon(frame, std::nullopt, kInk, 1.5);

  TextStyle centred{kTextScale, TextAlign::kCenter, false, kInk};
  const std::vector<double> x_ticks = NiceTicks(area.x_min, area.x_max, 8);
  const double x_spacing = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
  for (const double t : x_ticks) {
    const double x = area.ToCanvas({t, area.y_min}).x;
    canvas.Line({x, hi.y}, {x, hi.y + kTickPx}, 1.5, kInk);
    canvas.Text({x, hi.y + kTickPx + kGapPx + 0.5 * kTextHeightPx}, FormatTick(t, x_spacing), centred);
  }

  TextStyle right{kTextScale, TextAlign::kRight, false, kInk};
  const std::vector<double> y_ticks = NiceTicks(area.y_min, area.y_max, 8);
  const double y_spacing = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1.0;
  int widest = 0;
  for (const double t : y_ticks) {
    const double y = area.ToCanvas({area.x_min, t}).y;
    const std::string text = FormatTick(t, y_spacing);
    widest = std::max(widest, TextWidthPx(text, kTextScale));
    canvas.Line({lo.x - kTickPx, y}, {lo.x, y}, 1.5, kInk);
    canvas.Text({lo.x - kTickPx - kGapPx, y}, text, right);
  }

  const double mid_x = 0.5 * (lo.x + hi.x), mid_y = 0.5 * (lo.y + hi.y);
  canvas.Text({mid_x, hi.y + kTickPx + 2 * kGapPx + 1.5 * kTextHeightPx + kGapPx}, labels.x_label, centred);
  TextStyle vertical = centred;
  vertical.vertical = true;
  canvas.Text({lo.x - kTickPx - 2 * kGapPx - widest - 0.5 * kTextHeightPx - kGapPx, mid_y},
              labels.y_label, vertical);
  // A title wider than the frame takes more lines, upwards from the frame.
  const std::vector<std::string> title = TitleLines(labels.title, hi.x - lo.x);
  for (std::size_t i = 0; i < title.size(); ++i) {
    const double above = static_cast<double>(title.size() - 1 - i) * (kTextHeightPx + kGapPx);
    canvas.Text({mid_x, lo.y - kGapPx - kTextHeightPx - above}, title[i], centred);
  }
}

Vec2 LegendSize(std::span<const LegendEntry> entries) {
  int widest = 0;
  for (const LegendEntry& e : entries) widest = std::max(widest, TextWidthPx(e.label, kTextScale));
  const double lines = static_cast<double>(entries.size());
  return {2 * kPaddingPx + kSwatchPx + kPaddingPx + widest,
          2 * kPaddingPx + std::max(0.0, lines * kLinePx - (kLinePx - kSwatchPx))};
}

void DrawLegend(Canvas& canvas, Vec2 top_left, std::span<const LegendEntry> entries) {
  const Vec2 size = LegendSize(entries);
  const std::vector<Vec2> frame = {top_left,
                                   {top_left.x + size.x, top_left.y},
                                   top_left + size,
                                   {top_left.x, top_left.y + size.y}};
  canvas.Polygon(frame, Rgb{255, 255, 255}, Rgb{120, 120, 120}, 1);
  TextStyle style{kTextScale, TextAlign::kLeft, false, kInk};
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const Vec2 swatch = top_left + Vec2{kPaddingPx, kPaddingPx + k * kLinePx};
    canvas.FillRect(swatch, swatch + Vec2{kSwatchPx, kSwatchPx}, entries[k].colour);
    canvas.Text(swatch + Vec2{kSwatchPx + kPaddingPx, 0.5 * kSwatchPx}, entries[k].label, style);
  }
}

}  // namespace microdex
