#pragma once

#include <cstdint>
#include <string_view>

namespace microdex::internal {

/// CRC-64/XZ (ECMA-182 polynomial, reflected, initial and final value all ones) of
/// `bytes`, continuing from `crc` (the CRC of the bytes before; 0 to start). The
/// checksum of the map encoding (`SerializeMaps`).
std::uint64_t Crc64(std::string_view bytes, std::uint64_t crc = 0);

}  // namespace microdex::internal
