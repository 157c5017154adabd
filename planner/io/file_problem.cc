#include "planner/io/file_problem.h"

#include <filesystem>

namespace microdex {

std::string FileProblem(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (status.type() == std::filesystem::file_type::not_found) return "does not exist";
  if (status.type() == std::filesystem::file_type::directory) return "is a directory";
  return "cannot be opened (permissions?)";
}

std::string UnreadableFileMessage(const std::string& what, const std::string& path) {
  return "cannot read " + what + " '" + path + "': it " + FileProblem(path);
}

}  // namespace microdex
