#pragma once

#include <string>
#include <string_view>

#include "planner/geometry/contour.h"
#include "planner/model_version.h"
#include "planner/params.h"

namespace microdex::server {

/// The canonical encoding of an object's geometry: its kind and its canonical points
/// (Contour::canonical_points, docs/model.md section 1) as integers of 0.001 um. The name is
/// not part of it.
std::string CanonicalObjectBytes(const Contour& contour);

/// The content id of an object: the hex SHA-256 of `CanonicalObjectBytes`.
std::string ObjectId(const Contour& contour);

/// The cache key of the full maps up to `max_k` of `contour` under `params`: the hex
/// SHA-256 of the canonical object, every parameter that changes a map (docs/model.md
/// sections 2 to 5: radius, mu, pull-off, adhesion mode, step, gap, corner angle and
/// clearance, minimum margin, w_ext, w_sub) and `kModelVersion`. The finger count,
/// costs, hand and object position do not change maps up to k = 3 and are left out.
std::string MapKey(const Contour& contour, const ModelParams& params, int max_k);

}  // namespace microdex::server
