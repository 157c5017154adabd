#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "planner/geometry/vec.h"

namespace microdex::internal {

/// True for the white space of XML and SVG attribute values.
bool IsSvgSpace(char c);

/// The number at `pos` after white space and one optional comma (SVG 1.1 section 8.3's
/// "comma-wsp"), moving `pos` past it; empty, with `pos` unmoved past the separators,
/// when no number starts there. `what` names the attribute for messages.
/// @throws std::invalid_argument naming the text when the number is not finite
/// ("1e999", "nan", "inf").
std::optional<double> NextSvgNumber(std::string_view text, size_t& pos, std::string_view what);

/// An affine map of the plane, x' = a x + c y + e, y' = b x + d y + f (SVG's
/// matrix(a b c d e f)).
struct Affine2 {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

  /// The map that applies `inner` first, then `outer`.
  friend Affine2 operator*(const Affine2& outer, const Affine2& inner);
  Vec2 Apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  /// The largest factor by which the map stretches a length (the largest singular
  /// value of its linear part): a distance d becomes at most d * MaxStretch().
  double MaxStretch() const;
};

/// The map of an SVG transform list (SVG 1.1 section 7.6): matrix, translate, scale,
/// rotate (with an optional centre), skewX, skewY, separated by white space or commas,
/// applied right to left as the specification says.
/// @throws std::invalid_argument naming the unknown function or the bad argument list.
Affine2 ParseSvgTransform(std::string_view text);

}  // namespace microdex::internal
