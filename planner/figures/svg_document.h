#pragma once

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "planner/geometry/vec.h"

namespace microdex {

/// How an SVG shape is painted. Colours are SVG colour strings ("#1f77b4", "none").
struct SvgStyle {
  std::string fill = "none";
  std::string stroke = "none";
  double stroke_width = 1.0;
  double opacity = 1.0;
  bool crisp_edges = false;  ///< `shape-rendering="crispEdges"`: no seams between tiles
  double stroke_opacity = 1.0;
  /// `vector-effect="non-scaling-stroke"`: the stroke keeps its width in a scaled group.
  bool non_scaling_stroke = false;
};

/// What names an element for a script or a style sheet: its `id`, `class` and
/// `data-*` attributes (each name without the "data-" prefix, with its value as
/// text), written before the element's geometry. Empty parts are left out.
struct SvgTags {
  std::string id = {};
  std::string class_name = {};
  std::vector<std::pair<std::string, std::string>> data = {};
};

/// Where a text's anchor point is along the text (SVG `text-anchor`).
enum class SvgTextAnchor { kStart, kMiddle, kEnd };

/// A minimal SVG 1.1 document builder: shapes are appended in drawing order, in
/// user units with x right and y down over a `width` x `height` view box. Numbers
/// are written with enough digits for micrometre geometry; text is XML-escaped.
class SvgDocument {
 public:
  /// @throws std::invalid_argument naming a side that is not positive and finite.
  SvgDocument(double width, double height);

  double width() const { return width_; }
  double height() const { return height_; }

  void Line(Vec2 a, Vec2 b, const SvgStyle& style);
  void Polyline(std::span<const Vec2> points, const SvgStyle& style, const SvgTags& tags = {});
  void Polygon(std::span<const Vec2> points, const SvgStyle& style, const SvgTags& tags = {});
  void Circle(Vec2 centre, double radius, const SvgStyle& style, const SvgTags& tags = {});
  /// The axis-aligned rectangle with corners `min` and `max`.
  void Rect(Vec2 min, Vec2 max, const SvgStyle& style, const SvgTags& tags = {});
  /// `text` at `anchor` (vertically centred on it), `size` user units high; turned a
  /// quarter turn counter-clockwise about the anchor when `vertical`.
  void Text(Vec2 anchor, std::string_view text, double size, SvgTextAnchor align, bool vertical,
            std::string_view colour, const SvgTags& tags = {});
  /// Opens a `<g>` group (with an optional id); groups nest until `EndGroup`.
  void BeginGroup(std::string_view id = {});
  /// Opens a group whose content is drawn in coordinates mapped by x' = scale.x x +
  /// offset.x, y' = scale.y y + offset.y (a negative scale.y turns y up).
  void BeginMappedGroup(Vec2 scale, Vec2 offset);
  /// Closes the innermost open group.
  /// @throws std::logic_error when no group is open.
  void EndGroup();

  /// The document text. Closes any group left open.
  std::string ToString() const;
  /// The `<svg>` element alone, with `tags` on it, for a page that embeds it (HTML):
  /// no XML declaration. Closes any group left open.
  std::string ElementString(const SvgTags& tags) const;
  /// Writes `ToString()` to `path`.
  /// @throws std::runtime_error naming `path` when it cannot be written.
  void WriteFile(const std::string& path) const;

 private:
  // The <svg> element with `version` (an attribute with its leading space, or empty)
  // and `tags`.
  std::string Root(std::string_view version, const SvgTags& tags) const;

  double width_ = 0;
  double height_ = 0;
  int open_groups_ = 0;
  std::string body_;
};

/// `v` as the document writes numbers: rounded to 0.001, in its shortest form.
std::string SvgNumber(double v);

/// `text` with the five XML special characters escaped.
std::string XmlEscape(std::string_view text);

}  // namespace microdex
