#include "device/recording/recording_writer.h"

#include <algorithm>
#include <ctime>
#include <stdexcept>

#include "device/recording/recording_lines.h"

namespace microdex::device {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFinished = ".jsonl";
constexpr const char* kPart = ".jsonl.part";

bool EndsWith(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// "20261217T091530.123Z": sorts as the time does.
std::string UtcStamp(std::int64_t t_ns) {
  const std::time_t seconds = static_cast<std::time_t>(t_ns / 1000000000);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y%m%dT%H%M%S", &utc);
  char millis[8];
  std::snprintf(millis, sizeof(millis), ".%03dZ", static_cast<int>((t_ns / 1000000) % 1000));
  return std::string(text) + millis;
}

// The execution id as a safe file name part (letters, digits, '.', '_', '-').
std::string FileSafe(const std::string& id) {
  std::string out;
  for (char c : id.substr(0, 80)) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-') ? c : '_';
  return out.empty() ? "execution" : out;
}

}  // namespace

RecordingWriter::RecordingWriter(const RecordingStore& store, const RecordingHeader& header) : store_(store) {
  std::error_code error;
  fs::create_directories(store_.dir, error);
  if (error) throw std::runtime_error("cannot create the recordings directory '" + store_.dir.string() + "': " + error.message());
  part_ = store_.dir / (UtcStamp(header.t_ns) + "-" + FileSafe(header.execution_id) + kPart);
  file_.open(part_, std::ios::binary | std::ios::trunc);
  if (!file_) throw std::runtime_error("cannot write the recording '" + part_.string() + "'");
  WriteLine(RecordingLine(header).dump());
}

template <typename Entry>
void RecordingWriter::Write(const Entry& entry) {
  WriteLine(RecordingLine(entry).dump());
}

template void RecordingWriter::Write(const RecordedGoal&);
template void RecordingWriter::Write(const RecordedStatus&);
template void RecordingWriter::Write(const RecordedFeedback&);
template void RecordingWriter::Write(const RecordedStage&);
template void RecordingWriter::Write(const RecordedPose&);

void RecordingWriter::WriteLine(const std::string& line) {
  file_ << line << '\n';
  if (!file_) throw std::runtime_error("cannot write the recording '" + part_.string() + "'");
}

fs::path RecordingWriter::Finish(const RecordingEnd& end) {
  WriteLine(RecordingLine(end).dump());
  file_.close();
  if (!file_) throw std::runtime_error("cannot write the recording '" + part_.string() + "'");
  const std::string name = part_.string();
  fs::path finished = name.substr(0, name.size() - std::string(kPart).size()) + kFinished;
  std::error_code error;
  fs::rename(part_, finished, error);
  if (error) throw std::runtime_error("cannot rename '" + part_.string() + "': " + error.message());
  const std::vector<fs::path> all = ListRecordings(store_.dir);
  const std::size_t keep = static_cast<std::size_t>(std::max(0, store_.keep));
  for (std::size_t i = 0; i + keep < all.size(); ++i) fs::remove(all[i], error);
  return finished;
}

std::vector<fs::path> ListRecordings(const fs::path& dir) {
  std::vector<fs::path> found;
  std::error_code error;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, error)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file(error) && (EndsWith(name, kFinished) || EndsWith(name, kPart))) found.push_back(e.path());
  }
  std::sort(found.begin(), found.end(), [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
  return found;
}

}  // namespace microdex::device
