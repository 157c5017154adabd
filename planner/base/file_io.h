#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace microdex {

/// The largest file that ReadFile reads (objects, configurations, shards, lists, keys):
/// far above any real one, and a bound for `/dev/zero` or a FIFO.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

/// The contents of the file at `path`; `what` names the file in errors ("object file").
/// @throws std::invalid_argument "cannot read <what> '<path>': it does not exist" (or
/// "it is a directory", or the OS error), or "'<path>' is larger than the 64 MiB limit
/// of an input file" past kMaxInputFileBytes.
std::string ReadFile(const std::string& path, std::string_view what);

/// Writes `bytes` to the file at `path`, replacing it.
/// @throws std::runtime_error "cannot write '<path>': <OS error>" when it cannot be
/// created or written in full (a missing directory, a full disk).
void WriteFile(const std::string& path, std::string_view bytes);

}  // namespace microdex
