#include "planner/figures/plan_comparison.h"

#include <algorithm>
#include <memory>

#include <fmt/format.h>

#include "planner/figures/offset_canvas.h"
#include "planner/figures/storyboard.h"

namespace microdex {
namespace {

constexpr double kMarginPx = 12;
constexpr double kGapPx = 24;
constexpr double kTitlePx = 34;
constexpr double kRowPx = 22;
constexpr int kTextScale = 2;
constexpr Rgb kInk{20, 20, 20};
constexpr Rgb kRule{170, 170, 170};

// The storyboard of one side, or a placeholder naming why there is none.
Figure SideFigure(const std::string& object_name, const ComparedPlan& side) {
  if (side.plan.status != PlanStatus::kFound) {
    Figure none;
    none.width = 500;
    none.height = 120;
    const std::string text = side.label + ": no plan (" + ToString(side.plan.status) + ")";
    none.draw = [text](Canvas& canvas) {
      canvas.Text({250, 60}, text, {kTextScale, TextAlign::kCenter, false, kInk});
    };
    return none;
  }
  StoryboardOptions options;
  options.columns = 2;
  options.panel_px = 300;
  options.mu = side.params.mu;
  options.title = side.label + ": " + StoryboardTitle(object_name, side.plan, side.params);
  return StoryboardFigure(side.plan, side.sampled, side.hand, options);
}

}  // namespace

std::vector<std::array<std::string, 3>> ComparisonRows(const ComparedPlan& first,
                                                       const ComparedPlan& second) {
  std::vector<std::array<std::string, 3>> rows;
  rows.push_back({"", first.label, second.label});
  const auto row = [&](const std::string& name, auto value) {
    const auto cell = [&](const Plan& plan) {
      return plan.status == PlanStatus::kFound ? value(plan) : std::string("-");
    };
    rows.push_back({name, cell(first.plan), cell(second.plan)});
  };
  rows.push_back({"status", ToString(first.plan.status), ToString(second.plan.status)});
  row("cost (um)", [](const Plan& p) { return fmt::format("{:.3f}", p.cost_um); });
  row("rolls", [](const Plan& p) { return std::to_string(p.roll_steps); });
  row("adds", [](const Plan& p) { return std::to_string(p.add_steps); });
  row("re-adds", [](const Plan& p) { return std::to_string(p.readd_steps); });
  row("removes", [](const Plan& p) { return std::to_string(p.remove_steps); });
  row("gaiting steps", [](const Plan& p) { return std::to_string(p.gaiting_steps); });
  row("smallest margin", [](const Plan& p) { return fmt::format("{:.4g}", p.min_margin); });
  row("largest drift (um)", [](const Plan& p) { return fmt::format("{:.3g}", p.max_contact_drift_um); });
  rows.push_back({"expansions", std::to_string(first.plan.expansions),
                  std::to_string(second.plan.expansions)});
  return rows;
}

std::string ComparisonTableText(const std::vector<std::array<std::string, 3>>& rows) {
  std::array<std::size_t, 3> widths{};
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < 3; ++c) widths[c] = std::max(widths[c], row[c].size());
  }
  std::string text;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < 3; ++c) {
      line += row[c] + std::string(widths[c] - row[c].size() + (c < 2 ? 2 : 0), ' ');
    }
    line.erase(line.find_last_not_of(' ') + 1);
    text += line + "\n";
  }
  return text;
}

Figure ComparisonFigure(const std::string& object_name, const ComparedPlan& first,
                        const ComparedPlan& second) {
  const auto left = std::make_shared<const Figure>(SideFigure(object_name, first));
  const auto right = std::make_shared<const Figure>(SideFigure(object_name, second));
  const auto rows = std::make_shared<const std::vector<std::array<std::string, 3>>>(
      ComparisonRows(first, second));
  const double boards_px = std::max(left->height, right->height);
  Figure figure;
  figure.width = static_cast<int>(2 * kMarginPx + left->width + kGapPx + right->width);
  figure.height = static_cast<int>(kMarginPx + kTitlePx + boards_px + kGapPx +
                                   kRowPx * rows->size() + kMarginPx);
  const std::string title = object_name + ": " + first.label + " (left) against " +
                            second.label + " (right), the same rotation and start";
  figure.draw = [left, right, rows, boards_px, title](Canvas& canvas) {
    canvas.Text({kMarginPx, kMarginPx + 0.5 * kTitlePx}, title,
                {kTextScale, TextAlign::kLeft, false, kInk});
    const double top = kMarginPx + kTitlePx;
    OffsetCanvas left_canvas(canvas, {kMarginPx, top});
    left->draw(left_canvas);
    const double right_x = kMarginPx + left->width + kGapPx;
    canvas.Line({right_x - 0.5 * kGapPx, top}, {right_x - 0.5 * kGapPx, top + boards_px}, 1.0,
                kRule);
    OffsetCanvas right_canvas(canvas, {right_x, top});
    right->draw(right_canvas);
    // The table: names left-aligned, the two values right-aligned in their columns.
    const double table_top = top + boards_px + kGapPx;
    const double name_x = kMarginPx + 12, first_x = name_x + 480, second_x = first_x + 240;
    for (std::size_t r = 0; r < rows->size(); ++r) {
      const double y = table_top + (r + 0.5) * kRowPx;
      const auto& row = (*rows)[r];
      canvas.Text({name_x, y}, row[0], {kTextScale, TextAlign::kLeft, false, kInk});
      canvas.Text({first_x, y}, row[1], {kTextScale, TextAlign::kRight, false, kInk});
      canvas.Text({second_x, y}, row[2], {kTextScale, TextAlign::kRight, false, kInk});
      if (r == 0) {
        canvas.Line({name_x, table_top + kRowPx}, {second_x, table_top + kRowPx}, 1.0, kRule);
      }
    }
  };
  return figure;
}

}  // namespace microdex
