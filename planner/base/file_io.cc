#include "planner/base/file_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace microdex {
namespace {

// Why a file cannot be read, from the OS error of the open or read that failed.
std::string ReadProblem(int error) {
  if (error == ENOENT || error == ENOTDIR) return "it does not exist";
  if (error == EISDIR) return "it is a directory";  // opens, but reading fails
  return std::strerror(error);
}

}  // namespace

std::string ReadFile(const std::string& path, std::string_view what) {
  const auto fail = [&](int error) {
    return std::invalid_argument("cannot read " + std::string(what) + " '" + path +
                                 "': " + ReadProblem(error));
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw fail(errno);
  // Read in chunks up to the bound: the file may be a device or a pipe without a size.
  std::string text;
  char chunk[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw fail(error);
    }
    if (n == 0) break;
    text.append(chunk, static_cast<std::size_t>(n));
    if (text.size() > kMaxInputFileBytes) {
      ::close(fd);
      throw std::invalid_argument("'" + path + "' is larger than the " +
                                  std::to_string(kMaxInputFileBytes >> 20) +
                                  " MiB limit of an input file");
    }
  }
  ::close(fd);
  return text;
}

void WriteFile(const std::string& path, std::string_view bytes) {
  errno = 0;
  std::ofstream file(path, std::ios::binary);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.close();
  if (!file) {
    throw std::runtime_error("cannot write '" + path + "'" +
                             (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string()));
  }
}

}  // namespace microdex
