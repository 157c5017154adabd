#pragma once

#include "planner/figures/canvas.h"

namespace microdex {

/// The scale bar's length for a view `view_um` wide (> 0): the largest 1, 2 or 5
/// times a power of ten that is at most a quarter of the view.
double ScaleBarLengthUm(double view_um);

/// Draws a scale bar `length_px` long, its left end at `left_px`, with end ticks (its
/// label is the caller's: "10 um").
void DrawScaleBar(Canvas& canvas, Vec2 left_px, double length_px);

}  // namespace microdex
