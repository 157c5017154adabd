// SerializeMaps and DeserializeMaps (declared in full_maps.h). The encoding, all
// integers little-endian:
//   "MDXMAPS"  magic, 7 bytes
//   u32        format version (kFormatVersion)
//   u32        samples
//   f64        step_um (IEEE-754 bits as u64)
//   u32        max_k
//   u32        flags (bit 0: i_equals_m)
//   for k = 1 .. max_k, the bit vectors M[k], D[k], I[k], each as
//     u64 size in bits, then ceil(size / 64) u64 words
//   u64        CRC-64/XZ of every byte before it
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "planner/maps/combinatorics.h"
#include "planner/base/number_text.h"
#include "planner/maps/crc64.h"
#include "planner/maps/full_maps.h"

namespace microdex {
namespace {

constexpr std::string_view kMagic = "MDXMAPS";
constexpr std::uint32_t kFormatVersion = 1;
constexpr std::uint32_t kFlagIEqualsM = 1;
constexpr std::size_t kHeaderBytes = kMagic.size() + 4 + 4 + 8 + 4 + 4;
// Bounds the sizes a header may announce (C(S, 3) of this stays far below 2^64).
constexpr std::uint32_t kMaxSamples = 1u << 21;

std::uint64_t ToLittle(std::uint64_t v) {
  if constexpr (std::endian::native == std::endian::little) return v;
  std::uint64_t r = 0;
  for (int i = 0; i < 8; ++i) r |= ((v >> (8 * i)) & 0xFF) << (8 * (7 - i));
  return r;
}

void PutU64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

void PutU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

void PutBits(std::string& out, const BitVector& bits) {
  PutU64(out, bits.size());
  const std::size_t at = out.size();
  out.resize(at + bits.words().size() * 8);
  char* p = out.data() + at;
  for (std::uint64_t w : bits.words()) {
    const std::uint64_t little = ToLittle(w);
    std::memcpy(p, &little, 8);
    p += 8;
  }
}

// Reads the fields of an encoding whose length has been checked.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}

  std::uint64_t U64() {
    std::uint64_t v = 0;
    std::memcpy(&v, bytes_.data() + at_, 8);
    at_ += 8;
    return ToLittle(v);
  }
  std::uint32_t U32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= std::uint32_t{static_cast<unsigned char>(bytes_[at_ + i])} << (8 * i);
    at_ += 4;
    return v;
  }
  void Skip(std::size_t n) { at_ += n; }

  // A bit vector that must hold `expected` bits: the map `map` (M, D or I) of `k`.
  BitVector Bits(std::uint64_t expected, char map, int k) {
    const std::string name = std::string(1, map) + "_" + std::to_string(k);
    const std::uint64_t size = U64();
    if (size != expected) {
      throw std::runtime_error("maps encoding: " + name + " has " + std::to_string(size) +
                               " bits, expected " + std::to_string(expected));
    }
    BitVector bits(size);
    for (std::uint64_t& w : bits.words()) w = U64();
    if (size % 64 != 0 && (bits.words().back() >> (size % 64)) != 0) {
      throw std::runtime_error("maps encoding: " + name + " has bits set past its size");
    }
    return bits;
  }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
};

struct Layout {
  std::uint64_t M = 0, D = 0, I = 0;  // bits of each vector
};

Layout LayoutOf(int samples, int k, bool i_equals_m) {
  const std::uint64_t sets = Binomial(samples, k);
  return {sets, k >= 2 ? k * sets : 0, i_equals_m ? 0 : sets};
}

std::uint64_t EncodedBytes(int samples, int max_k, bool i_equals_m) {
  std::uint64_t total = kHeaderBytes + 8;
  for (int k = 1; k <= max_k; ++k) {
    const Layout layout = LayoutOf(samples, k, i_equals_m);
    for (std::uint64_t bits : {layout.M, layout.D, layout.I}) total += 8 + (bits + 63) / 64 * 8;
  }
  return total;
}

}  // namespace

std::string SerializeMaps(const FullMaps& maps) {
  std::string out;
  out.reserve(EncodedBytes(maps.samples, maps.max_k, maps.i_equals_m));
  out.append(kMagic);
  PutU32(out, kFormatVersion);
  PutU32(out, static_cast<std::uint32_t>(maps.samples));
  PutU64(out, std::bit_cast<std::uint64_t>(maps.step_um));
  PutU32(out, static_cast<std::uint32_t>(maps.max_k));
  PutU32(out, maps.i_equals_m ? kFlagIEqualsM : 0);
  for (int k = 1; k <= maps.max_k; ++k) {
    PutBits(out, maps.M[k]);
    PutBits(out, maps.D[k]);
    PutBits(out, maps.I[k]);
  }
  PutU64(out, internal::Crc64(out));
  return out;
}

FullMaps DeserializeMaps(std::string_view bytes) {
  const std::string_view magic = bytes.substr(0, kMagic.size());
  if (magic != kMagic.substr(0, magic.size())) {
    throw std::runtime_error("maps encoding: wrong magic (not a microdex maps encoding)");
  }
  if (bytes.size() < kHeaderBytes + 8) {
    throw std::runtime_error("maps encoding: truncated, " + std::to_string(bytes.size()) +
                             " bytes is shorter than the header");
  }
  Reader reader(bytes);
  reader.Skip(kMagic.size());
  const std::uint32_t version = reader.U32();
  if (version != kFormatVersion) {
    throw std::runtime_error("maps encoding: format version " + std::to_string(version) +
                             " is not supported (this build reads version " +
                             std::to_string(kFormatVersion) + ")");
  }
  FullMaps maps;
  const std::uint32_t samples = reader.U32();
  maps.step_um = std::bit_cast<double>(reader.U64());
  const std::uint32_t max_k = reader.U32();
  const std::uint32_t flags = reader.U32();
  if (samples < 3 || samples > kMaxSamples || max_k < 1 || max_k > kMaxFullK ||
      (flags & ~kFlagIEqualsM) != 0 || !(maps.step_um > 0) || !std::isfinite(maps.step_um)) {
    throw std::runtime_error("maps encoding: bad header (samples " + std::to_string(samples) +
                             ", max_k " + std::to_string(max_k) + ", flags " +
                             std::to_string(flags) + ", step_um " + NumberText(maps.step_um) +
                             ")");
  }
  maps.samples = static_cast<int>(samples);
  maps.max_k = static_cast<int>(max_k);
  maps.i_equals_m = (flags & kFlagIEqualsM) != 0;
  const std::uint64_t expected = EncodedBytes(maps.samples, maps.max_k, maps.i_equals_m);
  if (bytes.size() != expected) {
    throw std::runtime_error(std::string("maps encoding: ") +
                             (bytes.size() < expected ? "truncated" : "trailing bytes") + ", " +
                             std::to_string(bytes.size()) + " bytes where the header needs " +
                             std::to_string(expected));
  }
  const std::string_view body = bytes.substr(0, bytes.size() - 8);
  Reader tail(bytes.substr(body.size()));
  const std::uint64_t stored = tail.U64();
  const std::uint64_t computed = internal::Crc64(body);
  if (stored != computed) {
    throw std::runtime_error("maps encoding: checksum mismatch (the data is corrupt)");
  }
  for (int k = 1; k <= maps.max_k; ++k) {
    const Layout layout = LayoutOf(maps.samples, k, maps.i_equals_m);
    maps.M[k] = reader.Bits(layout.M, 'M', k);
    maps.D[k] = reader.Bits(layout.D, 'D', k);
    maps.I[k] = reader.Bits(layout.I, 'I', k);
  }
  return maps;
}

}  // namespace microdex
