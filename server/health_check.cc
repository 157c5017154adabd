#include "server/health_check.h"

#include <vector>

#include "client/lib/remote_client.h"
#include "flags/flag_parser.h"

namespace microdex::server {

bool IsHealthCheck(std::span<const std::string> args) {
  return !args.empty() && args[0] == "--health-check";
}

HealthCheckArgs ParseHealthCheckArgs(std::span<const std::string> args) {
  HealthCheckArgs parsed;
  // The help texts are those of ServerUsage's synopsis line; this parser prints none.
  flags::FlagParser parser;
  parser.AddString("health-check", &parsed.address, "ADDR", "the health service to ask");
  parser.AddString("ca-file", &parsed.ca_file, "FILE", "PEM roots of a TLS server");
  parser.AddString("tls-server-name", &parsed.tls_server_name, "NAME", "the name its certificate is checked against");
  parser.AddString("service", &parsed.service, "NAME", "the service asked for (default: the whole server)");
  const std::vector<std::string> positional = parser.Parse(args);
  if (!positional.empty()) throw flags::UsageError("unexpected argument '" + positional[0] + "' of --health-check");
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
