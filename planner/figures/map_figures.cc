#include "planner/figures/map_figures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "planner/figures/figure_colours.h"
#include "planner/figures/parameters_text.h"
#include "planner/figures/plot_axes.h"
#include "planner/maps/combinatorics.h"

namespace microdex {
namespace {

constexpr Rgb kBothColour{55, 160, 75};
constexpr Rgb kMarker{110, 110, 110};
constexpr Rgb kAdmissible{30, 150, 60};
constexpr Rgb kVertex{215, 40, 40};
constexpr Rgb kBlocked{165, 165, 165};

// Figure layout, in canvas units (PNG pixels).
constexpr double kLeftPx = 100;
constexpr double kTopPx = 60;
constexpr double kBottomPx = 80;
constexpr double kRightGapPx = 20;

void CheckHas(const FullMaps& maps, int k, const char* what) {
  if (maps.max_k < k) {
    throw std::invalid_argument(std::string(what) + " needs maps up to k = " + std::to_string(k) +
                                ", got max_k = " + std::to_string(maps.max_k));
  }
}

void CheckSameSamples(const FullMaps& first, const FullMaps* second) {
  if (second != nullptr && second->samples != first.samples) {
    throw std::invalid_argument("overlaid maps must have the same samples, got " +
                                std::to_string(first.samples) + " and " +
                                std::to_string(second->samples));
  }
}

// The side of the square plot of an S x S grid: whole pixels per cell near 600 px,
// at most 1200 px (larger grids are drawn smaller, see Canvas::Grid).
double PlotSidePx(int cells) {
  if (cells <= 0) return 600;
  const int per_cell = std::max(1, static_cast<int>(std::lround(600.0 / cells)));
  return std::min(1200.0, static_cast<double>(cells) * per_cell);
}

// A figure of an S x S grid over abscissa pairs, cell j centred on s_j = j * step.
Figure GridFigure(CategoryGrid grid, double step_um, std::string title,
                  std::vector<LegendEntry> legend, std::optional<double> marker_um) {
  const double side = PlotSidePx(grid.columns);
  const Vec2 legend_size = LegendSize(legend);
  const double top = kTopPx + ExtraTitleHeightPx(title, side);
  Figure figure;
  figure.width = static_cast<int>(kLeftPx + side + 2 * kRightGapPx + legend_size.x);
  figure.height = static_cast<int>(top + std::max(side, legend_size.y) + kBottomPx);
  auto shared = std::make_shared<const CategoryGrid>(std::move(grid));
  figure.draw = [shared, step_um, side, top, title = std::move(title), legend = std::move(legend),
                 marker_um](Canvas& canvas) {
    PlotArea area;
    area.min_px = {kLeftPx, top};
    area.max_px = {kLeftPx + side, top + side};
    area.x_min = area.y_min = -0.5 * step_um;
    area.x_max = area.y_max = (shared->columns - 0.5) * step_um;
    std::vector<Rgb> palette;
    for (const LegendEntry& e : legend) palette.push_back(e.colour);
    canvas.Grid(area.min_px, area.max_px, *shared, palette);
    if (marker_um) {
      const Vec2 p = area.ToCanvas({*marker_um, *marker_um});
      canvas.Line({p.x, area.min_px.y}, {p.x, area.max_px.y}, 1, kMarker);
      canvas.Line({area.min_px.x, p.y}, {area.max_px.x, p.y}, 1, kMarker);
    }
    DrawAxes(canvas, area, {title, "s_a (um)", "s_b (um)"});
    DrawLegend(canvas, {area.max_px.x + kRightGapPx, area.min_px.y}, legend);
  };
  return figure;
}

std::vector<LegendEntry> OverlayLegend() {
  return {{kStickyColour, "sticky only"}, {kNonStickyColour, "non-sticky only"}, {kBothColour, "both"}};
}

}  // namespace

CategoryGrid M2Grid(const FullMaps& first, const FullMaps* second) {
  CheckHas(first, 2, "the M_2 grid");
  if (second != nullptr) CheckHas(*second, 2, "the M_2 grid");
  CheckSameSamples(first, second);
  const int s = first.samples;
  CategoryGrid grid(s, s);
  for (int b = 1; b < s; ++b) {
    const std::uint64_t base = Binomial(b, 2);
    for (int a = 0; a < b; ++a) {
      const std::uint64_t rank = base + a;
      const std::uint8_t code = (first.M[2].Get(rank) ? kFirstOnly : 0) |
                                (second != nullptr && second->M[2].Get(rank) ? kSecondOnly : 0);
      grid.set(a, b, code);
      grid.set(b, a, code);
    }
  }
  return grid;
}

CategoryGrid D3SliceGrid(const FullMaps& first, const FullMaps* second, int removed) {
  CheckHas(first, 3, "the D_3 slice");
  if (second != nullptr) CheckHas(*second, 3, "the D_3 slice");
  CheckSameSamples(first, second);
  const int s = first.samples;
  if (removed < 0 || removed >= s) {
    throw std::invalid_argument("removed sample must be in [0, " + std::to_string(s) + "), got " +
                                std::to_string(removed));
  }
  CategoryGrid grid(s, s);
  for (int b = 1; b < s; ++b) {
    for (int a = 0; a < b; ++a) {
      if (a == removed || b == removed) continue;
      std::array<int, 3> set = {a, b, removed};
      std::sort(set.begin(), set.end());
      const int position = static_cast<int>(std::find(set.begin(), set.end(), removed) - set.begin());
      const std::uint8_t code = (first.InD(set, position) ? kFirstOnly : 0) |
                                (second != nullptr && second->InD(set, position) ? kSecondOnly : 0);
      grid.set(a, b, code);
      grid.set(b, a, code);
    }
  }
  return grid;
}

std::string M2Title(const std::string& name, const ModelParams& params) {
  char condition[64];
  if (params.pull_off_uN > 0) {
    std::snprintf(condition, sizeof(condition), "sticky, pull-off %g uN", params.pull_off_uN);
  } else {
    std::snprintf(condition, sizeof(condition), "non-sticky");
  }
  return "M_2 of " + name + " (" + condition + "); " + ParametersText(params);
}

std::string D3SliceTitle(const std::string& name, double removed_s_um, const ModelParams& params) {
  char removed[64];
  std::snprintf(removed, sizeof(removed), "%.1f", removed_s_um);
  return "D_3 of " + name + ", removed s = " + removed + " um; " + ParametersText(params);
}

Figure M2Figure(const FullMaps& maps, const std::string& title) {
  return GridFigure(M2Grid(maps, nullptr), maps.step_um, title, {{kStickyColour, "in M_2"}}, std::nullopt);
}

Figure M2OverlayFigure(const FullMaps& sticky, const FullMaps& non_sticky,
                       const std::string& title) {
  return GridFigure(M2Grid(sticky, &non_sticky), sticky.step_um, title, OverlayLegend(),
                    std::nullopt);
}

Figure D3SliceFigure(const FullMaps& maps, const FullMaps* non_sticky, int removed,
                     const std::string& title) {
  std::vector<LegendEntry> legend =
      non_sticky != nullptr ? OverlayLegend()
                            : std::vector<LegendEntry>{{kStickyColour, "removable (in D_3)"}};
  legend.push_back({kMarker, "removed contact"});
  return GridFigure(D3SliceGrid(maps, non_sticky, removed), maps.step_um, title,
                    std::move(legend), removed * maps.step_um);
}

Figure ObjectFigure(const SampledContour& sampled, const std::string& title) {
  const Contour& contour = sampled.contour();
  Vec2 lo = contour.points()[0], hi = lo;
  const auto extend = [&lo, &hi](Vec2 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  };
  for (const Vec2& p : contour.points()) extend(p);
  for (const Sample& sample : sampled.samples()) extend(sample.centre_um);
  // Equal scales on both axes; room around the contour for the abscissa labels.
  constexpr double kPlotPx = 560, kLabelRoomPx = 45;
  const double span = std::max({hi.x - lo.x, hi.y - lo.y, 1e-9});
  const double px_per_um = (kPlotPx - 2 * kLabelRoomPx) / span;
  const double room_um = kLabelRoomPx / px_per_um;
  PlotArea area;
  area.x_min = lo.x - room_um;
  area.x_max = hi.x + room_um;
  area.y_min = lo.y - room_um;
  area.y_max = hi.y + room_um;
  const Vec2 size{(area.x_max - area.x_min) * px_per_um, (area.y_max - area.y_min) * px_per_um};
  area.min_px = {kLeftPx, kTopPx + ExtraTitleHeightPx(title, size.x)};
  area.max_px = area.min_px + size;

  std::array<int, 3> counts{};
  for (const Sample& sample : sampled.samples()) {
    ++counts[sample.admissible ? 0 : sample.vertex ? 1 : 2];
  }
  std::vector<LegendEntry> legend = {
      {kAdmissible, "admissible (" + std::to_string(counts[0]) + ")"},
      {kVertex, "vertex sample (" + std::to_string(counts[1]) + ")"},
      {kBlocked, "finger would enter (" + std::to_string(counts[2]) + ")"}};
  const Vec2 legend_size = LegendSize(legend);

  Figure figure;
  figure.width = static_cast<int>(area.max_px.x + 2 * kRightGapPx + legend_size.x);
  figure.height =
      static_cast<int>(std::max(area.max_px.y, area.min_px.y + legend_size.y) + kBottomPx);
  auto shared = std::make_shared<const SampledContour>(sampled);
  figure.draw = [shared, area, title, legend = std::move(legend), px_per_um](Canvas& canvas) {
    const SampledContour& sampled = *shared;
    const Contour& contour = sampled.contour();
    std::vector<Vec2> outline;
    for (const Vec2& p : contour.points()) outline.push_back(area.ToCanvas(p));
    canvas.Polygon(outline, Rgb{232, 232, 232}, Rgb{60, 60, 60}, 1.5);
    // Samples where no finger may go are drawn larger and last, so that they show.
    const double dot_px = std::clamp(0.4 * sampled.step_um() * px_per_um, 1.5, 3.0);
    for (const bool admissible : {true, false}) {
      for (const Sample& sample : sampled.samples()) {
        if (sample.admissible != admissible) continue;
        const Rgb colour = admissible ? kAdmissible : sample.vertex ? kVertex : kBlocked;
        canvas.FillCircle(area.ToCanvas(sample.point_um), admissible ? dot_px : 2 * dot_px, colour);
      }
    }
    // Abscissa ticks, pointing outwards, labelled in um.
    const std::vector<double> ticks = NiceTicks(0, contour.perimeter_um(), 10);
    const double spacing = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
    const TextStyle label{2, TextAlign::kCenter, false, {0, 0, 0}};
    for (const double s_um : ticks) {
      if (s_um >= contour.perimeter_um() - 1e-9) continue;
      const Vec2 t = contour.EdgeTangent(contour.EdgeAt(s_um));
      const Vec2 n_canvas{t.y, t.x};  // the outward normal (t_y, -t_x) with y turned down
      const Vec2 p = area.ToCanvas(contour.PointAt(s_um));
      canvas.Line(p, p + 10.0 * n_canvas, 1.5, {0, 0, 0});
      canvas.Text(p + 24.0 * n_canvas, (s_um == 0 ? "s=" : "") + FormatTick(s_um, spacing), label);
    }
    DrawAxes(canvas, area, {title, "x (um)", "y (um)"});
    DrawLegend(canvas, {area.max_px.x + kRightGapPx, area.min_px.y}, legend);
  };
  return figure;
}

}  // namespace microdex
