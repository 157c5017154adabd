#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "microdex/v1/microdex.pb.h"

namespace microdex::server {

/// `message`'s bytes behind their SHA-256 (64 hex digits): how a job is kept, on disk
/// and in the shared store.
std::string EncodeJobEntry(const google::protobuf::MessageLite& message);
/// Parses EncodeJobEntry's `bytes` into `message`; false when the checksum or the
/// parse fails (the entry is damaged: never served).
bool DecodeJobEntry(std::string_view bytes, google::protobuf::MessageLite& message);

/// The jobs of one server on disk, apart from the map cache (its eviction never
/// touches them): one file per job, `<dir>/<key>.job`, holding the SHA-256 (64 hex
/// digits) of the StoredJob bytes that follow it. Writes are atomic
/// (WriteFileAtomically); a file whose checksum fails is deleted on load, never served.
/// Thread-safe for distinct keys.
class JobStore {
 public:
  /// Creates `dir` (and its tmp/) and deletes temporaries left by a crash.
  /// @throws std::runtime_error when the directories cannot be made.
  explicit JobStore(std::filesystem::path dir);

  /// Stores `job` under `key` (a job id's hex part), replacing any earlier version.
  /// @throws std::runtime_error on an I/O error.
  void Save(std::string_view key, const v1::StoredJob& job) const;
  /// Deletes the file of `key`.
  void Remove(std::string_view key) const;

  /// Every job read back; `discarded` receives what was deleted for a failed checksum.
  std::vector<v1::StoredJob> LoadAll(std::vector<std::string>& discarded) const;

  const std::filesystem::path& dir() const { return dir_; }
  /// The file of `key` (tests corrupt it on purpose).
  std::filesystem::path PathOf(std::string_view key) const;

 private:
  std::filesystem::path dir_;
};

}  // namespace microdex::server
