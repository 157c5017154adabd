#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "planner/maps/full_maps.h"

namespace microdex::server {

/// A persistent content-addressed store of maps behind the in-memory cache: the
/// embedded on-disk store of one server, or a store that several replicas share.
/// Entries are the bytes of SerializeMaps under a map key (`MapKey`); their checksum
/// is verified on every read, and an entry that fails is deleted and reported as
/// corrupt, never served. Thread-safe.
class MapStore {
 public:
  enum class LoadStatus { kMissing, kLoaded, kCorrupt };
  struct LoadResult {
    LoadStatus status = LoadStatus::kMissing;
    FullMaps maps;      ///< when kLoaded
    std::string error;  ///< when kCorrupt: why the entry was discarded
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
  /// "disk" or "shared": the cache tier that a hit in this store is (replies, metrics).
  virtual std::string_view tier() const = 0;
};

/// An entry's bytes read back: kLoaded when DeserializeMaps accepts them (checksum,
/// sizes), else kCorrupt with its reason.
MapStore::LoadResult DecodeMapEntry(const std::string& bytes);

}  // namespace microdex::server
