#include "identity/content_id.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "identity/sha256.h"

namespace microdex {
namespace {

void AppendInt(std::string& out, std::int64_t value) {
  for (int byte = 0; byte < 8; ++byte) {
    out.push_back(static_cast<char>((static_cast<std::uint64_t>(value) >> (8 * byte)) & 0xff));
  }
}

// A double as exact hexadecimal text; -0 and +0 encode alike.
void AppendNumber(std::string& out, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%a;", value == 0.0 ? 0.0 : value);
  out.append(text);
}

void AppendPoint(std::string& out, Vec2 p) {
  AppendNumber(out, p.x);
  AppendNumber(out, p.y);
}

}  // namespace

std::string CanonicalObjectBytes(const Contour& contour) {
  std::string out = contour.kind() == ContourKind::kPolygon ? "polygon" : "curve";
  const std::vector<Vec2>& points = contour.canonical_points();
  AppendInt(out, static_cast<std::int64_t>(points.size()));
  for (Vec2 p : points) {
    AppendInt(out, std::llround(p.x * 1000.0));
    AppendInt(out, std::llround(p.y * 1000.0));
  }
  return out;
}

std::string ObjectId(const Contour& contour) {
  return Sha256Hex("microdex-object\n" + CanonicalObjectBytes(contour));
}

std::string HandDigest(const HandModel& hand) {
  std::string text = "microdex-hand\n";
  AppendInt(text, hand.fingers());
  AppendPoint(text, hand.object_position_um());
  AppendNumber(text, hand.radius_um());
  for (const FingerBase& base : hand.bases()) {
    AppendPoint(text, base.home_um);
    AppendPoint(text, base.region_min_um);
    AppendPoint(text, base.region_max_um);
  }
  return Sha256Hex(text);
}

}  // namespace microdex
