#include "server/map_key.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "server/sha256.h"

namespace microdex::server {
namespace {

// A double as exact hexadecimal text; -0 and +0 encode alike.
void AppendField(std::string& out, std::string_view name, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%a", value == 0.0 ? 0.0 : value);
  out.append(name).append("=").append(text).append(";");
}

void AppendWrench(std::string& out, std::string_view name, const Vec3& w) {
  AppendField(out, std::string(name) + ".x", w.x);
  AppendField(out, std::string(name) + ".y", w.y);
  AppendField(out, std::string(name) + ".z", w.z);
}

}  // namespace

std::string MapKey(const Contour& contour, const ModelParams& params, int max_k) {
  std::string text = "microdex-maps\n";
  text.append(kModelVersion).append("\n");
  AppendField(text, "max_k", max_k);
  AppendField(text, "radius_um", params.radius_um);
  AppendField(text, "mu", params.mu);
  AppendField(text, "pull_off_uN", params.pull_off_uN);
  AppendField(text, "adhesion", params.adhesion == AdhesionMode::kNominal ? 0 : 1);
  AppendField(text, "step_um", params.step_um);
  AppendField(text, "gap_um", params.gap_um);
  AppendField(text, "corner_deg", params.corner_deg);
  AppendField(text, "corner_clearance_um", params.corner_clearance_um);
  AppendField(text, "min_margin", params.min_margin);
  AppendWrench(text, "w_ext", params.w_ext);
  AppendWrench(text, "w_sub", params.w_sub);
  text.append("object\n").append(CanonicalObjectBytes(contour));
  return Sha256Hex(text);
}

}  // namespace microdex::server
