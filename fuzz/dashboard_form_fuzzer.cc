// libFuzzer target: the dashboard's reading of a form (the JSON body of POST
// /api/plan, /api/maps and /api/execute): the body, the uploads it carries and the
// CLI flags it holds, checked as `microdex plan` checks them. Every refusal must be a
// std::invalid_argument, which the dashboard answers with 400 and its message; any
// other exception would be a 500.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "client/dashboard/requests.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path upload_root = [] {
    const auto root = std::filesystem::temp_directory_path() / "microdex-fuzz-uploads";
    std::filesystem::create_directories(root);
    return root;
  }();
  try {
    const nlohmann::json body =
        microdex::dashboard::ParseRequestBody(std::string_view(reinterpret_cast<const char*>(data), size));
    const microdex::dashboard::Form form(body, upload_root);
    microdex::dashboard::PlanCallFromArgs(form.args());
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
