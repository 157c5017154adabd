#pragma once

#include <string>
#include <string_view>

#include "identity/content_id.h"
#include "planner/geometry/contour.h"
#include "planner/maps/model_version.h"
#include "planner/contact/params.h"

namespace microdex::server {

// The object's canonical bytes and content id, shared with the device
// (identity/content_id.h).
using microdex::CanonicalObjectBytes;
using microdex::ObjectId;

/// The cache key of the full maps up to `max_k` of `contour` under `params`: the hex
/// SHA-256 of the canonical object, every parameter that changes a map (docs/model.md
/// sections 2 to 5: radius, mu, pull-off, adhesion mode, step, gap, corner angle and
/// clearance, minimum margin, w_ext, w_sub) and `kModelVersion`. The finger count,
/// costs, hand and object position do not change maps up to k = 3 and are left out.
std::string MapKey(const Contour& contour, const ModelParams& params, int max_k);

}  // namespace microdex::server
