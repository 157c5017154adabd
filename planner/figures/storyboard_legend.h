#pragma once

#include <vector>

#include "planner/figures/canvas.h"

namespace microdex {

/// What a storyboard's legend explains: each symbol of its panels, and its scale.
struct StoryboardLegend {
  bool travel_regions = false;  ///< the hand limits where its fingers travel
  bool cone_edges = false;      ///< friction-cone edges are drawn (mu > 0)
  double px_per_um = 1.0;       ///< the panels' scale
  double bar_um = 1.0;          ///< the scale bar's length
};

/// The height of the legend `DrawStoryboardLegend` draws for `legend` in a row of
/// `width_px`, its items wrapped onto as many lines as they need.
double StoryboardLegendHeight(const StoryboardLegend& legend, double width_px);

/// Draws the legend, one line after another from `top_left`, wrapped at `width_px`:
/// the scale bar, the object, an engaged finger (filled disc), a free finger at its
/// home (hollow disc), a contact point, the friction-cone edges, a gaiting path and a
/// finger's travel region, each symbol as the panels draw it.
void DrawStoryboardLegend(Canvas& canvas, Vec2 top_left, double width_px,
                          const StoryboardLegend& legend);

}  // namespace microdex
