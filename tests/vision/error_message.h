#pragma once

// The message of the std::invalid_argument that a call throws, for checking its text.

#include <stdexcept>
#include <string>

namespace microdex::vision::testing {

/// The what() of the std::invalid_argument that `call()` throws, or "no error".
template <class Call>
std::string InvalidArgumentMessage(Call&& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace microdex::vision::testing
