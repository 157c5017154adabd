#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "planner/maps/full_maps.h"
#include "server/map_source.h"

namespace microdex::server {

/// A persistent content-addressed store of maps behind the in-memory cache: the
/// embedded on-disk store of one server, or a store that several replicas share.
/// Entries are EncodeMapEntry's bytes under a map key (`MapKey`): they carry that key
/// and a checksum, both verified on every read; an entry that fails (damaged, or the
/// maps of another key) is deleted and reported as corrupt, never served. Thread-safe.
class MapStore {
 public:
  /// Thrown by the calls of a store that cannot be reached now (a shared store that is
  /// down or stalled): the caller goes on without it.
  class Unavailable : public std::runtime_error {
   public:
    using std::runtime_error::runtime_error;
  };

  /// kOutdated: an entry of an older store format, deleted unread (it is recomputed).
  enum class LoadStatus { kMissing, kLoaded, kCorrupt, kOutdated };
  struct LoadResult {
    LoadStatus status = LoadStatus::kMissing;
    FullMaps maps;      ///< when kLoaded
    std::string error;  ///< when kCorrupt or kOutdated: why the entry was discarded
  };
  struct Entry {
    std::string key;
    std::uint64_t bytes = 0;
  };

  virtual ~MapStore() = default;

  /// The maps stored under `key`; a corrupt or truncated entry is deleted and
  /// reported as kCorrupt.
  virtual LoadResult Load(std::string_view key) const = 0;
  /// Stores `maps` under `key` atomically (replacing any entry).
  /// @throws std::runtime_error on an I/O error (no partial entry remains).
  virtual void Store(std::string_view key, const FullMaps& maps) const = 0;
  /// Deletes the entry of `key`; false when there was none.
  virtual bool Remove(std::string_view key) const = 0;
  /// Every map entry, in key order.
  virtual std::vector<Entry> List() const = 0;
  /// kDisk or kShared: the cache tier that a hit in this store is (replies, metrics).
  virtual MapSource tier() const = 0;
  /// False while the store cannot be reached (its calls throw Unavailable).
  virtual bool available() const { return true; }
};

/// The version of the store's entry format. Version 1 held SerializeMaps' bytes
/// alone; version 2 puts them behind a header that names the entry's key.
inline constexpr std::uint32_t kStoreFormatVersion = 2;

/// The bytes of the store entry of `maps` under `key`: "MDXENTRY", the u32
/// little-endian kStoreFormatVersion, the 64 characters of `key`, then
/// SerializeMaps(maps) (which ends with its checksum).
std::string EncodeMapEntry(std::string_view key, const FullMaps& maps);

/// The entry of `key` read back from `bytes`: kLoaded when its header names `key` and
/// DeserializeMaps accepts the rest (checksum, sizes); kOutdated for an entry of an
/// older format; else kCorrupt with its reason (a damaged header, another key's maps).
MapStore::LoadResult DecodeMapEntry(std::string_view key, std::string_view bytes);

}  // namespace microdex::server
