#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "client/object_setup.h"
#include "microdex/v1/microdex.pb.h"
#include "planner/search/planner.h"

namespace microdex::dashboard {

/// The JSON body of a request, nested at most as deep as any input file may be (a
/// deeper body would overflow the stack in the messages that quote it).
/// @throws std::invalid_argument "the request body is not valid JSON: ..." or "... nests
/// deeper than 64 levels".
nlohmann::json ParseRequestBody(std::string_view body);

/// A form of the page as the dashboard receives it: the command-line flags of the CLI
/// command it stands for ("args"), where "@object" and "@config" name the files the
/// viewer uploaded ("files": {"object": {"name", "text"}, "config": {...}}). The
/// uploads are written under a fresh directory, deleted with this value, so that the
/// CLI's own readers check them (and name them in their errors).
class Form {
 public:
  /// @throws std::invalid_argument for a malformed form (not the CLI's flags).
  Form(const nlohmann::json& body, const std::filesystem::path& upload_root);
  ~Form();
  Form(const Form&) = delete;
  Form& operator=(const Form&) = delete;

  /// The flags, with the uploads' paths in place of "@object" and "@config".
  const std::vector<std::string>& args() const { return args_; }

 private:
  std::filesystem::path dir_;
  std::vector<std::string> args_;
};

/// What `microdex plan ARGS --server ...` sends and how it names the object.
struct PlanCall {
  cli::ObjectSetup setup;
  v1::ObjectRef object;
  PlanRequest request;
};

/// The plan of `microdex plan` for the flags it shares with the page (--object,
/// --config, --step-um, --rotate, --start, --max-expansions), checked as the CLI does.
/// @throws std::invalid_argument naming the bad flag, object, key or value.
PlanCall PlanCallFromArgs(const std::vector<std::string>& args);

}  // namespace microdex::dashboard
