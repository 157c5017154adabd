#include "server/job_store.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "server/disk_store.h"
#include "server/sha256.h"

namespace microdex::server {
namespace {

namespace fs = std::filesystem;

constexpr size_t kChecksumDigits = 64;

bool IsJobKey(std::string_view key) {
  if (key.empty() || key.size() > 64) return false;
  for (char c : key) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

}  // namespace

std::string EncodeJobEntry(const google::protobuf::MessageLite& message) {
  const std::string payload = message.SerializeAsString();
  return Sha256Hex(payload) + payload;
}

bool DecodeJobEntry(std::string_view bytes, google::protobuf::MessageLite& message) {
  return bytes.size() >= kChecksumDigits &&
         Sha256Hex(bytes.substr(kChecksumDigits)) == bytes.substr(0, kChecksumDigits) &&
         message.ParseFromArray(bytes.data() + kChecksumDigits, static_cast<int>(bytes.size() - kChecksumDigits));
}

JobStore::JobStore(fs::path dir) : dir_(std::move(dir)) {
  std::error_code error;
  fs::create_directories(dir_ / "tmp", error);
  if (error) {
    throw std::runtime_error("cannot create jobs directory '" + (dir_ / "tmp").string() +
                             "': " + error.message());
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(dir_ / "tmp")) {
    fs::remove(entry.path(), error);
  }
}

fs::path JobStore::PathOf(std::string_view key) const {
  if (!IsJobKey(key)) throw std::invalid_argument("bad job key '" + std::string(key) + "'");
  return dir_ / (std::string(key) + ".job");
}

void JobStore::Save(std::string_view key, const v1::StoredJob& job) const {
  WriteFileAtomically(PathOf(key), EncodeJobEntry(job), dir_ / "tmp");
}

void JobStore::Remove(std::string_view key) const {
  std::error_code error;
  fs::remove(PathOf(key), error);
}

std::vector<v1::StoredJob> JobStore::LoadAll(std::vector<std::string>& discarded) const {
  std::vector<v1::StoredJob> jobs;
  std::error_code error;
  for (fs::directory_iterator it(dir_, error), end; it != end; it.increment(error)) {
    if (error) break;
    if (!it->is_regular_file() || it->path().extension() != ".job") continue;
    std::ifstream file(it->path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << file.rdbuf();
    const std::string text = std::move(bytes).str();
    v1::StoredJob job;
    if (!DecodeJobEntry(text, job)) {
      discarded.push_back(it->path().string());
      fs::remove(it->path(), error);
      continue;
    }
    jobs.push_back(std::move(job));
  }
  return jobs;
}

}  // namespace microdex::server
