#include "planner/io/svg_syntax.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace microdex::internal {
namespace {

double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

/// "name(args)" with its arguments checked against the counts that name allows.
Affine2 TransformFunction(std::string_view name, const std::vector<double>& v,
                          std::string_view text) {
  const auto expect = [&](bool count_ok, const char* counts) {
    if (count_ok) return;
    throw std::invalid_argument("svg transform " + std::string(name) + " takes " + counts +
                                " numbers, got " + std::to_string(v.size()) + " in \"" +
                                std::string(text) + "\"");
  };
  if (name == "matrix") {
    expect(v.size() == 6, "6");
    return {v[0], v[1], v[2], v[3], v[4], v[5]};
  }
  if (name == "translate") {
    expect(v.size() == 1 || v.size() == 2, "1 or 2");
    return {1, 0, 0, 1, v[0], v.size() == 2 ? v[1] : 0.0};
  }
  if (name == "scale") {
    expect(v.size() == 1 || v.size() == 2, "1 or 2");
    return {v[0], 0, 0, v.size() == 2 ? v[1] : v[0], 0, 0};
  }
  if (name == "rotate") {
    expect(v.size() == 1 || v.size() == 3, "1 or 3");
    const double c = std::cos(Radians(v[0])), s = std::sin(Radians(v[0]));
    const Affine2 rotation{c, s, -s, c, 0, 0};
    if (v.size() == 1) return rotation;
    return Affine2{1, 0, 0, 1, v[1], v[2]} * rotation * Affine2{1, 0, 0, 1, -v[1], -v[2]};
  }
  if (name == "skewX") {
    expect(v.size() == 1, "1");
    return {1, 0, std::tan(Radians(v[0])), 1, 0, 0};
  }
  if (name == "skewY") {
    expect(v.size() == 1, "1");
    return {1, std::tan(Radians(v[0])), 0, 1, 0, 0};
  }
  throw std::invalid_argument("svg transform function \"" + std::string(name) +
                              "\" is not one of matrix, translate, scale, rotate, skewX, skewY");
}

}  // namespace

bool IsSvgSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::optional<double> NextSvgNumber(std::string_view text, size_t& pos, std::string_view what) {
  size_t start = pos;
  while (start < text.size() && IsSvgSpace(text[start])) ++start;
  if (start < text.size() && text[start] == ',') ++start;
  while (start < text.size() && IsSvgSpace(text[start])) ++start;
  size_t number_start = start;
  if (number_start < text.size() && text[number_start] == '+') ++number_start;  // from_chars rejects '+'
  // from_chars also reads "inf" and "nan", which SVG's grammar does not have.
  if (number_start >= text.size() ||
      !(std::isdigit(static_cast<unsigned char>(text[number_start])) || text[number_start] == '.' ||
        text[number_start] == '-')) {
    return std::nullopt;
  }
  double value = 0;
  const auto [end, error] =
      std::from_chars(text.data() + number_start, text.data() + text.size(), value);
  if (error == std::errc::invalid_argument) return std::nullopt;
  if (error != std::errc() || !std::isfinite(value)) {
    throw std::invalid_argument("svg " + std::string(what) + " has a number that is not finite or out of range: \"" +
                                std::string(text.substr(start, 40)) + "\"");
  }
  pos = end - text.data();
  return value;
}

Affine2 operator*(const Affine2& o, const Affine2& i) {
  return {o.a * i.a + o.c * i.b,       o.b * i.a + o.d * i.b,       o.a * i.c + o.c * i.d,
          o.b * i.c + o.d * i.d,       o.a * i.e + o.c * i.f + o.e, o.b * i.e + o.d * i.f + o.f};
}

double Affine2::MaxStretch() const {
  // The largest eigenvalue of L^T L for L = [a c; b d].
  const double sum = a * a + b * b + c * c + d * d, det = a * d - b * c;
  return std::sqrt((sum + std::sqrt(std::max(0.0, sum * sum - 4.0 * det * det))) / 2.0);
}

Affine2 ParseSvgTransform(std::string_view text) {
  Affine2 result;
  size_t pos = 0;
  while (true) {
    while (pos < text.size() && (IsSvgSpace(text[pos]) || text[pos] == ',')) ++pos;
    if (pos == text.size()) return result;
    const size_t name_start = pos;
    while (pos < text.size() && std::isalpha(static_cast<unsigned char>(text[pos]))) ++pos;
    const std::string_view name = text.substr(name_start, pos - name_start);
    while (pos < text.size() && IsSvgSpace(text[pos])) ++pos;
    if (name.empty() || pos == text.size() || text[pos] != '(') {
      throw std::invalid_argument("svg transform \"" + std::string(text.substr(0, 80)) +
                                  "\" is not a list of name(numbers) at offset " +
                                  std::to_string(pos));
    }
    ++pos;
    std::vector<double> arguments;
    while (const auto number = NextSvgNumber(text, pos, "transform")) arguments.push_back(*number);
    while (pos < text.size() && IsSvgSpace(text[pos])) ++pos;
    if (pos == text.size() || text[pos] != ')') {
      throw std::invalid_argument("svg transform " + std::string(name) +
                                  "( has a non-number or no ')' at offset " + std::to_string(pos) +
                                  " of \"" + std::string(text.substr(0, 80)) + "\"");
    }
    ++pos;
    // "transform='A B'" maps a point by B first, then A: compose left to right.
    result = result * TransformFunction(name, arguments, text.substr(name_start, pos - name_start));
  }
}

}  // namespace microdex::internal
