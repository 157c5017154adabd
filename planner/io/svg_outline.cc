// The SVG reader: one closed outline of a document, as docs/object-formats.md
// describes. pugixml parses the XML (without recursion, so deep nesting cannot
// overflow the stack, and without entity or DTD expansion); this file walks the
// element tree with an explicit stack for the same reason.
#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "planner/geometry/curve_flattening.h"
#include "planner/io/drawing_outline.h"
#include "planner/io/svg_path.h"
#include "planner/io/svg_syntax.h"

namespace microdex::internal {
namespace {

/// Micrometres per CSS pixel (96 pixels per inch).
constexpr double kUmPerPx = 25400.0 / 96.0;

/// A bound on the points of all the shapes of one document, so that hostile input
/// cannot exhaust memory before Contour::Make applies the configured limits.
constexpr size_t kMaxDocumentPoints = 1000000;

/// `text` without the white space around it.
std::string_view Trimmed(std::string_view text) {
  while (!text.empty() && IsSvgSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && IsSvgSpace(text.back())) text.remove_suffix(1);
  return text;
}

/// `text` in lower case (CSS units and keywords ignore ASCII case).
std::string Lower(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return lower;
}

/// Micrometres per unit of an absolute CSS length unit; empty for "" and "%", which
/// state no physical size.
/// @throws std::invalid_argument for a relative unit (em, ex, ...) or an unknown one.
std::optional<double> UmPerLengthUnit(std::string_view unit, std::string_view what) {
  static const std::map<std::string, double, std::less<>> kUnits = {
      {"um", 1.0},          {"mm", 1000.0},       {"cm", 10000.0}, {"q", 250.0},
      {"in", 25400.0},      {"pt", 25400.0 / 72}, {"pc", 25400.0 / 6},
      {"px", kUmPerPx}};
  const std::string lower = Lower(unit);
  if (lower.empty() || lower == "%") return std::nullopt;
  if (const auto it = kUnits.find(lower); it != kUnits.end()) return it->second;
  throw std::invalid_argument("svg " + std::string(what) + " has unit \"" + std::string(unit) +
                              "\", expected one of um mm cm q in pt pc px (or none)");
}

/// "<name> attribute", naming an attribute in messages (built by appending, which
/// keeps GCC 12's false -Wrestrict warning on `"<" + std::string` away).
std::string AttributeName(std::string_view element, std::string_view attribute) {
  std::string text(1, '<');
  text.append(element).append("> ").append(attribute);
  return text;
}

/// A length attribute: its number and its unit, or empty when absent.
struct Length {
  double value = 0;
  std::string unit;
};

std::optional<Length> ReadLength(const pugi::xml_node& element, const char* name) {
  const pugi::xml_attribute attribute = element.attribute(name);
  if (!attribute) return std::nullopt;
  const std::string_view text = attribute.value();
  const std::string what = AttributeName(element.name(), name);
  size_t pos = 0;
  const auto number = NextSvgNumber(text, pos, what);
  const std::string_view unit = Trimmed(text.substr(pos));
  if (!number || unit.find_first_of(" \t\r\n,") != std::string_view::npos) {
    throw std::invalid_argument("svg " + what + " \"" + std::string(text.substr(0, 40)) +
                                "\" is not a length");
  }
  return Length{*number, std::string(unit)};
}

/// A shape's length attribute in user units (a unit-less number or px is one user
/// unit; absolute units convert at 96 px per inch); `fallback` when absent.
/// @throws std::invalid_argument for a percentage (relative to a viewport this
/// reader does not model) or a negative value where `non_negative`.
double UserLength(const pugi::xml_node& element, const char* name, double fallback,
                  bool non_negative) {
  const std::optional<Length> length = ReadLength(element, name);
  if (!length) return fallback;
  const std::string what = AttributeName(element.name(), name);
  if (length->unit == "%") {
    throw std::invalid_argument("svg " + what + " is a percentage, which is not supported");
  }
  const std::optional<double> um = UmPerLengthUnit(length->unit, what);
  const double value = length->value * (um ? *um / kUmPerPx : 1.0);
  if (non_negative && value < 0) {
    throw std::invalid_argument("svg " + what + " must not be negative, got " +
                                std::string(element.attribute(name).value()));
  }
  return value;
}

/// The value of presentation property `name` ("display", "visibility"), in lower case: the style attribute's declaration wins over the
/// attribute of that name (the CSS cascade, without style sheets); empty when neither
/// is given.
std::optional<std::string> Property(const pugi::xml_node& element, std::string_view name) {
  std::optional<std::string_view> value;
  if (const pugi::xml_attribute attribute = element.attribute(std::string(name).c_str())) {
    value = Trimmed(attribute.value());
  }
  const std::string_view style = element.attribute("style").value();
  for (size_t start = 0; start < style.size();) {
    size_t end = style.find(';', start);
    if (end == std::string_view::npos) end = style.size();
    const std::string_view declaration = style.substr(start, end - start);
    start = end + 1;
    const size_t colon = declaration.find(':');
    if (colon == std::string_view::npos || Lower(Trimmed(declaration.substr(0, colon))) != name) {
      continue;
    }
    std::string_view v = Trimmed(declaration.substr(colon + 1));
    if (const size_t bang = v.find('!'); bang != std::string_view::npos) v = Trimmed(v.substr(0, bang));
    value = v;
  }
  if (!value) return std::nullopt;
  return Lower(*value);
}

/// The element's name without an "svg:" prefix; empty for an element of another
/// namespace prefix (Inkscape's sodipodi:namedview...), which SVG does not render.
std::string_view LocalName(const pugi::xml_node& element) {
  std::string_view name = element.name();
  if (name.starts_with("svg:")) return name.substr(4);
  return name.find(':') == std::string_view::npos ? name : std::string_view();
}

/// Line numbers of the document's offsets, for messages.
class LineIndex {
 public:
  explicit LineIndex(std::string_view text) {
    for (size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') newlines_.push_back(i);
    }
  }
  /// The 1-based line of `offset`.
  size_t LineOf(ptrdiff_t offset) const {
    return 1 + (std::upper_bound(newlines_.begin(), newlines_.end(), static_cast<size_t>(offset)) -
                newlines_.begin());
  }

 private:
  std::vector<size_t> newlines_;
};

/// "<path id="body"> on line 12" for messages.
std::string Describe(const pugi::xml_node& element, const LineIndex& lines) {
  std::string text(1, '<');
  text.append(LocalName(element));
  if (const char* id = element.attribute("id").value(); *id != 0) {
    text += " id=\"" + std::string(id).substr(0, 60) + "\"";
  }
  text += ">";
  if (const ptrdiff_t offset = element.offset_debug(); offset >= 0) {
    text += " on line " + std::to_string(lines.LineOf(offset));
  }
  return text;
}

/// Micrometres per user unit along x and y for the root element: the override, else
/// the physical width and height over the viewBox (SVG 1.1 section 7.7-7.8, with
/// preserveAspectRatio's meet, slice or none), else 1 um per user unit.
Vec2 UmPerUserUnit(const pugi::xml_node& root, const ObjectReadOptions& options) {
  if (options.um_per_unit) return {*options.um_per_unit, *options.um_per_unit};
  const auto physical_um = [&](const char* name) -> std::optional<double> {
    const std::optional<Length> length = ReadLength(root, name);
    if (!length) return std::nullopt;
    const std::optional<double> um = UmPerLengthUnit(length->unit, std::string("<svg> ") + name);
    if (!um) return std::nullopt;
    if (!(length->value > 0)) {
      throw std::invalid_argument("svg <svg> " + std::string(name) + " must be positive, got " +
                                  root.attribute(name).value());
    }
    return length->value * *um;
  };
  const std::optional<double> width_um = physical_um("width"), height_um = physical_um("height");
  if (!width_um && !height_um) return {1.0, 1.0};
  std::vector<double> box;
  const std::string_view view_box = root.attribute("viewBox").value();
  size_t pos = 0;
  while (const auto number = NextSvgNumber(view_box, pos, "<svg> viewBox")) box.push_back(*number);
  if (root.attribute("viewBox") && (box.size() != 4 || !(box[2] > 0) || !(box[3] > 0))) {
    throw std::invalid_argument("svg <svg> viewBox \"" + std::string(view_box.substr(0, 60)) +
                                "\" is not min-x min-y width height with a positive size");
  }
  if (box.empty()) return {kUmPerPx, kUmPerPx};  // a user unit is a CSS pixel
  const double sx = width_um ? *width_um / box[2] : *height_um / box[3];
  const double sy = height_um ? *height_um / box[3] : sx;
  const std::string_view aspect = root.attribute("preserveAspectRatio").value();
  if (aspect.find("none") != std::string_view::npos) return {sx, sy};
  const double uniform = aspect.find("slice") != std::string_view::npos ? std::max(sx, sy)
                                                                         : std::min(sx, sy);
  return {uniform, uniform};
}

/// The x, y pairs of a <polygon> or <polyline> points attribute.
std::vector<Vec2> ReadPointList(const pugi::xml_node& element) {
  const std::string_view text = element.attribute("points").value();
  const std::string what = AttributeName(LocalName(element), "points");
  std::vector<double> numbers;
  size_t pos = 0;
  while (const auto number = NextSvgNumber(text, pos, what)) numbers.push_back(*number);
  while (pos < text.size() && (IsSvgSpace(text[pos]) || text[pos] == ',')) ++pos;
  if (pos != text.size()) {
    throw std::invalid_argument("svg " + what + " has a non-number at \"" +
                                std::string(text.substr(pos, 20)) + "\"");
  }
  if (numbers.size() % 2 != 0) {
    throw std::invalid_argument("svg " + what + " must hold x, y pairs, got " +
                                std::to_string(numbers.size()) + " numbers");
  }
  std::vector<Vec2> points;
  for (size_t i = 0; i < numbers.size(); i += 2) points.push_back({numbers[i], numbers[i + 1]});
  return points;
}

/// A <rect> (SVG 1.1 section 9.2), rounded corners as quarter ellipses; empty when
/// its width or height is zero (which disables rendering).
FlatSubpath RectOutline(const pugi::xml_node& element, double tolerance) {
  const double x = UserLength(element, "x", 0, false), y = UserLength(element, "y", 0, false);
  const double w = UserLength(element, "width", 0, true), h = UserLength(element, "height", 0, true);
  if (w == 0 || h == 0) return {};
  const std::optional<double> rx_given =
      element.attribute("rx") ? std::optional(UserLength(element, "rx", 0, true)) : std::nullopt;
  const std::optional<double> ry_given =
      element.attribute("ry") ? std::optional(UserLength(element, "ry", 0, true)) : std::nullopt;
  const double rx = std::min(rx_given.value_or(ry_given.value_or(0)), w / 2);
  const double ry = std::min(ry_given.value_or(rx_given.value_or(0)), h / 2);
  if (rx == 0 || ry == 0) return {{{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}, false};
  FlatSubpath outline{{{x + rx, y}}, true};
  std::vector<Vec2>& p = outline.points;
  const double quarter = std::numbers::pi / 2;
  // Clockwise on screen (y down): top edge, top-right corner, right edge, ...
  p.push_back({x + w - rx, y});
  AppendEllipticalArc({x + w - rx, y + ry}, rx, ry, 0, -quarter, quarter, tolerance, p);
  p.push_back({x + w, y + h - ry});
  AppendEllipticalArc({x + w - rx, y + h - ry}, rx, ry, 0, 0, quarter, tolerance, p);
  p.push_back({x + rx, y + h});
  AppendEllipticalArc({x + rx, y + h - ry}, rx, ry, 0, quarter, quarter, tolerance, p);
  p.push_back({x, y + ry});
  AppendEllipticalArc({x + rx, y + ry}, rx, ry, 0, 2 * quarter, quarter, tolerance, p);
  return outline;
}

/// A <circle> or <ellipse>; empty when a radius is zero.
FlatSubpath EllipseOutline(const pugi::xml_node& element, bool circle, double tolerance) {
  const Vec2 centre{UserLength(element, "cx", 0, false), UserLength(element, "cy", 0, false)};
  const double rx = UserLength(element, circle ? "r" : "rx", 0, true);
  const double ry = circle ? rx : UserLength(element, "ry", 0, true);
  if (rx == 0 || ry == 0) return {};
  FlatSubpath outline{{centre + Vec2{rx, 0}}, true};
  AppendEllipticalArc(centre, rx, ry, 0, 0, 2 * std::numbers::pi, tolerance, outline.points);
  outline.points.pop_back();  // the end point is the start point
  return outline;
}

/// The subpaths of shape element `name` in its user units, curves within `tolerance`.
std::vector<FlatSubpath> ShapeOutlines(const pugi::xml_node& element, std::string_view name,
                                       double tolerance) {
  if (name == "path") return ParseSvgPathData(element.attribute("d").value(), tolerance);
  if (name == "polygon" || name == "polyline") return {{ReadPointList(element), false}};
  if (name == "rect") return {RectOutline(element, tolerance)};
  return {EllipseOutline(element, name == "circle", tolerance)};
}

/// One element to visit: the map from its user units to um (y up) and what it
/// inherits.
struct Visit {
  pugi::xml_node element;
  Affine2 to_um;
  bool hidden = false;    // visibility hidden or collapse, inherited
  bool selected = false;  // the element or an ancestor has the selected id
};

/// Rejects a style sheet that could hide shapes, since this reader does not apply
/// style sheets (it would take a hidden shape for the outline).
void CheckStyleSheet(const pugi::xml_node& style, const LineIndex& lines) {
  std::string text;
  for (const pugi::xml_node child : style.children()) text += child.value();
  if (text.find("display") != std::string::npos || text.find("visibility") != std::string::npos) {
    throw std::invalid_argument("svg " + Describe(style, lines) +
                                " sets display or visibility, which this reader does not apply: "
                                "use the display or style attribute of the elements instead");
  }
}

}  // namespace

DrawingOutline ReadSvgOutline(std::string_view svg, const ObjectReadOptions& options,
                              const std::string& selector) {
  pugi::xml_document document;
  const pugi::xml_parse_result parsed =
      document.load_buffer(svg.data(), svg.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!parsed) {
    throw std::invalid_argument("svg is not well-formed XML: " + std::string(parsed.description()) +
                                " at offset " + std::to_string(parsed.offset));
  }
  const pugi::xml_node root = document.document_element();
  if (LocalName(root) != "svg") {
    throw std::invalid_argument("svg root element must be <svg>, got <" + std::string(root.name()) +
                                ">");
  }
  const LineIndex lines(svg);
  const Vec2 scale = UmPerUserUnit(root, options);
  // SVG's y axis points down; the object's points up.
  const Affine2 root_to_um{scale.x, 0, 0, -scale.y, 0, 0};
  static const std::vector<std::string_view> kShapes = {"path", "polygon", "polyline",
                                                        "rect", "circle",  "ellipse"};
  std::vector<OutlineCandidate> candidates;
  size_t total_points = 0;
  bool selector_found = selector.empty();
  std::vector<Visit> stack = {{root, root_to_um, false, selector.empty()}};
  while (!stack.empty()) {
    Visit visit = stack.back();
    stack.pop_back();
    const pugi::xml_node element = visit.element;
    const std::string_view name = LocalName(element);
    const bool container = name == "svg" || name == "g" || name == "a";
    const bool shape = std::find(kShapes.begin(), kShapes.end(), name) != kShapes.end();
    if (name == "style") CheckStyleSheet(element, lines);
    if (name == "svg" && element != root) {
      throw std::invalid_argument("svg " + Describe(element, lines) +
                                  ": a nested <svg> is not supported");
    }
    // Everything else (defs, clipPath, mask, symbol, marker, pattern, text, use, image,
    // foreign elements...) is not drawn as an outline: skipped with its content.
    if ((!container && !shape) || Property(element, "display") == "none") continue;
    if (const auto visibility = Property(element, "visibility")) {
      if (*visibility == "hidden" || *visibility == "collapse") visit.hidden = true;
      if (*visibility == "visible") visit.hidden = false;
    }
    if (!selector.empty() && selector == element.attribute("id").value()) {
      visit.selected = selector_found = true;
    }
    if (const pugi::xml_attribute transform = element.attribute("transform")) {
      try {
        visit.to_um = visit.to_um * ParseSvgTransform(transform.value());
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(Describe(element, lines) + ": " + e.what());
      }
    }
    if (container) {
      // Pushed in reverse, so that children are visited in document order.
      std::vector<Visit> children;
      for (const pugi::xml_node child : element.children()) {
        // Only elements: comments, CDATA and text are never shapes.
        if (child.type() == pugi::node_element) children.push_back({child, visit.to_um, visit.hidden, visit.selected});
      }
      stack.insert(stack.end(), children.rbegin(), children.rend());
      continue;
    }
    if (visit.hidden || !visit.selected) continue;
    const double stretch = visit.to_um.MaxStretch();
    const double tolerance = stretch > 0 ? options.chordal_tolerance_um / stretch
                                         : options.chordal_tolerance_um;
    std::vector<FlatSubpath> subpaths;
    try {
      subpaths = ShapeOutlines(element, name, tolerance);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(Describe(element, lines) + ": " + e.what());
    }
    for (size_t i = 0; i < subpaths.size(); ++i) {
      OutlineCandidate candidate{Describe(element, lines), {{}, subpaths[i].curved}};
      if (subpaths.size() > 1) candidate.description += " subpath " + std::to_string(i + 1);
      for (const Vec2& p : subpaths[i].points) {
        const Vec2 q = visit.to_um.Apply(p);
        candidate.outline.points_um.push_back({q.x + 0.0, q.y + 0.0});  // + 0.0: no -0
      }
      total_points += candidate.outline.points_um.size();
      if (total_points > kMaxDocumentPoints) {
        throw std::invalid_argument("svg shapes have more than " +
                                    std::to_string(kMaxDocumentPoints) +
                                    " points after flattening");
      }
      candidates.push_back(std::move(candidate));
    }
  }
  if (!selector_found) {
    throw std::invalid_argument("svg has no drawn element with id \"" + selector +
                                "\" (elements inside defs, clipPath, mask, symbol, marker, "
                                "pattern, text or display:none do not count)");
  }
  return SelectOutline(std::move(candidates), selector.empty() ? "svg" : "svg element #" + selector,
                       "Keep one, hide the others (display=\"none\"), or pick one by id: "
                       "FILE.svg#ID.");
}

}  // namespace microdex::internal
