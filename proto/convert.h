#pragma once

#include <nlohmann/json.hpp>

#include "microdex/v1/microdex.pb.h"
#include "planner/geometry/contour.h"
#include "planner/contact/params.h"
#include "planner/search/plan.h"
#include "planner/search/start_spec.h"

namespace microdex {

/// The planner's object shape from its message.
/// @throws std::invalid_argument for an unspecified kind.
ObjectShape ShapeFromProto(const v1::ObjectShape& message);
/// The message of `shape`; ShapeFromProto gives `shape` back exactly.
v1::ObjectShape ShapeToProto(const ObjectShape& shape);

/// The configuration JSON (docs/formats.md keys) of the fields present in `message`,
/// for ApplyConfigJson: the server and the offline client then share one parser,
/// one set of defaults and one set of error messages.
nlohmann::json ParamsToConfigJson(const v1::Params& message);
/// The message of one finger base (home and travel region).
v1::FingerBase FingerBaseToProto(const FingerBase& base);
/// Every field of `params` as a message; ApplyConfigJson(ParamsToConfigJson(it))
/// over any base gives `params` back.
v1::Params ParamsToProto(const ModelParams& params);

/// The planner's start from its message.
/// @throws std::invalid_argument for an unknown mode.
StartSpec StartFromProto(const v1::StartSpec& message);
/// The message of `start`.
v1::StartSpec StartToProto(const StartSpec& start);

/// The plan message of `plan` (every field, bit-exact doubles).
v1::Plan PlanToProto(const Plan& plan);
/// The planner's plan from its message; PlanFromProto(PlanToProto(p)) equals p.
/// @throws std::invalid_argument for an unspecified status or action.
Plan PlanFromProto(const v1::Plan& message);

}  // namespace microdex
