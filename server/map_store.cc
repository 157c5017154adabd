#include "server/map_store.h"

#include <exception>

namespace microdex::server {

MapStore::LoadResult DecodeMapEntry(const std::string& bytes) {
  MapStore::LoadResult result;
  try {
    result.maps = DeserializeMaps(bytes);
    result.status = MapStore::LoadStatus::kLoaded;
  } catch (const std::exception& e) {
    result.status = MapStore::LoadStatus::kCorrupt;
    result.error = e.what();
  }
  return result;
}

}  // namespace microdex::server
