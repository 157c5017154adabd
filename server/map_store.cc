#include "server/map_store.h"

#include <exception>
#include <stdexcept>
#include <string>

namespace microdex::server {
namespace {

constexpr std::string_view kEntryMagic = "MDXENTRY";
// Every entry of format 1 began with SerializeMaps' own magic.
constexpr std::string_view kFormat1Magic = "MDXMAPS";
constexpr std::size_t kKeyChars = 64;
constexpr std::size_t kHeaderBytes = kEntryMagic.size() + 4 + kKeyChars;

MapStore::LoadResult Discarded(MapStore::LoadStatus status, std::string why) {
  MapStore::LoadResult result;
  result.status = status;
  result.error = std::move(why);
  return result;
}

}  // namespace

std::string EncodeMapEntry(std::string_view key, const FullMaps& maps) {
  if (key.size() != kKeyChars) throw std::invalid_argument("a map key has 64 characters");
  std::string bytes(kEntryMagic);
  for (int byte = 0; byte < 4; ++byte) {
    bytes.push_back(static_cast<char>((kStoreFormatVersion >> (8 * byte)) & 0xff));
  }
  bytes.append(key);
  bytes.append(SerializeMaps(maps));
  return bytes;
}

MapStore::LoadResult DecodeMapEntry(std::string_view key, std::string_view bytes) {
  using Status = MapStore::LoadStatus;
  if (bytes.starts_with(kFormat1Magic)) {
    return Discarded(Status::kOutdated, "an entry of store format 1 (this server writes " +
                                            std::to_string(kStoreFormatVersion) + ")");
  }
  if (bytes.size() < kHeaderBytes || !bytes.starts_with(kEntryMagic)) {
    return Discarded(Status::kCorrupt, "not a map entry (damaged header)");
  }
  std::uint32_t version = 0;
  for (int byte = 0; byte < 4; ++byte) {
    version |= std::uint32_t{static_cast<unsigned char>(bytes[kEntryMagic.size() + byte])} << (8 * byte);
  }
  if (version != kStoreFormatVersion) {
    return Discarded(version < kStoreFormatVersion ? Status::kOutdated : Status::kCorrupt,
                     "an entry of store format " + std::to_string(version) + " (this server writes " +
                         std::to_string(kStoreFormatVersion) + ")");
  }
  if (bytes.substr(kEntryMagic.size() + 4, kKeyChars) != key) {
    return Discarded(Status::kCorrupt, "the entry holds the maps of another key");
  }
  MapStore::LoadResult result;
  try {
    result.maps = DeserializeMaps(bytes.substr(kHeaderBytes));
    result.status = Status::kLoaded;
  } catch (const std::exception& e) {
    return Discarded(Status::kCorrupt, e.what());
  }
  return result;
}

}  // namespace microdex::server
