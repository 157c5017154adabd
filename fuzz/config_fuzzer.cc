// libFuzzer target: the configuration reader (--config FILE, the server's parameters)
// over the defaults of a free object and of a built-in one, and the echo of what it
// read (ParamsToJson), which must read back to the same parameters.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "planner/io/builtin_objects.h"
#include "planner/io/config_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const microdex::ModelParams& base :
       {microdex::ModelParams{}, microdex::BuiltinScenarioParams("polygon")}) {
    try {
      const microdex::ModelParams params = microdex::ApplyConfigJson(text, base);
      const auto echo = microdex::ParamsToJson(params);
      if (microdex::ParamsToJson(microdex::ApplyConfigJson(echo.dump(), base)) != echo) {
        __builtin_trap();
      }
    } catch (const std::invalid_argument&) {
    }
  }
  return 0;
}
