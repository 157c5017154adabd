#include "server/disk_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace microdex::server {
namespace {

namespace fs = std::filesystem;

std::runtime_error IoError(const std::string& what, const fs::path& path) {
  return std::runtime_error(what + " '" + path.string() + "': " + std::strerror(errno));
}

// Writes all of `bytes` to `fd`.
void WriteAll(int fd, std::string_view bytes, const fs::path& path) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw IoError("cannot write", path);
    }
    bytes.remove_prefix(static_cast<size_t>(n));
  }
}

void FsyncDirectory(const fs::path& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) throw IoError("cannot open directory", directory);
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw IoError("cannot fsync directory", directory);
}

std::optional<std::string> ReadFile(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return std::nullopt;
  std::ostringstream text;
  text << file.rdbuf();
  return std::move(text).str();
}

}  // namespace

bool IsContentKey(std::string_view key) {
  if (key.size() != 64) return false;
  for (char c : key) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

DiskStore::DiskStore(fs::path root, std::chrono::milliseconds write_pause, std::uint64_t budget_bytes)
    : root_(std::move(root)), write_pause_(write_pause), budget_bytes_(budget_bytes) {
  std::error_code error;
  for (const char* sub : {"maps", "objects", "tmp"}) {
    fs::create_directories(root_ / sub, error);
    if (error) {
      throw std::runtime_error("cannot create cache directory '" + (root_ / sub).string() +
                               "': " + error.message());
    }
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(root_ / "tmp")) {
    if (fs::remove(entry.path(), error)) ++removed_temporaries_;
  }
}

fs::path DiskStore::MapPath(std::string_view key) const {
  if (!IsContentKey(key)) throw std::invalid_argument("bad map key '" + std::string(key) + "'");
  return root_ / "maps" / std::string(key.substr(0, 2)) / (std::string(key) + ".maps");
}

void WriteFileAtomically(const fs::path& path, std::string_view bytes, const fs::path& temporary_dir,
                         std::chrono::milliseconds pause) {
  static std::atomic<std::uint64_t> counter{0};
  const fs::path temporary =
      temporary_dir /
      (path.filename().string() + "." + std::to_string(::getpid()) + "." +
       std::to_string(counter.fetch_add(1)) + ".tmp");
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError("cannot create", temporary);
  try {
    const size_t half = bytes.size() / 2;
    WriteAll(fd, bytes.substr(0, half), temporary);
    if (pause.count() > 0) std::this_thread::sleep_for(pause);
    WriteAll(fd, bytes.substr(half), temporary);
    if (::fsync(fd) != 0) throw IoError("cannot fsync", temporary);
  } catch (...) {
    ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
  ::close(fd);
  std::error_code error;
  fs::create_directories(path.parent_path(), error);
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::runtime_error failure = IoError("cannot rename into", path);
    ::unlink(temporary.c_str());
    throw failure;
  }
  FsyncDirectory(path.parent_path());
}

void DiskStore::WriteAtomically(const fs::path& path, std::string_view bytes) const {
  WriteFileAtomically(path, bytes, root_ / "tmp", write_pause_);
}

DiskStore::LoadResult DiskStore::Load(std::string_view key) const {
  const fs::path path = MapPath(key);
  const std::optional<std::string> bytes = ReadFile(path);
  if (!bytes) return {};
  LoadResult result = DecodeMapEntry(key, *bytes);
  std::error_code error;
  if (result.status != LoadStatus::kLoaded) {
    fs::remove(path, error);
  } else {
    fs::last_write_time(path, fs::file_time_type::clock::now(), error);  // used now (LRU)
  }
  return result;
}

void DiskStore::Store(std::string_view key, const FullMaps& maps) const {
  const fs::path path = MapPath(key);
  WriteAtomically(path, EncodeMapEntry(key, maps));
  if (budget_bytes_ > 0) EvictOverBudget(path);
}

void DiskStore::EvictOverBudget(const fs::path& keep) const {
  std::lock_guard lock(eviction_mutex_);
  struct File {
    fs::file_time_type used;
    fs::path path;
    std::uint64_t bytes;
  };
  std::vector<File> files;
  std::uint64_t total = 0;
  std::error_code error;
  for (fs::recursive_directory_iterator it(root_ / "maps", error), end; it != end; it.increment(error)) {
    if (error) break;
    if (!it->is_regular_file(error) || it->path().extension() != ".maps") continue;
    const std::uint64_t bytes = it->file_size(error);
    if (error) continue;  // deleted meanwhile
    files.push_back({it->last_write_time(error), it->path(), bytes});
    total += bytes;
  }
  std::sort(files.begin(), files.end(), [](const File& a, const File& b) { return a.used < b.used; });
  for (const File& file : files) {
    if (total <= budget_bytes_) break;
    if (file.path == keep) continue;
    // An unlinked entry stays readable by whoever opened it; new readers miss it.
    if (fs::remove(file.path, error)) total -= file.bytes;
  }
}

bool DiskStore::Remove(std::string_view key) const {
  std::error_code error;
  return fs::remove(MapPath(key), error);
}

std::vector<DiskStore::Entry> DiskStore::List() const {
  std::vector<Entry> entries;
  std::error_code error;
  for (fs::recursive_directory_iterator it(root_ / "maps", error), end; it != end;
       it.increment(error)) {
    if (error) break;
    if (!it->is_regular_file() || it->path().extension() != ".maps") continue;
    const std::string key = it->path().stem().string();
    if (IsContentKey(key)) entries.push_back({key, it->file_size(error)});
  }
  std::sort(entries.begin(), entries.end(),
            [](const Entry& a, const Entry& b) { return a.key < b.key; });
  return entries;
}

void DiskStore::StoreObject(std::string_view id, std::string_view json) const {
  if (!IsContentKey(id)) throw std::invalid_argument("bad object id '" + std::string(id) + "'");
  WriteAtomically(root_ / "objects" / (std::string(id) + ".json"), json);
}

std::optional<std::string> DiskStore::LoadObject(std::string_view id) const {
  if (!IsContentKey(id)) return std::nullopt;
  return ReadFile(root_ / "objects" / (std::string(id) + ".json"));
}

}  // namespace microdex::server
