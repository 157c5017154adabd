#pragma once

#include <filesystem>
#include <fstream>

#include "device/recording/recording.h"

namespace microdex::device {

/// Where recordings go and how many are kept.
struct RecordingStore {
  std::filesystem::path dir;
  int keep = 100;  ///< the newest recordings kept; older ones are deleted
};

/// Writes one recording, a line per entry as it happens. The file is
/// `<dir>/<UTC time>-<execution id>.jsonl.part` while written and is renamed to
/// `.jsonl` once its end line is on disk, so a name without `.part` is always a
/// whole recording. A recording not finished (the daemon killed) stays `.part`.
class RecordingWriter {
 public:
  /// Creates the directory if needed, opens the file and writes `header`.
  /// @throws std::runtime_error naming the file when it cannot be written.
  RecordingWriter(const RecordingStore& store, const RecordingHeader& header);

  /// Appends one entry.
  /// @throws std::runtime_error when the write fails (a full disk).
  template <typename Entry>
  void Write(const Entry& entry);

  /// Writes `end`, closes and renames the file, then deletes the oldest recordings
  /// (finished or not) beyond `store.keep`. The finished file's path.
  /// @throws std::runtime_error when the write or the rename fails.
  std::filesystem::path Finish(const RecordingEnd& end);

  /// The path being written (`.part`).
  const std::filesystem::path& part_path() const { return part_; }

 private:
  void WriteLine(const std::string& line);

  RecordingStore store_;
  std::filesystem::path part_;
  std::ofstream file_;
};

/// The recordings in `dir` (finished and `.part`), oldest first (by name: the names
/// begin with the UTC time).
std::vector<std::filesystem::path> ListRecordings(const std::filesystem::path& dir);

}  // namespace microdex::device
