#pragma once

// The exit statuses of `microdex`, one table for every command (docs/exit-codes.md
// shows the same table; `microdex --help` prints it).

#include <stdexcept>
#include <string>
#include <string_view>

#include "planner/search/plan.h"

namespace microdex::cli {

inline constexpr int kExitOk = 0;                 ///< found, or the command succeeded
inline constexpr int kExitFailure = 1;            ///< a failure while working (I/O, internal)
inline constexpr int kExitBadInput = 2;           ///< usage error or invalid object/config/flag
inline constexpr int kExitNoPath = 3;             ///< the search proved that no plan exists
inline constexpr int kExitStopped = 4;            ///< a time or expansion budget ran out, or cancelled
inline constexpr int kExitInvalidStart = 5;       ///< the explicit start grasp is not admissible
inline constexpr int kExitServerUnreachable = 6;  ///< --server not reachable or not serving
inline constexpr int kExitServerError = 7;        ///< the server answered with an error
inline constexpr int kExitDeviceError = 8;        ///< no device behind the server, or execution failed

/// One row of the exit status table: the status, its short name and what it means.
struct ExitCodeInfo {
  int code;
  std::string_view name;
  std::string_view meaning;
};

/// Every exit status of `microdex`, in increasing order.
inline constexpr ExitCodeInfo kExitCodes[] = {
    {kExitOk, "ok", "success; for plan and execute: a plan was found (and executed)"},
    {kExitFailure, "failure", "a failure while working (cannot write a file, internal error)"},
    {kExitBadInput, "bad_input", "usage error, or an invalid object, configuration or flag value"},
    {kExitNoPath, "no_path", "plan: no plan exists (the bounded graph was searched to the end)"},
    {kExitStopped, "stopped", "plan: --time-limit or --max-expansions ran out first, or cancelled"},
    {kExitInvalidStart, "invalid_start", "plan: the explicit --start grasp is not admissible"},
    {kExitServerUnreachable, "server_unreachable", "--server did not answer SERVING within 10 s"},
    {kExitServerError, "server_error", "the server refused or failed the request (a limit, ...)"},
    {kExitDeviceError, "device_error",
     "execute/watch: no device behind the server, no device events, or not completed"},
};

/// The exit status table as `microdex --help` prints it: one "  CODE  NAME  MEANING" line
/// a status.
std::string ExitCodeTable();

/// The last lines of every command's --help: where the exit statuses are listed.
inline constexpr std::string_view kExitStatusHelp =
    "\nexit statuses: 0 success, 2 bad input, ... (see 'microdex --help' or docs/exit-codes.md)\n";

/// The exit status of a plan of status `status`: 0 for found, else no_path, stopped or
/// invalid_start.
int ExitCodeFor(PlanStatus status);

/// An error that ends the command with a specific exit status (besides
/// std::invalid_argument, which is bad input, and other exceptions, which are failures).
class ExitError : public std::runtime_error {
 public:
  ExitError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

}  // namespace microdex::cli
