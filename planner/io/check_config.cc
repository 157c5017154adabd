#include "planner/io/check_config.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace microdex {

std::optional<SecretFiles> TakeCheckConfigFlag(std::vector<std::string>& args) {
  std::optional<SecretFiles> mode;
  const auto is_flag = [&mode](const std::string& arg) {
    if (arg == "--check-config") {
      mode = SecretFiles::kMustExist;
    } else if (arg == "--check-config=secrets-later") {
      mode = SecretFiles::kMountedLater;
    } else if (arg.rfind("--check-config=", 0) == 0) {
      throw std::invalid_argument("--check-config takes no value or 'secrets-later', got '" +
                                  arg.substr(arg.find('=') + 1) + "'");
    } else {
      return false;
    }
    return true;
  };
  args.erase(std::remove_if(args.begin(), args.end(), is_flag), args.end());
  return mode;
}

void CheckNamedFiles(const std::vector<NamedFile>& files, SecretFiles secrets) {
  namespace fs = std::filesystem;
  for (const NamedFile& file : files) {
    if (file.path.empty() || (file.secret && secrets == SecretFiles::kMountedLater)) continue;
    std::error_code error;
    if (!fs::exists(file.path, error)) {
      throw std::invalid_argument(file.what + " '" + file.path + "' does not exist");
    }
    if (!fs::is_regular_file(file.path, error)) {
      throw std::invalid_argument(file.what + " '" + file.path + "' is not a regular file");
    }
    if (!std::ifstream(file.path)) {
      throw std::invalid_argument(file.what + " '" + file.path + "' cannot be read");
    }
  }
}

void CheckParentDirectory(const std::string& what, const std::string& path) {
  if (path.empty()) return;
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  std::error_code error;
  if (!std::filesystem::is_directory(parent, error)) {
    throw std::invalid_argument("the directory of " + what + " '" + path + "' ('" +
                                parent.string() + "') does not exist");
  }
}

}  // namespace microdex
