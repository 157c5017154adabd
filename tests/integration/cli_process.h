#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace microdex::testing {

/// What a finished `microdex` (or other program's) run printed.
struct CliRun {
  int exit_code = -1;  ///< -1 when it did not exit normally
  std::string out;     ///< stdout
  std::string err;     ///< stderr
};

/// Runs the real `microdex` binary with `args` in the working directory `cwd` to its
/// end (killed after 300 s).
CliRun RunCli(const std::filesystem::path& cwd, const std::vector<std::string>& args);

/// Runs the program `binary` (a path) with `args` in `cwd` as RunCli runs `microdex`.
CliRun RunProgram(const std::filesystem::path& cwd, const std::string& binary,
                  const std::vector<std::string>& args);

/// The regular files under `dir` by path relative to it, with their bytes.
std::map<std::string, std::string> ReadTree(const std::filesystem::path& dir);

/// `text` with every line that contains one of `timing_markers` replaced by
/// "<timing>", so that two runs compare byte for byte but for their timing lines.
std::string MaskTimingLines(const std::string& text, const std::vector<std::string>& timing_markers);

}  // namespace microdex::testing
