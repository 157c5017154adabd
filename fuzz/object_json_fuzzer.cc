// libFuzzer target: the JSON object reader (--object FILE.json, RegisterObject's
// stored objects), then the checks every object goes through.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "fuzz/object_check.h"
#include "planner/io/object_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const microdex::ObjectShape shape = microdex::ParseObjectJson(text);
    microdex::fuzz::CheckObject(shape);
    // The JSON that the server stores for a registered object reads back to it.
    if (microdex::ParseObjectJson(microdex::ObjectToJson(shape)).points_um != shape.points_um) {
      __builtin_trap();
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
