#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "client/compare_sides.h"
#include "client/object_setup.h"
#include "microdex/v1/microdex.pb.h"
#include "planner/search/planner.h"

namespace microdex::dashboard {

/// The JSON body of a request, nested at most as deep as any input file may be (a
/// deeper body would overflow the stack in the messages that quote it).
/// @throws std::invalid_argument "the request body is not valid JSON: ..." or "... nests
/// deeper than 64 levels".
nlohmann::json ParseRequestBody(std::string_view body);

/// The largest upload accepted (an object file, an image or a configuration), decoded.
inline constexpr std::size_t kMaxUploadBytes = std::size_t{8} << 20;
/// The largest request body accepted: one upload of kMaxUploadBytes in base64, and a
/// MiB for the flags and small uploads beside it.
inline constexpr std::size_t kMaxRequestBytes = kMaxUploadBytes / 3 * 4 + (std::size_t{1} << 20);

/// A form of the page as the dashboard receives it: the command-line flags of the CLI
/// command it stands for ("args"), where "@object", "@config", "@config2" and
/// "@recording" (alone or as a comma-separated piece of a flag's value) name the files
/// the viewer uploaded ("files": {"object": {"name", "text"}, "config": {"name",
/// "base64"}, ...}: text or, for an image, base64). The uploads are written under a
/// fresh directory, deleted with this value, so that the CLI's own readers check them
/// (and name them in their errors). An image object (.png, .jpg, .jpeg) carries its
/// scale ("um_per_px", the --um-per-px of `microdex contour`, and "dark_object") and
/// "@object" names the object file `microdex contour` makes of it (ImageToObjectFile),
/// so that every page takes images the same way.
class Form {
 public:
  /// @throws std::invalid_argument for a malformed form (not the CLI's flags).
  Form(const nlohmann::json& body, const std::filesystem::path& upload_root);
  Form(const Form&) = delete;
  Form& operator=(const Form&) = delete;

  /// The flags, with the uploads' paths in place of "@object" and "@config".
  const std::vector<std::string>& args() const { return args_; }

 private:
  /// The uploads' directory, deleted with the form, also when its constructor throws
  /// (a member constructed before the throw is destroyed).
  struct UploadDir {
    std::filesystem::path path;
    ~UploadDir();
  };

  UploadDir dir_;
  std::vector<std::string> args_;
};

/// What `microdex plan ARGS --server ...` sends and how it names the object.
struct PlanCall {
  cli::ObjectSetup setup;
  v1::ObjectRef object;
  PlanRequest request;
  /// With --compare A,B: the two sides, each planned instead of `setup.params`.
  std::optional<std::array<cli::CompareSide, 2>> compare;
};

/// The plan of `microdex plan` for the flags it shares with the page (--object,
/// --um-per-unit, --chord-um, --config, --step-um, --rotate, --start,
/// --max-expansions, --compare), checked as the CLI does.
/// @throws std::invalid_argument naming the bad flag, object, key or value.
PlanCall PlanCallFromArgs(const std::vector<std::string>& args);

}  // namespace microdex::dashboard
