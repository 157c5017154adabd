#include "planner/figures/animation_html.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "planner/figures/canvas.h"
#include "planner/figures/storyboard.h"
#include "planner/figures/svg_document.h"
#include "planner/trajectory/plan_geometry.h"

namespace microdex {
namespace {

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

// The world square the stage shows, the object at any pose and every finger position
// with a margin, and its mapping to pixels: x' = scale x + tx, y' = -scale y + ty.
struct StageView {
  Vec2 centre;
  double half = 0;
  double scale = 0;
  double tx = 0;
  double ty = 0;
};

StageView ViewOf(const std::vector<TrajectoryFrame>& frames, const SampledContour& sampled,
                 const HandModel& hand, int size_px) {
  const double r = sampled.radius_um();
  const Vec2 o = hand.object_position_um();
  const double lc = sampled.contour().characteristic_length_um();
  Vec2 lo = o - Vec2{lc, lc}, hi = o + Vec2{lc, lc};
  for (const TrajectoryFrame& frame : frames) {
    for (Vec2 p : frame.fingers_world_um) {
      lo = {std::min(lo.x, p.x - r), std::min(lo.y, p.y - r)};
      hi = {std::max(hi.x, p.x + r), std::max(hi.y, p.y + r)};
    }
  }
  StageView view;
  view.half = 0.5 * std::max(hi.x - lo.x, hi.y - lo.y) + 2 * r;
  view.centre = 0.5 * (lo + hi);
  const double size = size_px;
  view.scale = size / (2 * view.half);
  view.tx = size / 2 - view.scale * view.centre.x;
  view.ty = size / 2 + view.scale * view.centre.y;
  return view;
}

// The frames JSON that the player reads (see AnimationHtml), escaped for a <script>.
std::string FramesJson(const Plan& filled, const std::vector<TrajectoryFrame>& frames,
                       int fingers) {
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
  return json;
}

// The stage at the first frame: travel regions, object, gaiting path (empty), finger
// discs in world coordinates, then the finger labels and the caption in pixels. The
// player moves them by their ids and reads the mapping from the data-* attributes.
std::string StageSvg(const StageView& view, const std::vector<TrajectoryFrame>& frames,
                     const SampledContour& sampled, const HandModel& hand, int size_px) {
  const int fingers = hand.fingers();
  const double r = sampled.radius_um();
  SvgDocument stage(size_px, size_px);
  stage.BeginMappedGroup({view.scale, -view.scale}, {view.tx, view.ty});
  if (!hand.unlimited()) {
    for (int f = 0; f < fingers; ++f) {
      const FingerBase& base = hand.bases()[f];
      const Vec2 a{std::max(base.region_min_um.x, view.centre.x - view.half),
                   std::max(base.region_min_um.y, view.centre.y - view.half)};
      const Vec2 b{std::min(base.region_max_um.x, view.centre.x + view.half),
                   std::min(base.region_max_um.y, view.centre.y + view.half)};
      if (a.x >= b.x || a.y >= b.y) continue;
      stage.Rect(a, b,
                 {.stroke = SvgColour(FingerColour(f)),
                  .stroke_opacity = 0.35,
                  .non_scaling_stroke = true},
                 {.class_name = "region"});
    }
  }
  stage.Polygon(sampled.contour().points(),
                {.fill = "#e1e1e1", .stroke = "#3c3c3c", .stroke_width = 1.5,
                 .non_scaling_stroke = true},
                {.id = "object"});
  // Empty until the player gives it a step's waypoints and the mover's colour.
  stage.Polyline({}, {.stroke = SvgColour(FingerColour(0)), .stroke_width = 2,
                      .non_scaling_stroke = true},
                 {.id = "gaiting-path"});
  for (int f = 0; f < fingers; ++f) {
    const std::string colour = SvgColour(FingerColour(f));
    const Vec2 p = frames.empty() ? hand.HomeWorld(f) : frames.front().fingers_world_um[f];
    stage.Circle(p, r,
                 {.fill = colour, .stroke = colour, .stroke_width = 2, .non_scaling_stroke = true},
                 {.id = "finger-" + std::to_string(f), .data = {{"colour", colour}}});
  }
  stage.EndGroup();
  constexpr double kLabelPx = 12, kCaptionPx = 14;
  for (int f = 0; f < fingers; ++f) {
    stage.Text({0, 0}, std::to_string(f), kLabelPx, SvgTextAnchor::kMiddle, false, "#000000",
               {.id = "label-" + std::to_string(f)});
  }
  // Its baseline 10 px above the bottom (the text is centred on its anchor).
  stage.Text({8, size_px - 10 - 0.35 * kCaptionPx}, "", kCaptionPx, SvgTextAnchor::kStart, false,
             "#000000", {.id = "caption"});
  const Vec2 o = hand.object_position_um();
  return stage.ElementString({.id = "microdex-stage",
                              .data = {{"scale", SvgNumber(view.scale)},
                                       {"tx", SvgNumber(view.tx)},
                                       {"ty", SvgNumber(view.ty)},
                                       {"ox", SvgNumber(o.x)},
                                       {"oy", SvgNumber(o.y)},
                                       {"radius", SvgNumber(r)}}});
}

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
  const StageView view = ViewOf(frames, sampled, hand, options.size_px);

  const std::string title = XmlEscape(options.title.empty() ? "microdex plan" : options.title);
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + title +
      "</title>\n<style>body{font-family:sans-serif;margin:16px}"
      "svg{border:1px solid #ccc;background:#fff}#slider{width:" +
      std::to_string(options.size_px - 80) + "px}</style>\n</head>\n<body>\n<h1>" + title +
      "</h1>\n";
  html += StageSvg(view, frames, sampled, hand, options.size_px);
  html +=
      "<div><button id=\"play\">Pause</button> <input id=\"slider\" type=\"range\" min=\"0\" "
      "step=\"any\" value=\"0\"></div>\n";
  html += "<script type=\"application/json\" id=\"microdex-frames\">" +
          FramesJson(filled, frames, hand.fingers()) + "</script>\n";
  html += std::string("<script>") + kPlayer + "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace microdex
