// libFuzzer target: the map store's entry format (disk and Redis entries), as read
// back by every server. The input is read twice: as an entry under the key that its
// header names, and as the maps encoding after it with its checksum made right (so
// that the fuzzer reaches the decoding of the bit vectors behind the checksum). An
// entry is either refused (kCorrupt, kOutdated) or encodes back to the same bytes.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "planner/maps/crc64.h"
#include "planner/maps/full_maps.h"
#include "server/map_store.h"

namespace {

constexpr std::size_t kKeyAt = 8 + 4;  // "MDXENTRY", the format version
constexpr std::size_t kKeyBytes = 64;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using microdex::server::MapStore;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string key = bytes.size() >= kKeyAt + kKeyBytes
                              ? std::string(bytes.substr(kKeyAt, kKeyBytes))
                              : std::string(kKeyBytes, '0');
  const MapStore::LoadResult entry = microdex::server::DecodeMapEntry(key, bytes);
  if (entry.status == MapStore::LoadStatus::kLoaded &&
      microdex::server::EncodeMapEntry(key, entry.maps) != bytes) {
    __builtin_trap();
  }
  if (entry.status != MapStore::LoadStatus::kLoaded && entry.error.empty()) __builtin_trap();

  if (bytes.size() < 8) return 0;
  std::string sealed(bytes);
  const std::uint64_t crc = microdex::internal::Crc64(bytes.substr(0, bytes.size() - 8));
  for (int i = 0; i < 8; ++i) sealed[sealed.size() - 8 + i] = static_cast<char>(crc >> (8 * i));
  try {
    const microdex::FullMaps maps = microdex::DeserializeMaps(sealed);
    if (microdex::SerializeMaps(maps) != sealed) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
