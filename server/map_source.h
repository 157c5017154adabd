#pragma once

#include <string_view>

namespace microdex::server {

/// Where a request's maps came from: a tier of the map cache.
enum class MapSource {
  kMemory,     ///< the in-memory LRU
  kDisk,       ///< the on-disk store (checksum verified)
  kShared,     ///< the store shared by several replicas (checksum verified)
  kComputed,   ///< computed for this request
  kCoalesced,  ///< delivered by another request's identical load or computation
};

/// "memory", "disk", "shared", "computed" or "coalesced": the name that replies
/// (`cache_tier`) and metrics (label `tier`) give the tier.
constexpr std::string_view ToString(MapSource source) {
  switch (source) {
    case MapSource::kMemory: return "memory";
    case MapSource::kDisk: return "disk";
    case MapSource::kShared: return "shared";
    case MapSource::kComputed: return "computed";
    case MapSource::kCoalesced: return "coalesced";
  }
  return "unknown";
}

}  // namespace microdex::server
