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

// The slots of a form's uploads: the object file and up to two configurations (the
// second for a side of --compare).
constexpr std::array<std::string_view, 3> kUploadSlots = {"object", "config", "config2"};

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

namespace {

// The bytes of the upload `file` ({"name", "text"} or {"name", "base64"}) in slot `slot`.
std::string UploadBytes(const std::string& slot, const nlohmann::json& file) {
  const bool text = file.is_object() && file.contains("text") && file.at("text").is_string();
  const bool base64 = file.is_object() && file.contains("base64") && file.at("base64").is_string();
  if (!file.is_object() || !file.contains("name") || !file.at("name").is_string() || text == base64) {
    throw std::invalid_argument("the upload '" + slot + "' needs a name and either a text or a base64");
  }
  const std::string& name = file.at("name").get_ref<const std::string&>();
  std::string bytes;
  if (text) {
    bytes = file.at("text").get<std::string>();
  } else if (!google::protobuf::Base64Unescape(file.at("base64").get_ref<const std::string&>(), &bytes)) {
    throw std::invalid_argument("the upload '" + name + "' is not valid base64");
  }
  if (bytes.size() > kMaxUploadBytes) {
    throw std::invalid_argument("the upload '" + name + "' has " + std::to_string(bytes.size()) +
                                " bytes, more than " + std::to_string(kMaxUploadBytes));
  }
  return bytes;
}

}  // namespace

Form::Form(const nlohmann::json& body, const fs::path& upload_root) {
  if (!body.is_object() || !body.contains("args") || !body.at("args").is_array()) {
    throw std::invalid_argument("the form must be a JSON object with an \"args\" list");
  }
  std::random_device random;
  dir_ = upload_root / ("form-" + std::to_string(random()) + std::to_string(random()));
  fs::create_directories(dir_);
  std::map<std::string, std::string> paths;
  if (body.contains("files")) {
    if (!body.at("files").is_object()) throw std::invalid_argument("\"files\" must be a JSON object");
    for (const auto& [slot, file] : body.at("files").items()) {
      if (std::find(kUploadSlots.begin(), kUploadSlots.end(), slot) == kUploadSlots.end()) {
        throw std::invalid_argument("unknown upload '" + slot + "' (object, config or config2)");
      }
      const std::string bytes = UploadBytes(slot, file);
      const fs::path path = dir_ / slot / SafeFileName(file.at("name").get<std::string>());
      fs::create_directories(path.parent_path());
      WriteFile(path.string(), bytes);
      paths["@" + slot] = path.string();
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
      } else if (piece.starts_with("@") &&
                 std::find(kUploadSlots.begin(), kUploadSlots.end(), piece.substr(1)) != kUploadSlots.end()) {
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

Form::~Form() {
  std::error_code error;
  fs::remove_all(dir_, error);
}

PlanCall PlanCallFromArgs(const std::vector<std::string>& args) {
  std::string object = "builtin:arbitrary", start = "best";
  std::optional<std::string> config, compare;
  std::optional<double> step_um, rotate_deg, um_per_px;
  std::optional<std::uint64_t> max_expansions;
  cli::DrawingFlags drawing;
  bool dark_object = false;
  cli::FlagParser parser;
  parser.AddString("object", &object, "SPEC", "");
  cli::AddDrawingFlags(parser, drawing);
  parser.AddDouble("um-per-px", &um_per_px, "X", "");
  parser.AddBool("dark-object", &dark_object, "");
  parser.AddString("config", &config, "FILE", "");
  parser.AddDouble("step-um", &step_um, "X", "");
  parser.AddDouble("rotate", &rotate_deg, "DEG", "");
  parser.AddString("start", &start, "SPEC", "");
  parser.AddInt("max-expansions", &max_expansions, "N", "", flags::Positive());
  parser.AddString("compare", &compare, "A,B", "");
  const std::vector<std::string> positional = parser.Parse(args);
  if (!positional.empty()) throw cli::UsageError("unexpected argument '" + positional[0] + "'");
  if (IsImageUpload(object)) {
    if (!um_per_px) throw cli::UsageError("an image object needs --um-per-px (the image scale)");
    object = ImageToObjectFile(object, *um_per_px, dark_object);
  } else if (um_per_px || dark_object) {
    throw cli::UsageError("--um-per-px and --dark-object are for an image object (.png, .jpg)");
  }
  PlanCall call{cli::LoadObjectSetup(object, config, step_um, drawing.Options()),
                client::ObjectRefFor(object, drawing.Options()), {}, std::nullopt};
  const bool builtin = object.starts_with(kBuiltinPrefix);
  call.request.rotate_deg = rotate_deg.value_or(
      builtin ? BuiltinDefaultRotationDeg(object.substr(kBuiltinPrefix.size())) : 90.0);
  call.request.start = ParseStartSpec(start);
  if (max_expansions) call.request.max_expansions = *max_expansions;
  if (compare) call.compare = cli::ParseCompareSides(*compare, object, call.setup.params, step_um);
  return call;
}

}  // namespace microdex::dashboard
