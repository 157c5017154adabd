#include "planner/maps/bit_vector.h"

#include <bit>

namespace microdex {

std::uint64_t BitVector::Count() const {
  std::uint64_t count = 0;
  for (std::uint64_t w : words_) count += std::popcount(w);
  return count;
}

}  // namespace microdex
