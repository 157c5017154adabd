#pragma once

#include <string>
#include <vector>

#include "planner/geometry/sampling.h"
#include "planner/figures/canvas.h"
#include "planner/contact/params.h"
#include "planner/search/hand_model.h"
#include "planner/search/plan.h"

namespace microdex {

/// How a plan's storyboard is drawn.
struct StoryboardOptions {
  int roll_stride = 4;        ///< a panel every this many rolls between other key steps
  int columns = 4;            ///< panels per row
  int panel_px = 360;         ///< side of a panel's drawing area
  double mu = 0.0;            ///< friction-cone edges at the contacts when positive
  double clearance_um = 0.0;  ///< for gaiting paths the plan lacks (FillPlanGeometry)
  std::string title;          ///< a line above the panels (StoryboardTitle); empty: none
};

/// A storyboard's title with the parameters it was planned under: "arbitrary, 132 deg
/// (found, cost 12.3 um): 3 fingers r 5 um, mu 0.3, pull-off 0.6 uN (sticky), step 1
/// um, rectangular hand".
std::string StoryboardTitle(const std::string& object_name, const Plan& plan,
                            const ModelParams& params);

/// The steps that get a panel: the start, every add and remove, every
/// `roll_stride`-th roll since the previous key step, and the last step.
/// @throws std::invalid_argument when `roll_stride` is not positive.
std::vector<int> StoryboardKeySteps(const Plan& plan, int roll_stride);

/// The colour of finger `f` (a fixed palette, repeating after five fingers).
Rgb FingerColour(int finger);
/// The faint colour of finger `f`'s travel region.
Rgb FaintFingerColour(int finger);

/// The caption of step `k`: "step 7: add finger 2", "step 8: roll".
std::string StepCaption(const Plan& plan, int k);

/// A storyboard of `plan` like the paper's Fig. 7-10: one panel per key step, in
/// rows of `columns`, each with the object at its world pose (the same scale and
/// view in every panel), the travel regions of limited hands (faint outlines), the
/// finger discs in their colours and numbered (engaged filled, free hollow, so each
/// finger is one disc of its colour per panel), the contact points, the
/// friction-cone edges (when `mu > 0`), the gaiting path of add and remove steps,
/// and a caption (the panel's letter, `StepCaption` and the rotation in degrees);
/// the title above and, below, a legend of the symbols with a scale bar in um.
/// Write it with `WriteFigure` (.svg or .png).
/// @throws std::invalid_argument for a bad option, or as FillPlanGeometry does.
Figure StoryboardFigure(const Plan& plan, const SampledContour& sampled, const HandModel& hand,
                        const StoryboardOptions& options = {});

}  // namespace microdex
