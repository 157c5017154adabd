#include "planner/io/svg_path.h"

#include <cctype>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "planner/geometry/curve_flattening.h"
#include "planner/io/svg_syntax.h"

namespace microdex::internal {
namespace {

/// The signed angle from `u` to `v`, in (-pi, pi].
double AngleBetween(Vec2 u, Vec2 v) { return std::atan2(Cross(u, v), Dot(u, v)); }

/// An elliptical arc from `from` to `to` in SVG's endpoint form, flattened onto `out`
/// (SVG 1.1 implementation notes F.6.5 and F.6.6).
void AppendEndpointArc(Vec2 from, double rx, double ry, double rotation_deg, bool large_arc,
                       bool sweep, Vec2 to, double tolerance, std::vector<Vec2>& out) {
  if (from == to) return;  // F.6.2: the arc is omitted
  rx = std::abs(rx);
  ry = std::abs(ry);
  if (rx == 0.0 || ry == 0.0) {  // F.6.2: a straight line
    out.push_back(to);
    return;
  }
  const double phi = rotation_deg * std::numbers::pi / 180.0;
  const Vec2 half = Rotate(0.5 * (from - to), -phi);  // (x1', y1')
  const double lambda = half.x * half.x / (rx * rx) + half.y * half.y / (ry * ry);
  if (lambda > 1.0) {
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  const double rx2 = rx * rx, ry2 = ry * ry;
  const double denominator = rx2 * half.y * half.y + ry2 * half.x * half.x;
  const double root = std::sqrt(std::max(0.0, (rx2 * ry2 - denominator) / denominator));
  const double coefficient = large_arc != sweep ? root : -root;
  const Vec2 centre_prime{coefficient * rx * half.y / ry, -coefficient * ry * half.x / rx};
  const Vec2 centre = Rotate(centre_prime, phi) + 0.5 * (from + to);
  const Vec2 u{(half.x - centre_prime.x) / rx, (half.y - centre_prime.y) / ry};
  const Vec2 v{(-half.x - centre_prime.x) / rx, (-half.y - centre_prime.y) / ry};
  double sweep_rad = AngleBetween(u, v);
  if (!sweep && sweep_rad > 0) sweep_rad -= 2.0 * std::numbers::pi;
  if (sweep && sweep_rad < 0) sweep_rad += 2.0 * std::numbers::pi;
  AppendEllipticalArc(centre, rx, ry, phi, AngleBetween({1, 0}, u), sweep_rad, tolerance, out);
  out.back() = to;  // exactly, without the rounding of the parametric form
}

/// Reads path data command by command.
class PathReader {
 public:
  PathReader(std::string_view d, double tolerance) : d_(d), tolerance_(tolerance) {}

  std::vector<FlatSubpath> Read() {
    while (true) {
      SkipSeparators();
      if (pos_ == d_.size()) break;
      const char c = d_[pos_];
      if (std::isalpha(static_cast<unsigned char>(c))) {
        if (std::string_view("MmLlHhVvCcSsQqTtAaZz").find(c) == std::string_view::npos) {
          throw std::invalid_argument(std::string("svg path command '") + c + "' at offset " +
                                      std::to_string(pos_) + " is not an SVG path command");
        }
        if (subpaths_.empty() && c != 'M' && c != 'm') {
          throw std::invalid_argument(std::string("svg path must start with M or m, got '") + c +
                                      "'");
        }
        ++pos_;
        command_ = c;
        if (c == 'Z' || c == 'z') {
          Close();
          continue;
        }
      } else if (command_ == 0 || command_ == 'Z' || command_ == 'z') {
        throw std::invalid_argument("svg path: number without a command at offset " +
                                    std::to_string(pos_));
      }
      ReadSegment();
    }
    return std::move(subpaths_);
  }

 private:
  void SkipSeparators() {
    while (pos_ < d_.size() && (IsSvgSpace(d_[pos_]) || d_[pos_] == ',')) ++pos_;
  }

  double Number() {
    if (const auto value = NextSvgNumber(d_, pos_, "path")) return *value;
    throw std::invalid_argument(std::string("svg path command '") + command_ +
                                "' needs a number at offset " + std::to_string(pos_) + ", got \"" +
                                std::string(d_.substr(pos_, 20)) + "\"");
  }

  /// An arc flag: '0' or '1', which SVG lets touch the next number ("a5 5 0 1110 0").
  bool Flag() {
    SkipSeparators();
    if (pos_ < d_.size() && (d_[pos_] == '0' || d_[pos_] == '1')) return d_[pos_++] == '1';
    throw std::invalid_argument(std::string("svg path command '") + command_ +
                                "' needs a flag 0 or 1 at offset " + std::to_string(pos_));
  }

  /// A coordinate pair, made absolute for a relative command.
  Vec2 Point(bool relative) {
    const double x = Number();
    const double y = Number();
    return relative ? current_ + Vec2{x, y} : Vec2{x, y};
  }

  /// The points of the subpath that a drawing command extends; after a closepath a
  /// new subpath starts at the closed one's start (SVG 1.1 section 8.3.3).
  std::vector<Vec2>& Points() {
    if (subpaths_.empty() || closed_) {
      subpaths_.push_back({{current_}, false});
      closed_ = false;
    }
    return subpaths_.back().points;
  }

  void Close() {
    if (!subpaths_.empty()) current_ = subpaths_.back().points.front();
    closed_ = true;
    last_control_family_ = 0;
  }

  void ReadSegment() {
    const bool relative = std::islower(static_cast<unsigned char>(command_)) != 0;
    const char kind = static_cast<char>(std::tolower(static_cast<unsigned char>(command_)));
    std::optional<Vec2> control;  // the second control point, for a following S or T
    switch (kind) {
      case 'm':
        current_ = Point(relative);
        subpaths_.push_back({{current_}, false});
        closed_ = false;
        command_ = relative ? 'l' : 'L';  // SVG 1.1 section 8.3.2
        break;
      case 'l':
        current_ = Point(relative);
        Points().push_back(current_);
        break;
      case 'h':
        current_.x = Number() + (relative ? current_.x : 0.0);
        Points().push_back(current_);
        break;
      case 'v':
        current_.y = Number() + (relative ? current_.y : 0.0);
        Points().push_back(current_);
        break;
      case 'c':
      case 's': {
        const Vec2 from = current_;
        const Vec2 c1 = kind == 'c' ? Point(relative) : Reflected('c');
        const Vec2 c2 = Point(relative);
        current_ = Point(relative);
        AppendCubicBezier(from, c1, c2, current_, tolerance_, Points());
        control = c2;
        MarkCurved();
        break;
      }
      case 'q':
      case 't': {
        const Vec2 from = current_;
        const Vec2 c1 = kind == 'q' ? Point(relative) : Reflected('q');
        current_ = Point(relative);
        AppendQuadraticBezier(from, c1, current_, tolerance_, Points());
        control = c1;
        MarkCurved();
        break;
      }
      case 'a': {
        const Vec2 from = current_;
        const double rx = Number(), ry = Number(), rotation_deg = Number();
        const bool large_arc = Flag(), sweep = Flag();
        current_ = Point(relative);
        AppendEndpointArc(from, rx, ry, rotation_deg, large_arc, sweep, current_, tolerance_,
                          Points());
        MarkCurved();
        break;
      }
    }
    last_control_family_ = !control ? 0 : (kind == 'c' || kind == 's') ? 'c' : 'q';
    if (control) last_control_ = *control;
  }

  /// The reflection of the previous command's last control point about the current
  /// point when that command was of the same family (`family` 'c' for C and S, 'q' for
  /// Q and T), else the current point (SVG 1.1 section 8.3.6 and 8.3.7).
  Vec2 Reflected(char family) const {
    if (last_control_family_ == family) return 2.0 * current_ - last_control_;
    return current_;
  }

  void MarkCurved() { subpaths_.back().curved = true; }

  std::string_view d_;
  double tolerance_;
  size_t pos_ = 0;
  char command_ = 0;
  Vec2 current_;
  bool closed_ = false;
  std::vector<FlatSubpath> subpaths_;
  char last_control_family_ = 0;  // 'c' after C or S, 'q' after Q or T, else 0
  Vec2 last_control_;
};

}  // namespace

std::vector<FlatSubpath> ParseSvgPathData(std::string_view d, double tolerance) {
  return PathReader(d, tolerance).Read();
}

}  // namespace microdex::internal
