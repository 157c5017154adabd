#pragma once

#include <string>
#include <string_view>

namespace microdex {

/// The SHA-256 digest of `bytes` as 64 lowercase hex digits (OpenSSL).
std::string Sha256Hex(std::string_view bytes);

}  // namespace microdex
