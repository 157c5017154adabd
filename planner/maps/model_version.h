#pragma once

#include <string_view>

namespace microdex {

/// The version of the planning model (docs/model.md) and of the kernels that compute its
/// maps. Whatever stores maps keys them by it (the server's map cache): bump it
/// whenever a change of the model or of the kernels changes what a map contains, so
/// that stale stored maps are never served.
inline constexpr std::string_view kModelVersion = "microdex-model-1";

}  // namespace microdex
