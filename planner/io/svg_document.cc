#include "planner/io/svg_document.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "planner/base/file_io.h"

namespace microdex {
namespace {

// Rounded to 0.001 user units, so that equal geometry gives equal text.
std::string Num(double v) {
  const double rounded = std::round(v * 1000.0) / 1000.0;
  return fmt::format("{:.10g}", rounded == 0.0 ? 0.0 : rounded);
}

std::string StyleAttributes(const SvgStyle& style) {
  std::string out = " fill=\"" + XmlEscape(style.fill) + "\" stroke=\"" + XmlEscape(style.stroke) + "\"";
  if (style.stroke != "none") out += " stroke-width=\"" + Num(style.stroke_width) + "\"";
  if (style.opacity != 1.0) out += " opacity=\"" + Num(style.opacity) + "\"";
  if (style.crisp_edges) out += " shape-rendering=\"crispEdges\"";
  return out;
}

std::string PointList(std::span<const Vec2> points) {
  std::string out;
  for (const Vec2& p : points) {
    if (!out.empty()) out += ' ';
    out += Num(p.x) + "," + Num(p.y);
  }
  return out;
}

}  // namespace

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
    throw std::invalid_argument("SVG width must be positive, got " + Num(width));
  }
  if (!(height > 0) || !std::isfinite(height)) {
    throw std::invalid_argument("SVG height must be positive, got " + Num(height));
  }
}

void SvgDocument::Line(Vec2 a, Vec2 b, const SvgStyle& style) {
  body_ += "<line x1=\"" + Num(a.x) + "\" y1=\"" + Num(a.y) + "\" x2=\"" + Num(b.x) +
           "\" y2=\"" + Num(b.y) + "\"" + StyleAttributes(style) + "/>\n";
}

void SvgDocument::Polyline(std::span<const Vec2> points, const SvgStyle& style) {
  body_ += "<polyline points=\"" + PointList(points) + "\"" + StyleAttributes(style) + "/>\n";
}

void SvgDocument::Polygon(std::span<const Vec2> points, const SvgStyle& style) {
  body_ += "<polygon points=\"" + PointList(points) + "\"" + StyleAttributes(style) + "/>\n";
}

void SvgDocument::Circle(Vec2 centre, double radius, const SvgStyle& style) {
  body_ += "<circle cx=\"" + Num(centre.x) + "\" cy=\"" + Num(centre.y) + "\" r=\"" +
           Num(radius) + "\"" + StyleAttributes(style) + "/>\n";
}

void SvgDocument::Rect(Vec2 min, Vec2 max, const SvgStyle& style) {
  body_ += "<rect x=\"" + Num(min.x) + "\" y=\"" + Num(min.y) + "\" width=\"" +
           Num(max.x - min.x) + "\" height=\"" + Num(max.y - min.y) + "\"" +
           StyleAttributes(style) + "/>\n";
}

void SvgDocument::Text(Vec2 anchor, std::string_view text, double size, SvgTextAnchor align,
                       bool vertical, std::string_view colour) {
  static constexpr const char* kAnchors[] = {"start", "middle", "end"};
  body_ += "<text x=\"" + Num(anchor.x) + "\" y=\"" + Num(anchor.y) +
           "\" font-family=\"monospace\" font-size=\"" + Num(size) + "\" text-anchor=\"" +
           kAnchors[static_cast<int>(align)] + "\" dy=\"0.35em\" fill=\"" +
           XmlEscape(colour) + "\"";
  if (vertical) body_ += " transform=\"rotate(-90 " + Num(anchor.x) + " " + Num(anchor.y) + ")\"";
  body_ += '>';
  body_ += XmlEscape(text);
  body_ += "</text>\n";
}

void SvgDocument::BeginGroup(std::string_view id) {
  body_ += id.empty() ? std::string("<g>\n") : "<g id=\"" + XmlEscape(id) + "\">\n";
  ++open_groups_;
}

void SvgDocument::EndGroup() {
  if (open_groups_ == 0) throw std::logic_error("SvgDocument::EndGroup without an open group");
  body_ += "</g>\n";
  --open_groups_;
}

std::string SvgDocument::ToString() const {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                    "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
                    Num(width_) + "\" height=\"" + Num(height_) + "\" viewBox=\"0 0 " +
                    Num(width_) + " " + Num(height_) + "\">\n";
  out += body_;
  for (int i = 0; i < open_groups_; ++i) out += "</g>\n";
  out += "</svg>\n";
  return out;
}

void SvgDocument::WriteFile(const std::string& path) const {
  microdex::WriteFile(path, ToString());
}

}  // namespace microdex
