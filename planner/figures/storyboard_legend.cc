#include "planner/figures/storyboard_legend.h"

#include <functional>
#include <string>

#include "planner/figures/plot_axes.h"
#include "planner/figures/scale_bar.h"
#include "planner/figures/storyboard.h"

namespace microdex {
namespace {

constexpr double kLinePx = 26;
constexpr double kSymbolPx = 28;   // the box each symbol is drawn in
constexpr double kItemGapPx = 22;  // between one item's label and the next symbol
constexpr int kTextScale = 2;
constexpr Rgb kInk{20, 20, 20};
constexpr Rgb kWhite{255, 255, 255};

// One legend item: its symbol, drawn about the centre of its box, and its label.
struct Item {
  double symbol_px = kSymbolPx;
  std::function<void(Canvas&, Vec2 centre)> symbol;
  std::string label;
  double width() const { return symbol_px + 6 + TextWidthPx(label, kTextScale); }
};

// Fingers in a neutral grey: each finger has its own colour in the panels.
constexpr Rgb kFingerGrey{110, 110, 110};

std::vector<Item> Items(const StoryboardLegend& legend) {
  std::vector<Item> items;
  const double bar_px = legend.bar_um * legend.px_per_um;
  items.push_back(
      {bar_px + 8,
       [bar_px](Canvas& c, Vec2 m) { DrawScaleBar(c, m - Vec2{0.5 * bar_px, 0}, bar_px); },
       FormatTick(legend.bar_um, legend.bar_um) + " um"});
  items.push_back({kSymbolPx,
                   [](Canvas& c, Vec2 m) {
                     const std::vector<Vec2> box{m + Vec2{-10, -8}, m + Vec2{10, -8},
                                                 m + Vec2{10, 8}, m + Vec2{-10, 8}};
                     c.Polygon(box, Rgb{225, 225, 225}, Rgb{60, 60, 60}, 1.5);
                   },
                   "object"});
  items.push_back({kSymbolPx, [](Canvas& c, Vec2 m) { c.FillCircle(m, 8, kFingerGrey); },
                   "engaged finger (in its colour)"});
  items.push_back({kSymbolPx,
                   [](Canvas& c, Vec2 m) {
                     c.FillCircle(m, 8, kFingerGrey);
                     c.FillCircle(m, 6, kWhite);
                   },
                   "free finger (at its home)"});
  items.push_back(
      {kSymbolPx, [](Canvas& c, Vec2 m) { c.FillCircle(m, 2.0, kInk); }, "contact point"});
  if (legend.cone_edges) {
    items.push_back({kSymbolPx,
                     [](Canvas& c, Vec2 m) {
                       const Vec2 apex = m + Vec2{0, 8};
                       c.Line(apex, m + Vec2{-7, -8}, 1.0, Rgb{120, 120, 120});
                       c.Line(apex, m + Vec2{7, -8}, 1.0, Rgb{120, 120, 120});
                     },
                     "friction-cone edges"});
  }
  items.push_back({kSymbolPx,
                   [](Canvas& c, Vec2 m) {
                     c.Line(m + Vec2{-12, 6}, m + Vec2{0, -6}, 2.0, kFingerGrey);
                     c.Line(m + Vec2{0, -6}, m + Vec2{12, 2}, 2.0, kFingerGrey);
                   },
                   "gaiting path (add, remove)"});
  if (legend.travel_regions) {
    items.push_back({kSymbolPx,
                     [](Canvas& c, Vec2 m) {
                       const std::vector<Vec2> box{m + Vec2{-11, -9}, m + Vec2{11, -9},
                                                   m + Vec2{11, 9}, m + Vec2{-11, 9}};
                       c.Polygon(box, std::nullopt, Rgb{150, 150, 150}, 1.0);
                     },
                     "finger's travel region"});
  }
  return items;
}

// Calls `place(item, left_px, line)` for each item as the legend lays it out.
void Layout(const std::vector<Item>& items, double width_px,
            const std::function<void(const Item&, double, int)>& place) {
  double x = 0;
  int line = 0;
  for (const Item& item : items) {
    if (x > 0 && x + item.width() > width_px) {
      x = 0;
      ++line;
    }
    place(item, x, line);
    x += item.width() + kItemGapPx;
  }
}

}  // namespace

double StoryboardLegendHeight(const StoryboardLegend& legend, double width_px) {
  int lines = 0;
  Layout(Items(legend), width_px, [&lines](const Item&, double, int line) { lines = line + 1; });
  return lines * kLinePx;
}

void DrawStoryboardLegend(Canvas& canvas, Vec2 top_left, double width_px,
                          const StoryboardLegend& legend) {
  Layout(Items(legend), width_px, [&](const Item& item, double x, int line) {
    const Vec2 left = top_left + Vec2{x, line * kLinePx + 0.5 * kLinePx};
    item.symbol(canvas, left + Vec2{0.5 * item.symbol_px, 0});
    canvas.Text(left + Vec2{item.symbol_px + 6, 0}, item.label,
                {kTextScale, TextAlign::kLeft, false, kInk});
  });
}

}  // namespace microdex
