#include "client/dashboard/requests.h"

#include <optional>
#include <random>
#include <stdexcept>

#include "client/cli_options.h"
#include "client/lib/remote_client.h"
#include "planner/base/file_io.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/json_values.h"
#include "planner/search/start_spec.h"

namespace microdex::dashboard {
namespace {

namespace fs = std::filesystem;

// The largest upload accepted (an object file or a configuration).
constexpr std::size_t kMaxUploadBytes = 8u << 20;

// `name` without directories or characters a path would treat specially.
std::string SafeFileName(const std::string& name) {
  std::string out;
  for (const char c : fs::path(name).filename().string()) {
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  }
  if (out.empty() || out[0] == '.') out = "upload" + out;
  return out;
}

}  // namespace

nlohmann::json ParseRequestBody(std::string_view body) {
  return internal::ParseJson(body, "the request body");
}

Form::Form(const nlohmann::json& body, const fs::path& upload_root) {
  if (!body.is_object() || !body.contains("args") || !body.at("args").is_array()) {
    throw std::invalid_argument("the form must be a JSON object with an \"args\" list");
  }
  std::random_device random;
  dir_ = upload_root / ("form-" + std::to_string(random()) + std::to_string(random()));
  fs::create_directories(dir_);
  std::map<std::string, std::string> paths;
  if (body.contains("files")) {
    for (const auto& [slot, file] : body.at("files").items()) {
      if (slot != "object" && slot != "config") {
        throw std::invalid_argument("unknown upload '" + slot + "' (object or config)");
      }
      if (!file.is_object() || !file.contains("name") || !file.contains("text") ||
          !file.at("name").is_string() || !file.at("text").is_string()) {
        throw std::invalid_argument("the upload '" + slot + "' needs a name and a text");
      }
      const std::string& text = file.at("text").get_ref<const std::string&>();
      if (text.size() > kMaxUploadBytes) {
        throw std::invalid_argument("the upload '" + file.at("name").get<std::string>() + "' has " +
                                    std::to_string(text.size()) + " bytes, more than " +
                                    std::to_string(kMaxUploadBytes));
      }
      const fs::path path = dir_ / slot / SafeFileName(file.at("name").get<std::string>());
      fs::create_directories(path.parent_path());
      WriteFile(path.string(), text);
      paths["@" + slot] = path.string();
    }
  }
  for (const nlohmann::json& arg : body.at("args")) {
    if (!arg.is_string()) throw std::invalid_argument("every entry of \"args\" must be a string");
    const std::string text = arg.get<std::string>();
    const auto it = paths.find(text);
    if (text.starts_with("@") && it == paths.end() && (text == "@object" || text == "@config")) {
      throw std::invalid_argument(text.substr(1) + " file not uploaded");
    }
    args_.push_back(it != paths.end() ? it->second : text);
  }
}

Form::~Form() {
  std::error_code error;
  fs::remove_all(dir_, error);
}

PlanCall PlanCallFromArgs(const std::vector<std::string>& args) {
  std::string object = "builtin:arbitrary", start = "best";
  std::optional<std::string> config;
  std::optional<double> step_um, rotate_deg;
  std::optional<std::uint64_t> max_expansions;
  cli::FlagParser parser;
  parser.AddString("object", &object, "SPEC", "");
  parser.AddString("config", &config, "FILE", "");
  parser.AddDouble("step-um", &step_um, "X", "");
  parser.AddDouble("rotate", &rotate_deg, "DEG", "");
  parser.AddString("start", &start, "SPEC", "");
  parser.AddInt("max-expansions", &max_expansions, "N", "", flags::Positive());
  const std::vector<std::string> positional = parser.Parse(args);
  if (!positional.empty()) throw cli::UsageError("unexpected argument '" + positional[0] + "'");
  PlanCall call{cli::LoadObjectSetup(object, config, step_um), client::ObjectRefFor(object), {}};
  const bool builtin = object.starts_with(kBuiltinPrefix);
  call.request.rotate_deg = rotate_deg.value_or(
      builtin ? BuiltinDefaultRotationDeg(object.substr(kBuiltinPrefix.size())) : 90.0);
  call.request.start = ParseStartSpec(start);
  if (max_expansions) call.request.max_expansions = *max_expansions;
  return call;
}

}  // namespace microdex::dashboard
