// libFuzzer target: `microdex experiment merge SHARD.json...`. The input holds the
// shard files one after the other, separated by lines "--- shard ---"; each is read as
// the CLI reads it, then they are merged and the result written as JSON.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "planner/experiment/experiment_report.h"
#include "planner/io/json_values.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::string_view kSeparator = "\n--- shard ---\n";
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  try {
    std::vector<microdex::ExperimentReport> shards;
    while (true) {
      const std::size_t at = rest.find(kSeparator);
      const std::string_view file = rest.substr(0, at);
      const std::string what = "'shard" + std::to_string(shards.size()) + ".json'";
      shards.push_back(microdex::ParseExperimentReport(microdex::internal::ParseJson(file, what), what));
      if (at == std::string_view::npos) break;
      rest.remove_prefix(at + kSeparator.size());
    }
    const microdex::ExperimentReport merged = microdex::MergeExperimentReports(shards);
    microdex::ExperimentReportToJson(merged).dump(2);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
