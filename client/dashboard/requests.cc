#include "client/dashboard/requests.h"

#include <algorithm>
#include <array>
#include <optional>
#include <random>
#include <stdexcept>

#include <google/protobuf/stubs/strutil.h>

#include "client/cli_options.h"
#include "client/dashboard/image_upload.h"
#include "client/lib/remote_client.h"
#include "planner/base/file_io.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/json_values.h"
#include "planner/search/start_spec.h"

namespace microdex::dashboard {
namespace {

namespace fs = std::filesystem;

// The slots of a form's uploads: the object file, up to two configurations (the second
// for a side of --compare) and an execution's recording.
constexpr std::array<std::string_view, 4> kUploadSlots = {"object", "config", "config2",
                                                          "recording"};

// `name` without directories or characters a path would treat specially.
std::string SafeFileName(const std::string& name) {
  std::string out;
  for (const char c : fs::path(name).filename().string()) {
    out +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  }
  if (out.empty() || out[0] == '.') out = "upload" + out;
  return out;
}

}  // namespace

nlohmann::json ParseRequestBody(std::string_view body) {
  return internal::ParseJson(body, "the request body");
}

namespace {

// The bytes of the upload `file` ({"name", "text"} or {"name", "base64"}) in slot `slot`.
std::string UploadBytes(const std::string& slot, const nlohmann::json& file) {
  const bool text = file.is_object() && file.contains("text") && file.at("text").is_string();
  const bool base64 = file.is_object() && file.contains("base64") && file.at("base64").is_string();
  if (!file.is_object() || !file.contains("name") || !file.at("name").is_string() ||
      text == base64) {
    throw std::invalid_argument("the upload '" + slot +
                                "' needs a name and either a text or a base64");
  }
  const std::string& name = file.at("name").get_ref<const std::string&>();
  std::string bytes;
  if (text) {
    bytes = file.at("text").get<std::string>();
  } else if (!google::protobuf::Base64Unescape(file.at("base64").get_ref<const std::string&>(),
                                               &bytes)) {
    throw std::invalid_argument("the upload '" + name + "' is not valid base64");
  }
  if (bytes.size() > kMaxUploadBytes) {
    throw std::invalid_argument("the upload '" + name + "' has " + std::to_string(bytes.size()) +
                                " bytes, more than " + std::to_string(kMaxUploadBytes));
  }
  return bytes;
}

// The object file that the object upload `file`, written at `path`, stands for: an
// image's outline as `microdex contour` finds it at the image's scale, else the file.
std::string ObjectFileOf(const nlohmann::json& file, const fs::path& path) {
  const bool image = IsImageUpload(path.string());
  const bool scaled = file.contains("um_per_px") || file.contains("dark_object");
  if (!image) {
    if (scaled)
      throw cli::UsageError("--um-per-px and --dark-object are for an image object (.png, .jpg)");
    return path.string();
  }
  const nlohmann::json& scale = file.value("um_per_px", nlohmann::json());
  if (!scale.is_string() || scale.get_ref<const std::string&>().empty()) {
    throw cli::UsageError("an image object needs --um-per-px (the image scale)");
  }
  const nlohmann::json& dark = file.value("dark_object", nlohmann::json(false));
  if (!dark.is_boolean())
    throw std::invalid_argument("the upload's \"dark_object\" must be true or false");
  return ImageToObjectFile(path.string(),
                           flags::ParseNumberFlag("um-per-px", scale.get<std::string>()),
                           dark.get<bool>());
}

}  // namespace

Form::Form(const nlohmann::json& body, const fs::path& upload_root) {
  if (!body.is_object() || !body.contains("args") || !body.at("args").is_array()) {
    throw std::invalid_argument("the form must be a JSON object with an \"args\" list");
  }
  std::random_device random;
  dir_.path = upload_root / ("form-" + std::to_string(random()) + std::to_string(random()));
  fs::create_directories(dir_.path);
  std::map<std::string, std::string> paths;
  if (body.contains("files")) {
    if (!body.at("files").is_object())
      throw std::invalid_argument("\"files\" must be a JSON object");
    for (const auto& [slot, file] : body.at("files").items()) {
      if (std::find(kUploadSlots.begin(), kUploadSlots.end(), slot) == kUploadSlots.end()) {
        throw std::invalid_argument("unknown upload '" + slot +
                                    "' (object, config, config2 or recording)");
      }
      const std::string bytes = UploadBytes(slot, file);
      const fs::path path = dir_.path / slot / SafeFileName(file.at("name").get<std::string>());
      fs::create_directories(path.parent_path());
      WriteFile(path.string(), bytes);
      paths["@" + slot] = slot == "object" ? ObjectFileOf(file, path) : path.string();
    }
  }
  for (const nlohmann::json& arg : body.at("args")) {
    if (!arg.is_string()) throw std::invalid_argument("every entry of \"args\" must be a string");
    // Each comma-separated piece may name an upload (`--compare sticky,@config2`).
    const std::string& text = arg.get_ref<const std::string&>();
    std::string resolved;
    for (std::size_t begin = 0;;) {
      const std::size_t end = std::min(text.find(',', begin), text.size());
      const std::string piece = text.substr(begin, end - begin);
      if (const auto it = paths.find(piece); it != paths.end()) {
        resolved += it->second;
      } else if (piece.starts_with("@") && std::find(kUploadSlots.begin(), kUploadSlots.end(),
                                                     piece.substr(1)) != kUploadSlots.end()) {
        throw std::invalid_argument(piece.substr(1) + " file not uploaded");
      } else {
        resolved += piece;
      }
      if (end == text.size()) break;
      resolved += ',';
      begin = end + 1;
    }
    args_.push_back(resolved);
  }
}

Form::UploadDir::~UploadDir() {
  std::error_code error;
  if (!path.empty()) fs::remove_all(path, error);
}

PlanCall PlanCallFromArgs(const std::vector<std::string>& args) {
  std::string object = "builtin:arbitrary", start = "best";
  std::optional<std::string> config, compare;
  std::optional<double> step_um, rotate_deg;
  std::optional<std::uint64_t> max_expansions;
  cli::DrawingFlags drawing;
  cli::FlagParser parser;
  parser.AddString("object", &object, "SPEC", "");
  cli::AddDrawingFlags(parser, drawing);
  parser.AddString("config", &config, "FILE", "");
  parser.AddDouble("step-um", &step_um, "X", "");
  parser.AddDouble("rotate", &rotate_deg, "DEG", "");
  parser.AddString("start", &start, "SPEC", "");
  parser.AddInt("max-expansions", &max_expansions, "N", "", flags::Positive());
  parser.AddString("compare", &compare, "A,B", "");
  const std::vector<std::string> positional = parser.Parse(args);
  if (!positional.empty()) throw cli::UsageError("unexpected argument '" + positional[0] + "'");
  PlanCall call{cli::LoadObjectSetup(object, config, step_um, drawing.Options()),
                client::ObjectRefFor(object, drawing.Options()),
                {},
                std::nullopt};
  const bool builtin = object.starts_with(kBuiltinPrefix);
  call.request.rotate_deg = rotate_deg.value_or(
      builtin ? BuiltinDefaultRotationDeg(object.substr(kBuiltinPrefix.size())) : 90.0);
  call.request.start = ParseStartSpec(start);
  if (max_expansions) call.request.max_expansions = *max_expansions;
  if (compare) call.compare = cli::ParseCompareSides(*compare, object, call.setup.params, step_um);
  return call;
}

}  // namespace microdex::dashboard
