#include "device/core/atomic_file.h"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace microdex::device {

void WriteFileAtomically(const std::filesystem::path& path, std::string_view text) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary);
    file << text;
    if (!file) throw std::runtime_error("cannot write '" + temporary.string() + "'");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw std::runtime_error("cannot rename '" + temporary.string() + "' to '" + path.string() + "': " + error.message());
}

}  // namespace microdex::device
