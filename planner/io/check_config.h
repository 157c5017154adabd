#pragma once

#include <optional>
#include <string>
#include <vector>

namespace microdex {

/// How `--check-config` treats the files that hold secrets (tokens, TLS keys,
/// passwords): checked like every other file, or skipped because a deployment mounts
/// them only where the process runs (`--check-config=secrets-later`).
enum class SecretFiles { kMustExist, kMountedLater };

/// Removes `--check-config` or `--check-config=secrets-later` from `args` (the
/// arguments without the program name); what it asks for, or nothing when absent.
/// The mode parses the flags and the configuration, checks the files they name, starts
/// nothing and exits 0 (or non-zero with the reason).
/// @throws std::invalid_argument naming any other value of `--check-config`.
std::optional<SecretFiles> TakeCheckConfigFlag(std::vector<std::string>& args);

/// A file that a configuration names.
struct NamedFile {
  std::string what;     ///< "TLS key", "tokens file", ...
  std::string path;     ///< empty: not configured, nothing to check
  bool secret = false;  ///< skipped under SecretFiles::kMountedLater
};

/// Checks that every configured file of `files` is a readable regular file (secret ones
/// only under SecretFiles::kMustExist).
/// @throws std::invalid_argument "<what> '<path>' ..." for the first that is not.
void CheckNamedFiles(const std::vector<NamedFile>& files, SecretFiles secrets);

/// Checks that the directory that will hold `path` (a file the process writes, such as
/// a ready file) exists; nothing when `path` is empty.
/// @throws std::invalid_argument naming `what` and the directory.
void CheckParentDirectory(const std::string& what, const std::string& path);

}  // namespace microdex
