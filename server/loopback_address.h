#pragma once

#include <string_view>

namespace microdex::server {

/// Whether `address` ("host:port") names a loopback host: 127.0.0.0/8, [::1] or
/// localhost. The server and the dashboard refuse other addresses unless the caller
/// is authenticated and the traffic encrypted.
bool IsLoopbackAddress(std::string_view address);

}  // namespace microdex::server
