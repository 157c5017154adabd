#pragma once

#include <string>

#include "flags/flag_parser.h"

namespace microdex::cli {

// The CLI's commands name the shared flag parser (flags/flag_parser.h) as their own.
using flags::FlagParser;
using flags::UsageError;

}  // namespace microdex::cli
