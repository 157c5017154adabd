#include "planner/io/animation_html.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "planner/io/canvas.h"
#include "planner/io/storyboard.h"
#include "planner/io/svg_document.h"
#include "planner/trajectory/plan_geometry.h"

namespace microdex {
namespace {

std::string Num(double v) { return fmt::format("{:.4f}", v); }

// The script that plays the frames: interpolates between frames by time.
constexpr const char* kPlayer = R"JS(
(function () {
  const data = JSON.parse(document.getElementById('microdex-frames').textContent);
  const frames = data.frames, n = data.fingers;
  if (!frames.length) return;
  const svg = document.getElementById('microdex-stage');
  const s = +svg.dataset.scale, tx = +svg.dataset.tx, ty = +svg.dataset.ty;
  const ox = +svg.dataset.ox, oy = +svg.dataset.oy, r = +svg.dataset.radius;
  const object = document.getElementById('object');
  const path = document.getElementById('gaiting-path');
  const caption = document.getElementById('caption');
  const slider = document.getElementById('slider');
  const button = document.getElementById('play');
  const end = frames[frames.length - 1][0];
  let time = 0, playing = true, last = null;
  slider.max = end;
  function frameAt(t) {
    let lo = 0, hi = frames.length - 1;
    while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (frames[mid][0] <= t) lo = mid; else hi = mid - 1; }
    return lo;
  }
  function show(t) {
    const i = frameAt(t), a = frames[i], b = frames[Math.min(i + 1, frames.length - 1)];
    const f = b[0] > a[0] ? (t - a[0]) / (b[0] - a[0]) : 0;
    const mix = (k) => a[k] + f * (b[k] - a[k]);
    object.setAttribute('transform', 'translate(' + ox + ' ' + oy + ') rotate(' + mix(1) + ')');
    for (let k = 0; k < n; ++k) {
      const x = mix(3 + 3 * k), y = mix(4 + 3 * k), engaged = a[5 + 3 * k] === 1;
      const disc = document.getElementById('finger-' + k);
      disc.setAttribute('cx', x); disc.setAttribute('cy', y);
      disc.setAttribute('fill', engaged ? disc.dataset.colour : '#ffffff');
      const label = document.getElementById('label-' + k);
      label.setAttribute('x', tx + s * (x + r) + 6); label.setAttribute('y', ty - s * (y + r) - 6);
    }
    const step = a[2], waypoints = data.paths[step];
    path.setAttribute('points', waypoints.map((p) => p[0] + ',' + p[1]).join(' '));
    path.setAttribute('stroke', waypoints.length ? document.getElementById('finger-' + data.movers[step]).dataset.colour : 'none');
    caption.textContent = data.captions[step] + ', rotation ' + mix(1).toFixed(1) + ' deg, t = ' + t.toFixed(2) + ' s';
    slider.value = t;
  }
  function tick(now) {
    if (playing && last !== null) { time += (now - last) / 1000; if (time > end) time = 0; }
    last = now;
    show(time);
    requestAnimationFrame(tick);
  }
  button.addEventListener('click', () => { playing = !playing; button.textContent = playing ? 'Pause' : 'Play'; });
  slider.addEventListener('input', () => { time = +slider.value; playing = false; button.textContent = 'Play'; show(time); });
  requestAnimationFrame(tick);
})();
)JS";

}  // namespace

std::string AnimationHtml(const Plan& plan, const SampledContour& sampled, const HandModel& hand,
                          const AnimationOptions& options) {
  if (options.size_px < 100 || options.size_px > 4000) {
    throw std::invalid_argument("size_px must be in [100, 4000], got " +
                                std::to_string(options.size_px));
  }
  const std::vector<TrajectoryFrame> frames =
      BuildTrajectory(plan, sampled, hand, options.trajectory);
  Plan filled = plan;
  FillPlanGeometry(filled, sampled, hand, options.trajectory.clearance_um);
  const int fingers = hand.fingers();
  const double r = sampled.radius_um();

  // The world square shown: the object at any pose and every finger position.
  const Vec2 o = hand.object_position_um();
  const double lc = sampled.contour().characteristic_length_um();
  Vec2 lo = o - Vec2{lc, lc}, hi = o + Vec2{lc, lc};
  for (const TrajectoryFrame& frame : frames) {
    for (Vec2 p : frame.fingers_world_um) {
      lo = {std::min(lo.x, p.x - r), std::min(lo.y, p.y - r)};
      hi = {std::max(hi.x, p.x + r), std::max(hi.y, p.y + r)};
    }
  }
  const double half = 0.5 * std::max(hi.x - lo.x, hi.y - lo.y) + 2 * r;
  const Vec2 centre = 0.5 * (lo + hi);
  const double size = options.size_px, scale = size / (2 * half);
  const double tx = size / 2 - scale * centre.x, ty = size / 2 + scale * centre.y;

  nlohmann::json data;
  data["fingers"] = fingers;
  data["captions"] = nlohmann::json::array();
  data["paths"] = nlohmann::json::array();
  data["movers"] = nlohmann::json::array();
  for (std::size_t k = 0; k < filled.steps.size(); ++k) {
    data["captions"].push_back(StepCaption(filled, static_cast<int>(k)));
    nlohmann::json path = nlohmann::json::array();
    for (Vec2 p : filled.steps[k].path_world_um) path.push_back({p.x, p.y});
    data["paths"].push_back(path);
    data["movers"].push_back(std::max(0, filled.steps[k].finger));
  }
  data["frames"] = nlohmann::json::array();
  for (const TrajectoryFrame& frame : frames) {
    nlohmann::json row = {frame.time_s, frame.theta_rad * 180.0 / std::numbers::pi, frame.step};
    for (int f = 0; f < fingers; ++f) {
      row.push_back(frame.fingers_world_um[f].x);
      row.push_back(frame.fingers_world_um[f].y);
      row.push_back(frame.engaged[f] ? 1 : 0);
    }
    data["frames"].push_back(row);
  }
  std::string json = data.dump();
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 2)) {
    json.replace(at, 2, "<\\/");
  }

  const std::string title = options.title.empty() ? "microdex plan" : options.title;
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
      XmlEscape(title) +
      "</title>\n<style>body{font-family:sans-serif;margin:16px}"
      "svg{border:1px solid #ccc;background:#fff}#slider{width:" +
      std::to_string(options.size_px - 80) + "px}</style>\n</head>\n<body>\n<h1>" +
      XmlEscape(title) + "</h1>\n";
  const std::string side = std::to_string(options.size_px);
  html += "<svg id=\"microdex-stage\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" + side +
          "\" height=\"" + side + "\" viewBox=\"0 0 " + side + " " + side + "\" data-scale=\"" +
          Num(scale) + "\" data-tx=\"" + Num(tx) + "\" data-ty=\"" + Num(ty) + "\" data-ox=\"" +
          Num(o.x) + "\" data-oy=\"" + Num(o.y) + "\" data-radius=\"" + Num(r) + "\">\n";
  // World coordinates, y up.
  html += "<g transform=\"matrix(" + Num(scale) + " 0 0 " + Num(-scale) + " " + Num(tx) + " " +
          Num(ty) + ")\">\n";
  if (!hand.unlimited()) {
    for (int f = 0; f < fingers; ++f) {
      const FingerBase& base = hand.bases()[f];
      const Vec2 a{std::max(base.region_min_um.x, centre.x - half),
                   std::max(base.region_min_um.y, centre.y - half)};
      const Vec2 b{std::min(base.region_max_um.x, centre.x + half),
                   std::min(base.region_max_um.y, centre.y + half)};
      if (a.x >= b.x || a.y >= b.y) continue;
      html += "<rect class=\"region\" x=\"" + Num(a.x) + "\" y=\"" + Num(a.y) + "\" width=\"" +
              Num(b.x - a.x) + "\" height=\"" + Num(b.y - a.y) + "\" fill=\"none\" stroke=\"" +
              SvgColour(FingerColour(f)) +
              "\" stroke-opacity=\"0.35\" vector-effect=\"non-scaling-stroke\"/>\n";
    }
  }
  html += "<polygon id=\"object\" points=\"";
  for (Vec2 p : sampled.contour().points()) html += Num(p.x) + "," + Num(p.y) + " ";
  html +=
      "\" fill=\"#e1e1e1\" stroke=\"#3c3c3c\" stroke-width=\"1.5\" "
      "vector-effect=\"non-scaling-stroke\"/>\n";
  html +=
      "<polyline id=\"gaiting-path\" points=\"\" fill=\"none\" stroke=\"none\" "
      "stroke-width=\"2\" vector-effect=\"non-scaling-stroke\"/>\n";
  for (int f = 0; f < fingers; ++f) {
    const std::string colour = SvgColour(FingerColour(f));
    const Vec2 p = frames.empty() ? hand.HomeWorld(f) : frames.front().fingers_world_um[f];
    html += "<circle id=\"finger-" + std::to_string(f) + "\" data-colour=\"" + colour + "\" cx=\"" +
            Num(p.x) + "\" cy=\"" + Num(p.y) + "\" r=\"" + Num(r) + "\" fill=\"" + colour +
            "\" stroke=\"" + colour +
            "\" stroke-width=\"2\" vector-effect=\"non-scaling-stroke\"/>\n";
  }
  html += "</g>\n";
  for (int f = 0; f < fingers; ++f) {
    html += "<text id=\"label-" + std::to_string(f) +
            "\" x=\"0\" y=\"0\" dy=\"0.35em\" text-anchor=\"middle\" font-size=\"12\" "
            "fill=\"#000000\">" +
            std::to_string(f) + "</text>\n";
  }
  html += "<text id=\"caption\" x=\"8\" y=\"" + std::to_string(options.size_px - 10) +
          "\" font-size=\"14\" fill=\"#000000\"></text>\n</svg>\n";
  html +=
      "<div><button id=\"play\">Pause</button> <input id=\"slider\" type=\"range\" min=\"0\" "
      "step=\"any\" value=\"0\"></div>\n";
  html += "<script type=\"application/json\" id=\"microdex-frames\">" + json + "</script>\n";
  html += std::string("<script>") + kPlayer + "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace microdex
