#pragma once

#include <chrono>

#include <nlohmann/json.hpp>

#include "client/dashboard/requests.h"
#include "client/lib/remote_client.h"

namespace microdex::dashboard {

/// The Plan page's answer to `call`, planned by `server` (each call bounded by
/// `timeout`): {"object", "spec"} and, for one plan, its side's fields below; with
/// --compare, "sides" (both, each with its "label"), "comparison_svg" (the figure of
/// `microdex plan --compare`: both storyboards side by side and the table) and
/// "comparison_rows" (that table, as the CLI prints it). A side: "plan" (the plan JSON),
/// "cache_tier" of its maps and, when found, "storyboard_svg", "animation_html" and
/// "trajectory_csv".
/// @throws client::RemoteError for a call the server refused.
nlohmann::json PlanAnswer(const client::RemoteClient& server, const PlanCall& call,
                          std::chrono::milliseconds timeout);

}  // namespace microdex::dashboard
