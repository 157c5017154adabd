#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/contact/params.h"
#include "planner/geometry/sampling.h"
#include "planner/figures/canvas.h"
#include "planner/maps/full_maps.h"

namespace microdex {

/// Codes of the cells of an overlay grid: which of two maps hold a cell.
inline constexpr std::uint8_t kFirstOnly = 1;
inline constexpr std::uint8_t kSecondOnly = 2;
inline constexpr std::uint8_t kBoth = 3;

/// M_2 over (s_a, s_b), the paper's Fig. 4 and 11: cell (a, b) is coded by which of
/// `first` and `second` (optional: nullptr) hold the pair {a, b}. Symmetric, with an
/// empty diagonal.
/// @throws std::invalid_argument when a map lacks M_2 or the sample counts differ.
CategoryGrid M2Grid(const FullMaps& first, const FullMaps* second);

/// The D_3 slice for the removed sample `removed`, the paper's Fig. 5 and 12: cell
/// (a, b) is coded by which maps hold ({a, b, removed}, removed) in D_3. Symmetric;
/// row and column `removed` are empty.
/// @throws std::invalid_argument when a map lacks D_3, the sample counts differ or
/// `removed` is not a sample index, naming it.
CategoryGrid D3SliceGrid(const FullMaps& first, const FullMaps* second, int removed);

/// The title of the M_2 figure of object `name` under `params`, as `maps` and the
/// server's map images give it: "M_2 of NAME (sticky, pull-off 0.6 uN); " followed by
/// ParametersText.
std::string M2Title(const std::string& name, const ModelParams& params);

/// The title of the D_3 slice figure of object `name` for the removed contact at
/// abscissa `removed_s_um`: "D_3 of NAME, removed s = 12.5 um; " followed by
/// ParametersText.
std::string D3SliceTitle(const std::string& name, double removed_s_um, const ModelParams& params);

/// The figure of M_2 of `maps` alone (Fig. 4), axes in um.
Figure M2Figure(const FullMaps& maps, const std::string& title);

/// The figure of M_2 with sticky and non-sticky fingers overlaid (Fig. 11): blue
/// sticky, yellow non-sticky, green both.
Figure M2OverlayFigure(const FullMaps& sticky, const FullMaps& non_sticky,
                       const std::string& title);

/// The figure of the D_3 slice for `removed` (Fig. 5, and with `non_sticky` given,
/// Fig. 12 in the colours of `M2OverlayFigure`), with the removed contact's abscissa
/// marked on both axes.
/// @throws std::invalid_argument as D3SliceGrid does.
Figure D3SliceFigure(const FullMaps& maps, const FullMaps* non_sticky, int removed,
                     const std::string& title);

/// The object outline with its samples coloured by what a finger may do there
/// (admissible, vertex sample, disc would enter the object) and abscissa ticks along
/// the contour, so that the map axes can be read on the object. Axes in um.
Figure ObjectFigure(const SampledContour& sampled, const std::string& title);

}  // namespace microdex
