#pragma once

#include "planner/figures/png_image.h"

namespace microdex {

/// The colour of sticky fingers in every figure (the M_2 overlay, the experiment's
/// cost and convergence plots), so that the figures of Fig. 11 and 13 agree.
inline constexpr Rgb kStickyColour{45, 105, 215};
/// The colour of non-sticky fingers in every figure.
inline constexpr Rgb kNonStickyColour{245, 200, 25};

}  // namespace microdex
