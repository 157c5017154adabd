#pragma once

#include <string>
#include <vector>

#include "planner/geometry/contour.h"
#include "planner/contact/params.h"

namespace microdex {

/// The object sizes the model is meant for (the paper's micro-objects), in um: an
/// object whose largest side lies outside them was most likely read in the wrong
/// units.
inline constexpr double kUsualObjectMinUm = 1.0;
inline constexpr double kUsualObjectMaxUm = 200.0;
/// Above this many samples the maps take minutes and gigabytes.
inline constexpr int kManySamples = 5000;

/// Warnings, not errors, about an object and its parameters that plan but most likely
/// not as the user meant, each a sentence with the numbers: the object's size (the
/// largest side of its bounding box) outside kUsualObjectMinUm to kUsualObjectMaxUm,
/// a finger radius larger than the object (its characteristic length L_c, the
/// largest distance from its centroid to its outline), and a sample count above
/// kManySamples. Empty when nothing is unusual. `name` names the object.
std::vector<std::string> ObjectWarnings(const std::string& name, const Contour& contour,
                                        const ModelParams& params);

}  // namespace microdex
