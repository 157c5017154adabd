#include "planner/figures/svg_document.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "planner/base/file_io.h"

namespace microdex {
namespace {

std::string StyleAttributes(const SvgStyle& style) {
  std::string out = " fill=\"" + XmlEscape(style.fill) + "\" stroke=\"" + XmlEscape(style.stroke) + "\"";
  if (style.stroke != "none") out += " stroke-width=\"" + SvgNumber(style.stroke_width) + "\"";
  if (style.opacity != 1.0) out += " opacity=\"" + SvgNumber(style.opacity) + "\"";
  if (style.crisp_edges) out += " shape-rendering=\"crispEdges\"";
  if (style.stroke_opacity != 1.0) out += " stroke-opacity=\"" + SvgNumber(style.stroke_opacity) + "\"";
  if (style.non_scaling_stroke) out += " vector-effect=\"non-scaling-stroke\"";
  return out;
}

// The attributes of `tags`, each with its leading space.
std::string TagAttributes(const SvgTags& tags) {
  std::string out;
  if (!tags.id.empty()) out += " id=\"" + XmlEscape(tags.id) + "\"";
  if (!tags.class_name.empty()) out += " class=\"" + XmlEscape(tags.class_name) + "\"";
  for (const auto& [name, value] : tags.data) {
    out += " data-" + XmlEscape(name) + "=\"" + XmlEscape(value) + "\"";
  }
  return out;
}

std::string PointList(std::span<const Vec2> points) {
  std::string out;
  for (const Vec2& p : points) {
    if (!out.empty()) out += ' ';
    out += SvgNumber(p.x) + "," + SvgNumber(p.y);
  }
  return out;
}

}  // namespace

// Rounded to 0.001 user units, so that equal geometry gives equal text.
std::string SvgNumber(double v) {
  const double rounded = std::round(v * 1000.0) / 1000.0;
  return fmt::format("{:.10g}", rounded == 0.0 ? 0.0 : rounded);
}

std::string XmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgDocument::SvgDocument(double width, double height) : width_(width), height_(height) {
  if (!(width > 0) || !std::isfinite(width)) {
    throw std::invalid_argument("SVG width must be positive, got " + SvgNumber(width));
  }
  if (!(height > 0) || !std::isfinite(height)) {
    throw std::invalid_argument("SVG height must be positive, got " + SvgNumber(height));
  }
}

void SvgDocument::Line(Vec2 a, Vec2 b, const SvgStyle& style) {
  body_ += "<line x1=\"" + SvgNumber(a.x) + "\" y1=\"" + SvgNumber(a.y) + "\" x2=\"" + SvgNumber(b.x) +
           "\" y2=\"" + SvgNumber(b.y) + "\"" + StyleAttributes(style) + "/>\n";
}

void SvgDocument::Polyline(std::span<const Vec2> points, const SvgStyle& style,
                           const SvgTags& tags) {
  body_ += "<polyline" + TagAttributes(tags) + " points=\"" + PointList(points) + "\"" +
           StyleAttributes(style) + "/>\n";
}

void SvgDocument::Polygon(std::span<const Vec2> points, const SvgStyle& style,
                          const SvgTags& tags) {
  body_ += "<polygon" + TagAttributes(tags) + " points=\"" + PointList(points) + "\"" +
           StyleAttributes(style) + "/>\n";
}

void SvgDocument::Circle(Vec2 centre, double radius, const SvgStyle& style, const SvgTags& tags) {
  body_ += "<circle" + TagAttributes(tags) + " cx=\"" + SvgNumber(centre.x) + "\" cy=\"" +
           SvgNumber(centre.y) + "\" r=\"" + SvgNumber(radius) + "\"" + StyleAttributes(style) + "/>\n";
}

void SvgDocument::Rect(Vec2 min, Vec2 max, const SvgStyle& style, const SvgTags& tags) {
  body_ += "<rect" + TagAttributes(tags) + " x=\"" + SvgNumber(min.x) + "\" y=\"" + SvgNumber(min.y) +
           "\" width=\"" +
           SvgNumber(max.x - min.x) + "\" height=\"" + SvgNumber(max.y - min.y) + "\"" +
           StyleAttributes(style) + "/>\n";
}

void SvgDocument::Text(Vec2 anchor, std::string_view text, double size, SvgTextAnchor align,
                       bool vertical, std::string_view colour, const SvgTags& tags) {
  static constexpr const char* kAnchors[] = {"start", "middle", "end"};
  body_ += "<text" + TagAttributes(tags) + " x=\"" + SvgNumber(anchor.x) + "\" y=\"" + SvgNumber(anchor.y) +
           "\" font-family=\"monospace\" font-size=\"" + SvgNumber(size) + "\" text-anchor=\"" +
           kAnchors[static_cast<int>(align)] + "\" dy=\"0.35em\" fill=\"" +
           XmlEscape(colour) + "\"";
  if (vertical) body_ += " transform=\"rotate(-90 " + SvgNumber(anchor.x) + " " + SvgNumber(anchor.y) + ")\"";
  body_ += '>';
  body_ += XmlEscape(text);
  body_ += "</text>\n";
}

void SvgDocument::BeginGroup(std::string_view id) {
  body_ += id.empty() ? std::string("<g>\n") : "<g id=\"" + XmlEscape(id) + "\">\n";
  ++open_groups_;
}

void SvgDocument::BeginMappedGroup(Vec2 scale, Vec2 offset) {
  body_ += "<g transform=\"matrix(" + SvgNumber(scale.x) + " 0 0 " + SvgNumber(scale.y) + " " + SvgNumber(offset.x) +
           " " + SvgNumber(offset.y) + ")\">\n";
  ++open_groups_;
}

void SvgDocument::EndGroup() {
  if (open_groups_ == 0) throw std::logic_error("SvgDocument::EndGroup without an open group");
  body_ += "</g>\n";
  --open_groups_;
}

std::string SvgDocument::ToString() const {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + Root(" version=\"1.1\"", {});
}

std::string SvgDocument::ElementString(const SvgTags& tags) const { return Root("", tags); }

std::string SvgDocument::Root(std::string_view version, const SvgTags& tags) const {
  std::string out = "<svg" + TagAttributes(tags) + " xmlns=\"http://www.w3.org/2000/svg\"";
  out += version;
  out += " width=\"" + SvgNumber(width_) + "\" height=\"" + SvgNumber(height_) + "\" viewBox=\"0 0 " +
         SvgNumber(width_) + " " + SvgNumber(height_) + "\">\n";
  out += body_;
  for (int i = 0; i < open_groups_; ++i) out += "</g>\n";
  out += "</svg>\n";
  return out;
}

void SvgDocument::WriteFile(const std::string& path) const {
  microdex::WriteFile(path, ToString());
}

}  // namespace microdex
