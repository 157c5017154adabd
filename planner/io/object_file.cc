#include "planner/io/object_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "planner/io/builtin_objects.h"
#include "planner/io/drawing_outline.h"
#include "planner/io/file_problem.h"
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

ObjectShape ReadByExtension(const std::string& path, const std::string& text) {
  const std::filesystem::path file(path);
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  ObjectShape shape;
  if (extension == ".json") {
    shape = ParseObjectJson(text);
  } else if (extension == ".svg") {
    shape.points_um = internal::ReadSvgOutline(text);
    // SVG's y axis points down; `0.0 - y` (not `-y`) keeps zeros positive.
    for (Vec2& p : shape.points_um) p.y = 0.0 - p.y;
  } else if (extension == ".dxf") {
    shape.points_um = internal::ReadDxfOutline(text);
  } else {
    throw std::invalid_argument("unknown extension '" + extension +
                                "' (expected .json, .svg or .dxf)");
  }
  if (shape.name.empty()) shape.name = file.stem().string();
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

ObjectShape ReadObjectFile(const std::string& path) {
  const std::optional<std::string> text = internal::ReadFileText(path);
  if (!text) throw std::invalid_argument(UnreadableFileMessage("object file", path));
  try {
    return ReadByExtension(path, *text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("object file '" + path + "': " + e.what());
  }
}

ObjectShape ResolveObject(const std::string& spec) {
  if (spec.starts_with(kBuiltinPrefix)) return BuiltinObject(spec.substr(kBuiltinPrefix.size()));
  return ReadObjectFile(spec);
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
