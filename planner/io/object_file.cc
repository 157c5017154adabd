#include "planner/io/object_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <utility>

#include "planner/base/number_text.h"
#include "planner/base/file_io.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/drawing_outline.h"
#include "planner/io/json_values.h"

namespace microdex {
namespace {

using nlohmann::json;

const char* ListKey(ContourKind kind) {
  return kind == ContourKind::kPolygon ? "vertices_um" : "points_um";
}

std::vector<Vec2> ReadPointList(const std::string& key, const json& value) {
  if (!value.is_array()) {
    throw std::invalid_argument(key + " must be a list of [x, y], got " +
                                internal::DescribeJson(value));
  }
  std::vector<Vec2> points;
  points.reserve(value.size());
  for (size_t i = 0; i < value.size(); ++i) {
    points.push_back(internal::ReadPoint(key + "[" + std::to_string(i) + "]", value[i]));
  }
  return points;
}

/// The lower-case extension of `path` (".svg").
std::string LowerExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return extension;
}

/// A drawing's path and the outline that "PATH.svg#NAME" or "PATH.dxf#NAME" picks;
/// any other path as it is, with no selector.
std::pair<std::string, std::string> SplitSelector(const std::string& spec) {
  const size_t hash = spec.rfind('#');
  if (hash == std::string::npos) return {spec, ""};
  const std::string file = spec.substr(0, hash);
  const std::string extension = LowerExtension(file);
  if (extension != ".svg" && extension != ".dxf") return {spec, ""};
  return {file, spec.substr(hash + 1)};
}

void CheckReadOptions(const ObjectReadOptions& options) {
  if (options.um_per_unit && !(*options.um_per_unit > 0 && std::isfinite(*options.um_per_unit))) {
    throw std::invalid_argument("um per drawing unit must be a positive number, got " +
                                NumberText(*options.um_per_unit));
  }
  if (!(options.chordal_tolerance_um > 0 && std::isfinite(options.chordal_tolerance_um))) {
    throw std::invalid_argument("chordal tolerance must be a positive number of um, got " +
                                NumberText(options.chordal_tolerance_um));
  }
}

ObjectShape ReadByExtension(const std::string& path, const std::string& selector,
                            const std::string& text, const ObjectReadOptions& options) {
  const std::string extension = LowerExtension(path);
  if (extension == ".json") return ParseObjectJson(text);
  ObjectShape shape;
  internal::DrawingOutline outline;
  if (extension == ".svg") {
    outline = internal::ReadSvgOutline(text, options, selector);
  } else if (extension == ".dxf") {
    outline = internal::ReadDxfOutline(text, options, selector);
  } else {
    throw std::invalid_argument("unknown extension '" + extension +
                                "' (expected .json, .svg or .dxf)");
  }
  shape.kind = outline.curved ? ContourKind::kCurve : ContourKind::kPolygon;
  shape.points_um = std::move(outline.points_um);
  return shape;
}

}  // namespace

ObjectShape ParseObjectJson(std::string_view text) {
  const json document = internal::ParseJson(text, "object JSON");
  if (!document.is_object()) {
    throw std::invalid_argument("object JSON must be an object, got " +
                                internal::DescribeJson(document));
  }
  ObjectShape shape;
  if (!document.contains("kind")) {
    throw std::invalid_argument("object JSON needs \"kind\" (\"polygon\" or \"curve\")");
  }
  const json& kind = document["kind"];
  if (kind == "polygon") {
    shape.kind = ContourKind::kPolygon;
  } else if (kind == "curve") {
    shape.kind = ContourKind::kCurve;
  } else {
    throw std::invalid_argument("kind must be \"polygon\" or \"curve\", got " +
                                internal::DescribeJson(kind));
  }
  const std::string list_key = ListKey(shape.kind);
  if (!document.contains(list_key)) {
    throw std::invalid_argument("object JSON of kind " + kind.get<std::string>() + " needs \"" +
                                list_key + "\"");
  }
  for (const auto& [key, value] : document.items()) {
    if (key == "name") {
      if (!value.is_string()) {
        throw std::invalid_argument("name must be a string, got " + internal::DescribeJson(value));
      }
      shape.name = value.get<std::string>();
    } else if (key == list_key) {
      shape.points_um = ReadPointList(key, value);
    } else if (key != "kind") {
      throw std::invalid_argument("unknown key \"" + key + "\" in object JSON of kind " +
                                  kind.get<std::string>() + " (expected name, kind, " + list_key +
                                  ")");
    }
  }
  return shape;
}

ObjectShape ReadObjectFile(const std::string& spec, const ObjectReadOptions& options) {
  CheckReadOptions(options);
  const auto [path, selector] = SplitSelector(spec);
  const std::string text = ReadFile(path, "object file");
  try {
    ObjectShape shape = ReadByExtension(path, selector, text, options);
    if (shape.name.empty()) shape.name = std::filesystem::path(path).stem().string();
    return shape;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("object file '" + spec + "': " + e.what());
  }
}

ObjectShape ResolveObject(const std::string& spec, const ObjectReadOptions& options) {
  if (spec.starts_with(kBuiltinPrefix)) return BuiltinObject(spec.substr(kBuiltinPrefix.size()));
  return ReadObjectFile(spec, options);
}

std::string ObjectToJson(const ObjectShape& shape) {
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const Vec2& p : shape.points_um) points.push_back({p.x, p.y});
  nlohmann::ordered_json document;
  document["name"] = shape.name;
  document["kind"] = shape.kind == ContourKind::kPolygon ? "polygon" : "curve";
  document[ListKey(shape.kind)] = std::move(points);
  return document.dump();
}

}  // namespace microdex
