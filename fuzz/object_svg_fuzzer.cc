// libFuzzer target: the SVG outline reader (--object FILE.svg), whole and with a
// selector (#body) and a unit override, then the checks every object goes through.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/object_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  microdex::fuzz::FuzzDrawing(std::string_view(reinterpret_cast<const char*>(data), size),
                              microdex::internal::ReadSvgOutline, "body");
  return 0;
}
