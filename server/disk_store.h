#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/maps/full_maps.h"
#include "server/map_store.h"

namespace microdex::server {

/// The embedded on-disk content-addressed store under one directory: maps under
/// `maps/<key[0..1]>/<key>.maps` (the bytes of EncodeMapEntry), registered objects
/// under `objects/<id>.json`. Writes go to `tmp/`, are fsynced and renamed into place
/// (then the directory is fsynced), so a crash leaves either the whole entry or none;
/// reads verify the key and checksum and discard an entry that fails. Thread-safe.
class DiskStore final : public MapStore {
 public:
  /// Creates the directories and deletes temporaries left by a crash. After each
  /// write, map entries beyond `budget_bytes` (0: no budget) are deleted, the least
  /// recently used first (a read marks an entry used); the newest entry stays even
  /// when it alone exceeds the budget. `write_pause` (fault-injection tests only)
  /// sleeps halfway through each write.
  /// @throws std::runtime_error when the directories cannot be made.
  explicit DiskStore(std::filesystem::path root,
                     std::chrono::milliseconds write_pause = std::chrono::milliseconds(0),
                     std::uint64_t budget_bytes = 0);

  LoadResult Load(std::string_view key) const override;
  void Store(std::string_view key, const FullMaps& maps) const override;
  bool Remove(std::string_view key) const override;
  std::vector<Entry> List() const override;
  MapSource tier() const override { return MapSource::kDisk; }

  /// Stores the object JSON of a registered object atomically.
  void StoreObject(std::string_view id, std::string_view json) const;
  /// The object JSON of `id`, if stored.
  std::optional<std::string> LoadObject(std::string_view id) const;

  /// The path of the entry of `key` (tests corrupt it on purpose).
  std::filesystem::path MapPath(std::string_view key) const;
  /// How many temporaries the constructor deleted.
  int removed_temporaries() const { return removed_temporaries_; }

 private:
  void WriteAtomically(const std::filesystem::path& path, std::string_view bytes) const;
  // Deletes the least recently used map entries but `keep` until the budget holds.
  void EvictOverBudget(const std::filesystem::path& keep) const;

  std::filesystem::path root_;
  std::chrono::milliseconds write_pause_;
  std::uint64_t budget_bytes_;
  mutable std::mutex eviction_mutex_;  // one eviction at a time
  int removed_temporaries_ = 0;
};

/// Writes `bytes` to `path` through a temporary in `temporary_dir` (same file system),
/// fsynced and renamed into place, then fsyncs the directory: a crash leaves the old
/// file or the new one, never part of one. `pause` (fault-injection tests only) sleeps
/// halfway through the write.
/// @throws std::runtime_error naming the path on an I/O error (the temporary is removed).
void WriteFileAtomically(const std::filesystem::path& path, std::string_view bytes,
                         const std::filesystem::path& temporary_dir,
                         std::chrono::milliseconds pause = std::chrono::milliseconds(0));

/// Whether `key` is 64 lowercase hex digits (a map key or object id).
bool IsContentKey(std::string_view key);

}  // namespace microdex::server
