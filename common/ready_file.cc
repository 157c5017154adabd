#include "common/ready_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace microdex {

void WriteReadyFile(const std::string& path, std::string_view line) {
  const std::string temporary = path + ".tmp";
  const auto failure = [](const std::string& what) {
    return std::runtime_error(what + (errno != 0 ? std::string(": ") + std::strerror(errno) : ""));
  };
  errno = 0;
  {
    std::ofstream file(temporary);
    file << line << "\n";
    file.close();
    if (!file) throw failure("cannot write ready file '" + temporary + "'");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    throw failure("cannot rename ready file '" + temporary + "' to '" + path + "'");
  }
}

}  // namespace microdex
