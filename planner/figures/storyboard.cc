#include "planner/figures/storyboard.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "planner/figures/parameters_text.h"
#include "planner/figures/plot_axes.h"
#include "planner/figures/scale_bar.h"
#include "planner/figures/storyboard_legend.h"
#include "planner/trajectory/plan_geometry.h"

namespace microdex {
namespace {

constexpr double kMarginPx = 12;
constexpr double kGapPx = 12;
constexpr double kCaptionPx = 44;  // two lines of the scale-2 font
constexpr double kTitlePx = 24;    // a line of the title, in the scale-2 font
constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kInk{20, 20, 20};
constexpr Rgb kObjectFill{225, 225, 225};
constexpr Rgb kObjectEdge{60, 60, 60};
constexpr Rgb kConeEdge{120, 120, 120};
constexpr Rgb kPanelEdge{200, 200, 200};

// Where finger f is drawn after step k: its contact, or its home when free.
Vec2 FingerPosition(const PlanStep& step, const HandModel& hand, int f) {
  return step.fingers_world_um[f].value_or(hand.HomeWorld(f));
}

// The world rectangle every panel shows: the object at any pose, the fingers, the
// homes and the gaiting paths of the key steps; square, with a margin.
PlotArea View(const Plan& plan, const std::vector<int>& keys, const SampledContour& sampled,
              const HandModel& hand) {
  const Vec2 o = hand.object_position_um();
  const double lc = sampled.contour().characteristic_length_um(), r = sampled.radius_um();
  Vec2 lo = o - Vec2{lc, lc}, hi = o + Vec2{lc, lc};
  const auto extend = [&](Vec2 p, double pad) {
    lo = {std::min(lo.x, p.x - pad), std::min(lo.y, p.y - pad)};
    hi = {std::max(hi.x, p.x + pad), std::max(hi.y, p.y + pad)};
  };
  for (int k : keys) {
    for (int f = 0; f < hand.fingers(); ++f) extend(FingerPosition(plan.steps[k], hand, f), r);
    for (Vec2 p : plan.steps[k].path_world_um) extend(p, r);
  }
  const Vec2 centre = 0.5 * (lo + hi);
  const double half = 0.5 * std::max(hi.x - lo.x, hi.y - lo.y) + 2 * r;
  PlotArea area;
  area.x_min = centre.x - half;
  area.x_max = centre.x + half;
  area.y_min = centre.y - half;
  area.y_max = centre.y + half;
  return area;
}

struct Scene {
  Plan plan;
  std::vector<int> keys;
  SampledContour sampled;
  HandModel hand;
  StoryboardOptions options;
  PlotArea view;
  int caption_scale = 2;  // one text size for every caption
  double top_px = kMarginPx;  // where the panels start, below the title
};

void DrawRegions(Canvas& canvas, const Scene& scene, const PlotArea& area) {
  if (scene.hand.unlimited()) return;
  for (int f = 0; f < scene.hand.fingers(); ++f) {
    const FingerBase& base = scene.hand.bases()[f];
    const Vec2 lo{std::max(base.region_min_um.x, area.x_min),
                  std::max(base.region_min_um.y, area.y_min)};
    const Vec2 hi{std::min(base.region_max_um.x, area.x_max),
                  std::min(base.region_max_um.y, area.y_max)};
    if (lo.x >= hi.x || lo.y >= hi.y) continue;
    const std::vector<Vec2> box{area.ToCanvas(lo), area.ToCanvas({hi.x, lo.y}), area.ToCanvas(hi),
                                area.ToCanvas({lo.x, hi.y})};
    canvas.Polygon(box, std::nullopt, FaintFingerColour(f), 1.0);
  }
}

// "a) step 0: start", lettered like the paper's panels.
std::string PanelCaption(const Plan& plan, const std::vector<int>& keys, int panel) {
  return std::string(1, static_cast<char>('a' + panel % 26)) + ") " +
         StepCaption(plan, keys[panel]);
}

void DrawPanel(Canvas& canvas, const Scene& scene, int panel) {
  const int k = scene.keys[panel];
  const PlanStep& step = scene.plan.steps[k];
  const SampledContour& sampled = scene.sampled;
  const HandModel& hand = scene.hand;
  const int columns = std::min<int>(scene.options.columns, scene.keys.size());
  const double side = scene.options.panel_px;
  const int row = panel / columns, column = panel % columns;
  const Vec2 origin{kMarginPx + column * (side + kGapPx),
                    scene.top_px + row * (side + kCaptionPx + kGapPx)};
  PlotArea area = scene.view;
  area.min_px = origin;
  area.max_px = origin + Vec2{side, side};
  const double px_per_um = side / (area.x_max - area.x_min);
  const double theta = RotationRad(sampled, step.rotation_index);

  canvas.Polygon(std::vector<Vec2>{origin, origin + Vec2{side, 0}, origin + Vec2{side, side},
                                   origin + Vec2{0, side}},
                 std::nullopt, kPanelEdge, 1.0);
  DrawRegions(canvas, scene, area);
  std::vector<Vec2> outline;
  for (Vec2 p : sampled.contour().points())
    outline.push_back(area.ToCanvas(hand.ToWorld(p, theta)));
  canvas.Polygon(outline, kObjectFill, kObjectEdge, 1.5);
  if (step.action == StepAction::kAdd || step.action == StepAction::kRemove) {
    for (std::size_t i = 1; i < step.path_world_um.size(); ++i) {
      canvas.Line(area.ToCanvas(step.path_world_um[i - 1]), area.ToCanvas(step.path_world_um[i]),
                  2.0, FingerColour(step.finger));
    }
  }
  const double r = sampled.radius_um();
  if (scene.options.mu > 0) {
    // docs/model.md section 4: the cone edges n +- mu t, drawn on the finger's side.
    for (const PlanContact& c : step.contacts) {
      const Sample& s = sampled.sample(c.sample);
      const Vec2 p = hand.ToWorld(s.point_um, theta);
      for (double sign : {1.0, -1.0}) {
        const Vec2 edge = Rotate(s.normal + sign * scene.options.mu * s.tangent, theta);
        canvas.Line(area.ToCanvas(p), area.ToCanvas(p + (2.5 * r / Norm(edge)) * edge), 1.0,
                    kConeEdge);
      }
    }
  }
  const double disc_px = std::max(3.0, r * px_per_um);
  const int label_scale = disc_px >= 10 ? 2 : 1;
  for (int f = 0; f < hand.fingers(); ++f) {
    const Vec2 centre = area.ToCanvas(FingerPosition(step, hand, f));
    const bool engaged = step.fingers_world_um[f].has_value();
    canvas.FillCircle(centre, disc_px, FingerColour(f));
    if (!engaged) canvas.FillCircle(centre, disc_px - std::max(1.5, 0.25 * disc_px), kWhite);
    canvas.Text(centre, std::to_string(f),
                {label_scale, TextAlign::kCenter, false, engaged ? kWhite : FingerColour(f)});
  }
  for (const PlanContact& c : step.contacts) {
    canvas.FillCircle(area.ToCanvas(hand.ToWorld(sampled.sample(c.sample).point_um, theta)), 2.0,
                      kInk);
  }
  const TextStyle style{scene.caption_scale, TextAlign::kCenter, false, kInk};
  canvas.Text(origin + Vec2{side / 2, side + kCaptionPx * 0.3},
              PanelCaption(scene.plan, scene.keys, panel), style);
  canvas.Text(origin + Vec2{side / 2, side + kCaptionPx * 0.72},
              fmt::format("rotation {:.1f} deg", step.rotation_deg), style);
}

}  // namespace

std::vector<int> StoryboardKeySteps(const Plan& plan, int roll_stride) {
  if (roll_stride < 1) {
    throw std::invalid_argument("roll_stride must be positive, got " + std::to_string(roll_stride));
  }
  std::vector<int> keys;
  int rolls = 0;
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const bool roll = plan.steps[k].action == StepAction::kRoll;
    rolls = roll ? rolls + 1 : 0;
    if (!roll || rolls % roll_stride == 0 || k + 1 == plan.steps.size()) {
      keys.push_back(static_cast<int>(k));
      rolls = 0;
    }
  }
  return keys;
}

Rgb FingerColour(int finger) {
  static constexpr Rgb kPalette[] = {
      {31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14}, {148, 103, 189}};
  return kPalette[finger % 5];
}

Rgb FaintFingerColour(int finger) {
  const Rgb c = FingerColour(finger);
  const auto mix = [](std::uint8_t v) { return static_cast<std::uint8_t>(v + (255 - v) * 0.65); };
  return {mix(c.r), mix(c.g), mix(c.b)};
}

std::string StoryboardTitle(const std::string& object_name, const Plan& plan,
                            const ModelParams& params) {
  return fmt::format("{}, {:.1f} deg ({}, cost {:.1f} um): ", object_name, plan.rotation_deg_reached,
                     ToString(plan.status), plan.cost_um) +
         ParametersText(params);
}

std::string StepCaption(const Plan& plan, int k) {
  const PlanStep& step = plan.steps[k];
  std::string caption = "step " + std::to_string(k) + ": " + ToString(step.action);
  if (step.action == StepAction::kAdd || step.action == StepAction::kRemove) {
    caption += " finger " + std::to_string(step.finger);
  }
  return caption;
}

Figure StoryboardFigure(const Plan& plan, const SampledContour& sampled, const HandModel& hand,
                        const StoryboardOptions& options) {
  if (options.columns < 1) {
    throw std::invalid_argument("columns must be positive, got " + std::to_string(options.columns));
  }
  if (options.panel_px < 50 || options.panel_px > 2000) {
    throw std::invalid_argument("panel_px must be in [50, 2000], got " +
                                std::to_string(options.panel_px));
  }
  auto scene = std::make_shared<Scene>(
      Scene{plan, StoryboardKeySteps(plan, options.roll_stride), sampled, hand, options, {}});
  FillPlanGeometry(scene->plan, sampled, hand, options.clearance_um);
  Figure figure;
  if (scene->keys.empty()) {
    figure.width = figure.height = static_cast<int>(2 * kMarginPx);
    figure.draw = [](Canvas&) {};
    return figure;
  }
  scene->view = View(scene->plan, scene->keys, sampled, hand);
  const int panels = static_cast<int>(scene->keys.size());
  for (int i = 0; i < panels; ++i) {
    if (TextWidthPx(PanelCaption(scene->plan, scene->keys, i), 2) > options.panel_px - kGapPx) {
      scene->caption_scale = 1;
    }
  }
  const int columns = std::min(options.columns, panels);
  const int rows = (panels + columns - 1) / columns;
  const double panels_width = columns * options.panel_px + (columns - 1) * kGapPx;
  const std::vector<std::string> title = WrapText(options.title, panels_width, 2);
  scene->top_px += title.size() * kTitlePx;
  const double view_um = scene->view.x_max - scene->view.x_min;
  const StoryboardLegend legend{!hand.unlimited(), options.mu > 0, options.panel_px / view_um,
                                ScaleBarLengthUm(view_um)};
  const double panels_bottom =
      scene->top_px + rows * (options.panel_px + kCaptionPx) + (rows - 1) * kGapPx;
  figure.width = static_cast<int>(2 * kMarginPx + panels_width);
  figure.height = static_cast<int>(panels_bottom + kGapPx +
                                   StoryboardLegendHeight(legend, panels_width) + kMarginPx);
  figure.draw = [scene, legend, title, panels_width, panels_bottom](Canvas& canvas) {
    for (std::size_t line = 0; line < title.size(); ++line) {
      canvas.Text({kMarginPx, kMarginPx + (line + 0.5) * kTitlePx}, title[line],
                  {2, TextAlign::kLeft, false, kInk});
    }
    for (int i = 0; i < static_cast<int>(scene->keys.size()); ++i) DrawPanel(canvas, *scene, i);
    DrawStoryboardLegend(canvas, {kMarginPx, panels_bottom + kGapPx}, panels_width, legend);
  };
  return figure;
}

}  // namespace microdex
