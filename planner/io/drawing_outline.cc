#include "planner/io/drawing_outline.h"

#include <cctype>
#include <charconv>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace microdex::internal {
namespace {

bool IsSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::string_view Trim(std::string_view text) {
  while (!text.empty() && IsSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && IsSpace(text.back())) text.remove_suffix(1);
  return text;
}

/// Parses a number at `pos` after skipping white space and commas; empty if none.
std::optional<double> NextNumber(std::string_view text, size_t& pos) {
  while (pos < text.size() && (IsSpace(text[pos]) || text[pos] == ',')) ++pos;
  size_t start = pos;
  if (start < text.size() && text[start] == '+') ++start;  // from_chars rejects '+'
  double value = 0;
  const auto [end, error] = std::from_chars(text.data() + start, text.data() + text.size(), value);
  if (error != std::errc()) return std::nullopt;
  pos = end - text.data();
  return value;
}

struct SvgElement {
  std::string name;
  std::map<std::string, std::string, std::less<>> attributes;
};

/// Reads the attributes of the start tag whose name ends before `pos`.
SvgElement ReadAttributes(std::string name, std::string_view svg, size_t pos) {
  SvgElement element{std::move(name), {}};
  while (true) {
    while (pos < svg.size() && IsSpace(svg[pos])) ++pos;
    if (pos >= svg.size()) break;
    if (svg[pos] == '>' || svg[pos] == '/') return element;
    const size_t name_start = pos;
    while (pos < svg.size() && svg[pos] != '=' && svg[pos] != '>' && !IsSpace(svg[pos])) ++pos;
    const std::string attribute(svg.substr(name_start, pos - name_start));
    while (pos < svg.size() && IsSpace(svg[pos])) ++pos;
    if (pos >= svg.size() || svg[pos] != '=') continue;  // an attribute without a value
    ++pos;
    while (pos < svg.size() && IsSpace(svg[pos])) ++pos;
    if (pos >= svg.size() || (svg[pos] != '"' && svg[pos] != '\'')) {
      throw std::invalid_argument("svg attribute " + attribute + " of <" + element.name +
                                  "> has no quoted value");
    }
    const size_t value_end = svg.find(svg[pos], pos + 1);
    if (value_end == std::string_view::npos) break;
    element.attributes[attribute] = std::string(svg.substr(pos + 1, value_end - pos - 1));
    pos = value_end + 1;
  }
  throw std::invalid_argument("svg <" + element.name + "> element is not terminated");
}

/// The first <polygon> or <path> element (namespace prefixes allowed), skipping comments.
SvgElement FirstShapeElement(std::string_view svg) {
  size_t pos = 0;
  while ((pos = svg.find('<', pos)) != std::string_view::npos) {
    if (svg.substr(pos, 4) == "<!--") {
      pos = svg.find("-->", pos);
      if (pos == std::string_view::npos) break;
      continue;
    }
    size_t end = ++pos;
    while (end < svg.size() && !IsSpace(svg[end]) && svg[end] != '>' && svg[end] != '/') ++end;
    std::string_view name = svg.substr(pos, end - pos);
    if (const size_t colon = name.rfind(':'); colon != std::string_view::npos) {
      name.remove_prefix(colon + 1);
    }
    if (name == "polygon" || name == "path") return ReadAttributes(std::string(name), svg, end);
  }
  throw std::invalid_argument("svg has no <polygon> or <path> element");
}

std::vector<Vec2> ParsePolygonPoints(std::string_view points) {
  std::vector<double> numbers;
  size_t pos = 0;
  while (const auto number = NextNumber(points, pos)) numbers.push_back(*number);
  if (!Trim(points.substr(pos)).empty()) {
    throw std::invalid_argument("svg <polygon> points has a non-number at \"" +
                                std::string(points.substr(pos, 20)) + "\"");
  }
  if (numbers.size() % 2 != 0) {
    throw std::invalid_argument("svg <polygon> points must hold x, y pairs, got " +
                                std::to_string(numbers.size()) + " numbers");
  }
  std::vector<Vec2> result;
  for (size_t i = 0; i < numbers.size(); i += 2) result.push_back({numbers[i], numbers[i + 1]});
  return result;
}

// SVG 1.1 section 8.3: path data, restricted to M L H V Z.
std::vector<Vec2> ParsePathData(std::string_view d) {
  std::vector<Vec2> points;
  Vec2 current;
  char command = 0;
  bool closed = false;
  size_t pos = 0;
  const auto number = [&]() {
    const auto value = NextNumber(d, pos);
    if (!value) {
      throw std::invalid_argument(std::string("svg path command '") + command +
                                  "' needs a number at offset " + std::to_string(pos));
    }
    return *value;
  };
  while (true) {
    while (pos < d.size() && (IsSpace(d[pos]) || d[pos] == ',')) ++pos;
    if (pos == d.size()) break;
    const char c = d[pos];
    if (std::isalpha(static_cast<unsigned char>(c))) {
      ++pos;
      if (closed) {
        throw std::invalid_argument(std::string("svg path: only one closed subpath is "
                                                "supported, got '") +
                                    c + "' after Z");
      }
      if (std::string_view("MmLlHhVvZz").find(c) == std::string_view::npos) {
        throw std::invalid_argument(std::string("svg path command '") + c +
                                    "' is not supported (only M L H V Z)");
      }
      if ((c == 'M' || c == 'm') != points.empty()) {
        throw std::invalid_argument(
            points.empty() ? std::string("svg path must start with M or m, got '") + c + "'"
                           : "svg path: only one subpath is supported, got a second M");
      }
      closed = c == 'Z' || c == 'z';
      command = c;
      continue;
    }
    if (command == 0 || closed) {
      throw std::invalid_argument("svg path: number without a command at offset " +
                                  std::to_string(pos));
    }
    const bool relative = std::islower(static_cast<unsigned char>(command)) != 0;
    const Vec2 origin = relative ? current : Vec2{};
    switch (std::tolower(static_cast<unsigned char>(command))) {
      case 'h':
        current.x = origin.x + number();
        break;
      case 'v':
        current.y = origin.y + number();
        break;
      default: {  // m, l; coordinates after a moveto are linetos
        const double x = number();
        current = origin + Vec2{x, number()};
        if (command == 'M') command = 'L';
        if (command == 'm') command = 'l';
      }
    }
    points.push_back(current);
  }
  if (points.empty()) throw std::invalid_argument("svg path has no points");
  return points;
}

double DxfNumber(std::string_view value, int code, size_t line) {
  double result = 0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), result);
  if (error != std::errc() || end != value.data() + value.size()) {
    throw std::invalid_argument("dxf group " + std::to_string(code) + " value \"" +
                                std::string(value) + "\" on line " + std::to_string(line) +
                                " is not a number");
  }
  return result;
}

}  // namespace

std::vector<Vec2> ReadSvgOutline(std::string_view svg) {
  const SvgElement element = FirstShapeElement(svg);
  if (element.attributes.contains("transform")) {
    throw std::invalid_argument("svg <" + element.name +
                                "> has a transform attribute, which is not supported");
  }
  const char* attribute = element.name == "polygon" ? "points" : "d";
  const auto it = element.attributes.find(attribute);
  if (it == element.attributes.end()) {
    throw std::invalid_argument("svg <" + element.name + "> has no " + attribute + " attribute");
  }
  return element.name == "polygon" ? ParsePolygonPoints(it->second) : ParsePathData(it->second);
}

// DXF reference, LWPOLYLINE: group 10/20 vertex x/y, 42 bulge, 90 vertex count.
std::vector<Vec2> ReadDxfOutline(std::string_view dxf) {
  std::vector<std::string_view> lines;
  for (size_t start = 0; start <= dxf.size();) {
    size_t end = dxf.find('\n', start);
    if (end == std::string_view::npos) end = dxf.size();
    lines.push_back(Trim(dxf.substr(start, end - start)));
    start = end + 1;
  }
  size_t i = 0;
  while (i + 1 < lines.size() && !(lines[i] == "0" && lines[i + 1] == "LWPOLYLINE")) i += 2;
  if (i + 1 >= lines.size()) throw std::invalid_argument("dxf has no LWPOLYLINE entity");
  std::vector<Vec2> points;
  size_t y_count = 0;
  std::optional<double> declared_count;
  for (i += 2; i + 1 < lines.size() && lines[i] != "0"; i += 2) {
    int code = 0;
    const std::string_view code_text = lines[i];
    const auto [end, error] =
        std::from_chars(code_text.data(), code_text.data() + code_text.size(), code);
    if (error != std::errc() || end != code_text.data() + code_text.size()) {
      throw std::invalid_argument("dxf group code \"" + std::string(code_text) + "\" on line " +
                                  std::to_string(i + 1) + " is not an integer");
    }
    if (code != 10 && code != 20 && code != 42 && code != 90) continue;
    const double value = DxfNumber(lines[i + 1], code, i + 2);
    if (code == 10) {
      points.push_back({value, 0});
    } else if (code == 20 && y_count < points.size()) {
      points[y_count++].y = value;
    } else if (code == 20) {
      throw std::invalid_argument("dxf LWPOLYLINE has a y (group 20) without an x on line " +
                                  std::to_string(i + 2));
    } else if (code == 42 && value != 0) {
      throw std::invalid_argument("dxf LWPOLYLINE arcs are not supported, got bulge " +
                                  std::string(lines[i + 1]) + " on line " + std::to_string(i + 2));
    } else if (code == 90) {
      declared_count = value;
    }
  }
  if (y_count != points.size()) {
    throw std::invalid_argument("dxf LWPOLYLINE vertex " + std::to_string(y_count) +
                                " has no y (group 20)");
  }
  if (declared_count && *declared_count != static_cast<double>(points.size())) {
    throw std::invalid_argument("dxf LWPOLYLINE declares " +
                                std::to_string(static_cast<long long>(*declared_count)) +
                                " vertices (group 90) but lists " + std::to_string(points.size()));
  }
  return points;
}

}  // namespace microdex::internal
