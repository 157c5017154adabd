#pragma once

#include <string>

#include <grpcpp/support/status.h>

namespace microdex {

/// The gRPC spelling of a status code: "OK", "INVALID_ARGUMENT", "UNAUTHENTICATED", ...
std::string StatusCodeName(grpc::StatusCode code);

}  // namespace microdex
