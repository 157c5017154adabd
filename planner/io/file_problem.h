#pragma once

#include <string>

namespace microdex {

/// Why the file at `path` cannot be read, for error messages: "does not exist", "is a
/// directory", or "cannot be opened (permissions?)".
std::string FileProblem(const std::string& path);

/// The message for a file that cannot be read: "cannot read <what> '<path>': it does
/// not exist" (or the other reasons of FileProblem).
std::string UnreadableFileMessage(const std::string& what, const std::string& path);

}  // namespace microdex
