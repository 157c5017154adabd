#pragma once

#include "identity/sha256.h"

namespace microdex::server {

/// The server's name for the shared digest (identity/sha256.h).
using microdex::Sha256Hex;

}  // namespace microdex::server
