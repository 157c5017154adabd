// The DXF reader: one closed outline of an ASCII DXF file, as docs/object-formats.md
// describes. DXF reference: group codes 0 (entity type), 8 (layer), 10/20 (point),
// 11/21 (second point), 40 (radius), 42 (bulge), 50/51 (angles), 70 (flags),
// 90 (vertex count), 210-230 (extrusion); header variable $INSUNITS.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "planner/geometry/curve_flattening.h"
#include "planner/base/number_text.h"
#include "planner/io/drawing_outline.h"

namespace microdex::internal {
namespace {

/// One group: its code, its value (trimmed) and the line of the value.
struct Group {
  int code = 0;
  std::string_view value;
  size_t line = 0;
};

std::string_view Trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  return text;
}

std::vector<Group> ReadGroups(std::string_view dxf) {
  std::vector<std::string_view> lines;
  for (size_t start = 0; start < dxf.size();) {
    size_t end = dxf.find('\n', start);
    if (end == std::string_view::npos) end = dxf.size();
    lines.push_back(Trim(dxf.substr(start, end - start)));
    start = end + 1;
  }
  std::vector<Group> groups;
  for (size_t i = 0; i + 1 < lines.size(); i += 2) {
    int code = 0;
    const std::string_view text = lines[i];
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), code);
    if (error != std::errc() || end != text.data() + text.size()) {
      throw std::invalid_argument("dxf group code \"" + std::string(text.substr(0, 40)) +
                                  "\" on line " + std::to_string(i + 1) + " is not an integer");
    }
    groups.push_back({code, lines[i + 1], i + 2});
  }
  return groups;
}

double Number(const Group& group) {
  double value = 0;
  const std::string_view text = group.value;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    throw std::invalid_argument("dxf group " + std::to_string(group.code) + " value \"" +
                                std::string(text.substr(0, 40)) + "\" on line " +
                                std::to_string(group.line) + " is not a finite number");
  }
  return value;
}

/// An integer group value (a flag or a count).
long long Integer(const Group& group) {
  const double value = Number(group);
  if (value != std::floor(value) || std::abs(value) > 9e15) {
    throw std::invalid_argument("dxf group " + std::to_string(group.code) + " value \"" +
                                std::string(group.value.substr(0, 40)) + "\" on line " +
                                std::to_string(group.line) + " is not an integer");
  }
  return static_cast<long long>(value);
}

/// Micrometres per drawing unit for $INSUNITS `code` (0, unitless: 1 um).
double UmPerInsUnit(const Group& group) {
  static const double kUm[] = {1.0,     25400.0, 304800.0, 1609344e3, 1000.0, 1e4,   1e6,
                               1e9,     0.0254,  25.4,     914400.0,  1e-4,   1e-3,  1.0,
                               1e5,     1e7,     1e8,      1e15,      1.495978707e17,
                               9.4607304725808e21, 3.0856775814913673e22};
  const long long code = Integer(group);
  if (code < 0 || code >= static_cast<long long>(std::size(kUm))) {
    throw std::invalid_argument("dxf $INSUNITS " + std::string(group.value) + " on line " +
                                std::to_string(group.line) + " is not a unit code (0 to 20)");
  }
  return kUm[code];
}

/// An entity: its type, its groups, and for a POLYLINE its VERTEX entities.
struct Entity {
  std::string_view type;
  size_t line = 0;
  std::vector<Group> groups;
  std::vector<Entity> vertices;

  std::string_view Layer() const {
    for (const Group& g : groups) {
      if (g.code == 8) return g.value;
    }
    return "0";
  }
};

/// A piece of outline in drawing units: its points from start to end, whether it is
/// a closed loop by itself, whether any part of it is curved, and what it came from.
struct Piece {
  std::vector<Vec2> points;
  bool closed = false;
  bool curved = false;
  std::string description;
};

/// The DXF entities of the ENTITIES section (all of them when the file has no
/// sections); BLOCKS and other sections are definitions, not drawings.
std::vector<Entity> ReadEntities(const std::vector<Group>& groups, std::optional<Group>& insunits) {
  bool has_sections = false;
  for (const Group& g : groups) has_sections |= g.code == 0 && g.value == "SECTION";
  std::vector<Entity> entities;
  std::string_view section;
  for (size_t i = 0; i < groups.size(); ++i) {
    const Group& g = groups[i];
    if (g.code == 0 && g.value == "SECTION" && i + 1 < groups.size() && groups[i + 1].code == 2) {
      section = groups[++i].value;
      continue;
    }
    if (g.code == 9 && g.value == "$INSUNITS" && i + 1 < groups.size()) insunits = groups[i + 1];
    if (has_sections && section != "ENTITIES") continue;
    if (g.code == 0) {
      if (g.value == "VERTEX" && !entities.empty() && entities.back().type == "POLYLINE") {
        entities.back().vertices.push_back({g.value, g.line, {}, {}});
      } else {
        entities.push_back({g.value, g.line, {}, {}});
      }
    } else if (!entities.empty()) {
      Entity& e = entities.back();
      (e.type == "POLYLINE" && !e.vertices.empty() ? e.vertices.back() : e).groups.push_back(g);
    }
  }
  return entities;
}

/// The entity's value of group `code`, or `fallback` when it has none.
double Value(const Entity& entity, int code, double fallback) {
  for (const Group& g : entity.groups) {
    if (g.code == code) return Number(g);
  }
  return fallback;
}

/// The entity's flags (group 70), 0 when it has none.
long long Flags(const Entity& entity) {
  for (const Group& g : entity.groups) {
    if (g.code == 70) return Integer(g);
  }
  return 0;
}

/// "ARC on line 30 (layer CUT)", for messages.
std::string Describe(const Entity& entity) {
  return std::string(entity.type) + " on line " + std::to_string(entity.line) + " (layer " +
         std::string(entity.Layer().substr(0, 60)) + ")";
}

/// The sign of x of the entity's object coordinate system: -1 for the extrusion
/// (0, 0, -1) that mirrored drawings carry (the arbitrary axis algorithm then gives
/// an x axis of (-1, 0, 0)), 1 for the default (0, 0, 1).
/// @throws std::invalid_argument for an entity outside the XY plane.
double OcsXSign(const Entity& entity) {
  const double x = Value(entity, 210, 0), y = Value(entity, 220, 0), z = Value(entity, 230, 1);
  if (x == 0 && y == 0 && z != 0) return z > 0 ? 1.0 : -1.0;
  throw std::invalid_argument("dxf " + Describe(entity) + " has extrusion (" + NumberText(x) +
                              ", " + NumberText(y) + ", " + NumberText(z) +
                              "): only drawings in the XY plane are supported");
}

/// The arc of bulge `bulge` from `from` to `to` (the tangent of a quarter of its
/// included angle, positive counter-clockwise), flattened onto `out`.
void AppendBulge(Vec2 from, Vec2 to, double bulge, double tolerance, std::vector<Vec2>& out) {
  if (bulge == 0 || from == to) {
    out.push_back(to);
    return;
  }
  const Vec2 chord = to - from;
  // The centre lies on the chord's perpendicular bisector, (1 - b^2) / (4 b) chords
  // to its left.
  const Vec2 centre = 0.5 * (from + to) + ((1 - bulge * bulge) / (4 * bulge)) * Vec2{-chord.y, chord.x};
  const double radius = Norm(from - centre);
  const Vec2 start = from - centre;
  AppendEllipticalArc(centre, radius, radius, 0, std::atan2(start.y, start.x),
                      4 * std::atan(bulge), tolerance, out);
  out.back() = to;  // exactly, without the rounding of the parametric form
}

/// A polyline's vertices with their bulges, flattened.
Piece PolylinePiece(const std::vector<Vec2>& vertices, const std::vector<double>& bulges,
                    bool closed, double tolerance, std::string description) {
  Piece piece{{}, closed, false, std::move(description)};
  if (vertices.empty()) return piece;
  piece.points.push_back(vertices.front());
  const size_t segments = closed ? vertices.size() : vertices.size() - 1;
  for (size_t i = 0; i < segments; ++i) {
    const Vec2 to = vertices[(i + 1) % vertices.size()];
    piece.curved |= bulges[i] != 0;
    AppendBulge(vertices[i], to, bulges[i], tolerance, piece.points);
  }
  if (closed) piece.points.pop_back();  // back at the first vertex
  return piece;
}

Piece LwpolylinePiece(const Entity& entity, double tolerance) {
  std::vector<Vec2> vertices;
  std::vector<double> bulges;
  size_t y_count = 0;
  std::optional<Group> declared;
  for (const Group& g : entity.groups) {
    if (g.code == 10) {
      vertices.push_back({Number(g), 0});
      bulges.push_back(0);
    } else if (g.code == 20) {
      if (y_count >= vertices.size()) {
        throw std::invalid_argument("dxf LWPOLYLINE has a y (group 20) without an x on line " +
                                    std::to_string(g.line));
      }
      vertices[y_count++].y = Number(g);
    } else if (g.code == 42 && !vertices.empty()) {
      bulges.back() = Number(g);
    } else if (g.code == 90) {
      declared = g;
    }
  }
  if (y_count != vertices.size()) {
    throw std::invalid_argument("dxf LWPOLYLINE vertex " + std::to_string(y_count) +
                                " has no y (group 20)");
  }
  if (declared && Integer(*declared) != static_cast<long long>(vertices.size())) {
    throw std::invalid_argument("dxf LWPOLYLINE declares " + std::string(declared->value) +
                                " vertices (group 90 on line " + std::to_string(declared->line) +
                                ") but lists " + std::to_string(vertices.size()));
  }
  const double x_sign = OcsXSign(entity);
  for (Vec2& v : vertices) v.x *= x_sign;
  for (double& b : bulges) b *= x_sign;  // a mirror turns counter-clockwise arcs clockwise
  return PolylinePiece(vertices, bulges, (Flags(entity) & 1) != 0, tolerance, Describe(entity));
}

Piece OldPolylinePiece(const Entity& entity, double tolerance) {
  const long long flags = Flags(entity);
  if (flags & (16 | 64)) {
    throw std::invalid_argument("dxf " + Describe(entity) +
                                " is a polygon mesh or polyface mesh, not an outline");
  }
  const double x_sign = (flags & 8) ? 1.0 : OcsXSign(entity);  // a 3D polyline is in world coordinates
  std::vector<Vec2> vertices;
  std::vector<double> bulges;
  for (const Entity& vertex : entity.vertices) {
    // Flag 16: a spline frame control point, not on the curve.
    if (Flags(vertex) & 16) continue;
    vertices.push_back({x_sign * Value(vertex, 10, 0), Value(vertex, 20, 0)});
    bulges.push_back(x_sign * Value(vertex, 42, 0));
  }
  return PolylinePiece(vertices, bulges, (flags & 1) != 0, tolerance, Describe(entity));
}

/// An ARC (counter-clockwise from its start angle to its end angle), a CIRCLE, or an
/// ELLIPSE (world coordinates; its parameters in radians).
Piece RoundPiece(const Entity& entity, double tolerance) {
  const Vec2 centre{Value(entity, 10, 0), Value(entity, 20, 0)};
  Piece piece{{}, false, true, Describe(entity)};
  if (entity.type == "ELLIPSE") {
    const Vec2 major{Value(entity, 11, 0), Value(entity, 21, 0)};
    const double start = Value(entity, 41, 0), end = Value(entity, 42, 2 * std::numbers::pi);
    double sweep = std::fmod(end - start, 2 * std::numbers::pi);
    if (sweep <= 0) sweep += 2 * std::numbers::pi;
    const double rotation = std::atan2(major.y, major.x), a = Norm(major);
    // The minor axis is the extrusion cross the major axis: mirrored for (0, 0, -1).
    const double b = a * Value(entity, 40, 1) * OcsXSign(entity);
    piece.points.push_back(centre + Rotate({a * std::cos(start), b * std::sin(start)}, rotation));
    AppendEllipticalArc(centre, a, b, rotation, start, sweep, tolerance, piece.points);
    piece.closed = std::abs(sweep - 2 * std::numbers::pi) < 1e-9;
  } else {
    const double radius = Value(entity, 40, 0);
    if (!(radius > 0)) {
      throw std::invalid_argument("dxf " + Describe(entity) + " has radius (group 40) " +
                                  NumberText(radius) + ", expected a positive number");
    }
    const double degree = std::numbers::pi / 180;
    const double start = entity.type == "ARC" ? Value(entity, 50, 0) * degree : 0.0;
    double sweep = 2 * std::numbers::pi;
    if (entity.type == "ARC") {
      sweep = std::fmod(Value(entity, 51, 360) * degree - start, 2 * std::numbers::pi);
      if (sweep <= 0) sweep += 2 * std::numbers::pi;
    }
    piece.points.push_back(centre + Vec2{radius * std::cos(start), radius * std::sin(start)});
    AppendEllipticalArc(centre, radius, radius, 0, start, sweep, tolerance, piece.points);
    piece.closed = entity.type == "CIRCLE";
    const double x_sign = OcsXSign(entity);
    for (Vec2& p : piece.points) p.x *= x_sign;
  }
  if (piece.closed) piece.points.pop_back();
  return piece;
}

/// Joins open pieces end to end where their ends lie within `tolerance` (reversing a
/// piece when needed) into closed loops; `open_chains` gets the chains that do not
/// close. Ends are found through a grid of cells of size `tolerance`, so that the
/// work stays proportional to the number of pieces.
std::vector<Piece> JoinPieces(std::vector<Piece> pieces, double tolerance,
                              std::vector<Piece>& open_chains) {
  using Cell = std::pair<long long, long long>;
  const auto cell_of = [&](Vec2 p) {
    return Cell{static_cast<long long>(std::floor(p.x / tolerance)),
                static_cast<long long>(std::floor(p.y / tolerance))};
  };
  std::map<Cell, std::vector<size_t>> ends;  // cell -> 2 * piece + (0 start, 1 end)
  for (size_t i = 0; i < pieces.size(); ++i) {
    for (const Vec2 p : {pieces[i].points.front(), pieces[i].points.back()}) {
      if (std::abs(p.x / tolerance) > 1e15 || std::abs(p.y / tolerance) > 1e15) {
        throw std::invalid_argument("dxf " + pieces[i].description + " has a coordinate too large "
                                    "for the chordal tolerance: " + NumberText(p.x) + ", " +
                                    NumberText(p.y));
      }
    }
    ends[cell_of(pieces[i].points.front())].push_back(2 * i);
    ends[cell_of(pieces[i].points.back())].push_back(2 * i + 1);
  }
  std::vector<bool> used(pieces.size(), false);
  // An unused piece with an end within `tolerance` of `p`, as 2 * piece + end.
  const auto find_end = [&](Vec2 p) -> std::optional<size_t> {
    const Cell c = cell_of(p);
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = ends.find({c.first + dx, c.second + dy});
        if (it == ends.end()) continue;
        for (const size_t end : it->second) {
          const Piece& piece = pieces[end / 2];
          if (!used[end / 2] &&
              Norm((end % 2 ? piece.points.back() : piece.points.front()) - p) <= tolerance) {
            return end;
          }
        }
      }
    }
    return std::nullopt;
  };
  std::vector<Piece> loops;
  for (size_t first = 0; first < pieces.size(); ++first) {
    if (used[first]) continue;
    used[first] = true;
    Piece chain = std::move(pieces[first]);
    size_t count = 1;
    while (Norm(chain.points.back() - chain.points.front()) > tolerance || chain.points.size() < 3) {
      const std::optional<size_t> next = find_end(chain.points.back());
      if (!next) break;
      used[*next / 2] = true;
      Piece& piece = pieces[*next / 2];
      if (*next % 2 == 1) std::reverse(piece.points.begin(), piece.points.end());
      chain.points.insert(chain.points.end(), piece.points.begin() + 1, piece.points.end());
      chain.curved |= piece.curved;
      ++count;
    }
    if (count > 1) chain.description = "chain of " + std::to_string(count) + " entities from " + chain.description;
    const bool closed = chain.points.size() >= 3 &&
                        Norm(chain.points.back() - chain.points.front()) <= tolerance;
    if (closed) chain.points.pop_back();
    (closed ? loops : open_chains).push_back(std::move(chain));
  }
  return loops;
}

}  // namespace

DrawingOutline ReadDxfOutline(std::string_view dxf, const ObjectReadOptions& options,
                              const std::string& selector) {
  const std::vector<Group> groups = ReadGroups(dxf);
  std::optional<Group> insunits;
  const std::vector<Entity> entities = ReadEntities(groups, insunits);
  const double um_per_unit =
      options.um_per_unit ? *options.um_per_unit : insunits ? UmPerInsUnit(*insunits) : 1.0;
  const double tolerance = options.chordal_tolerance_um / um_per_unit;
  std::vector<Piece> closed, open;
  std::map<std::string, int, std::less<>> ignored;  // entity type -> count
  bool layer_found = selector.empty();
  for (const Entity& entity : entities) {
    if (!selector.empty() && entity.Layer() != selector) continue;
    layer_found = true;
    Piece piece;
    if (entity.type == "LWPOLYLINE") {
      piece = LwpolylinePiece(entity, tolerance);
    } else if (entity.type == "POLYLINE") {
      piece = OldPolylinePiece(entity, tolerance);
    } else if (entity.type == "LINE") {
      // LINE is in world coordinates: no extrusion applies.
      piece = {{{Value(entity, 10, 0), Value(entity, 20, 0)}, {Value(entity, 11, 0), Value(entity, 21, 0)}},
               false, false, Describe(entity)};
    } else if (entity.type == "ARC" || entity.type == "CIRCLE" || entity.type == "ELLIPSE") {
      piece = RoundPiece(entity, tolerance);
    } else {
      if (entity.type != "SEQEND" && entity.type != "EOF" && entity.type != "ENDSEC") {
        ++ignored[std::string(entity.type)];
      }
      continue;
    }
    if (piece.points.empty()) continue;
    (piece.closed ? closed : open).push_back(std::move(piece));
  }
  if (!layer_found) throw std::invalid_argument("dxf has no entity on layer \"" + selector + "\"");
  std::vector<Piece> open_chains;
  for (Piece& loop : JoinPieces(std::move(open), tolerance, open_chains)) {
    closed.push_back(std::move(loop));
  }
  const bool any_closed = !closed.empty();
  std::vector<OutlineCandidate> candidates;
  for (Piece& piece : closed) {
    for (Vec2& p : piece.points) p = um_per_unit * p;
    candidates.push_back({piece.description, {std::move(piece.points), piece.curved}});
  }
  try {
    return SelectOutline(std::move(candidates), selector.empty() ? "dxf" : "dxf layer " + selector,
                         "Pick one by layer: FILE.dxf#LAYER.");
  } catch (const std::invalid_argument& e) {
    if (any_closed || (open_chains.empty() && ignored.empty())) throw;
    std::string detail = e.what();
    for (const Piece& chain : open_chains) {
      const Vec2 a = um_per_unit * chain.points.front(), b = um_per_unit * chain.points.back();
      detail += "; open: " + chain.description + " from (" + NumberText(a.x) + ", " +
                NumberText(a.y) + ") to (" + NumberText(b.x) + ", " + NumberText(b.y) +
                ") um";
    }
    for (const auto& [type, count] : ignored) {
      detail += "; ignored: " + std::to_string(count) + " " + type;
    }
    throw std::invalid_argument(detail);
  }
}

}  // namespace microdex::internal
