#pragma once

#include <string>

#include "planner/geometry/contour.h"
#include "planner/search/hand_model.h"

namespace microdex {

/// The canonical encoding of an object's geometry: its kind and its canonical points
/// (Contour::canonical_points, docs/model.md section 1) as integers of 0.001 um. The name is
/// not part of it.
std::string CanonicalObjectBytes(const Contour& contour);

/// The content id of an object: the hex SHA-256 of `CanonicalObjectBytes`. The server
/// names registered objects by it and the device reports the object it holds by it,
/// so that the two can tell whether a plan was made for what lies on the stage.
std::string ObjectId(const Contour& contour);

/// The digest of a hand as plans use it: the hex SHA-256 of its finger count, object
/// position, finger radius and every base (home and travel region), as exact
/// hexadecimal numbers. Two hands with the same digest give the same trajectories.
std::string HandDigest(const HandModel& hand);

}  // namespace microdex
