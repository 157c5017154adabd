#include "server/health_check.h"

#include <stdexcept>

#include "client/lib/remote_client.h"

namespace microdex::server {

bool IsHealthCheck(std::span<const std::string> args) {
  return !args.empty() && args[0] == "--health-check";
}

HealthCheckArgs ParseHealthCheckArgs(std::span<const std::string> args) {
  HealthCheckArgs parsed;
  for (size_t i = 0; i < args.size(); i += 2) {
    const std::string& flag = args[i];
    if (i + 1 >= args.size()) throw std::invalid_argument(flag + " needs a value");
    const std::string& value = args[i + 1];
    if (flag == "--health-check") {
      parsed.address = value;
    } else if (flag == "--ca-file") {
      parsed.ca_file = value;
    } else if (flag == "--tls-server-name") {
      parsed.tls_server_name = value;
    } else if (flag == "--service") {
      parsed.service = value;
    } else {
      throw std::invalid_argument("unknown flag '" + flag + "' of --health-check (--ca-file, "
                                  "--tls-server-name, --service)");
    }
  }
  return parsed;
}

int RunHealthCheck(const HealthCheckArgs& args, std::ostream& out) {
  client::ConnectOptions options;
  options.address = args.address;
  options.ca_file = args.ca_file;
  options.tls_server_name = args.tls_server_name;
  const std::string status = client::RemoteClient(options).HealthStatus(args.service);
  out << args.address << (args.service.empty() ? "" : " " + args.service) << ": " << status << "\n";
  return status == "SERVING" ? 0 : 1;
}

}  // namespace microdex::server
