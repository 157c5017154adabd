#pragma once

#include <ostream>
#include <span>
#include <string>

namespace microdex::server {

/// `microdex-server --health-check ADDR [--ca-file FILE] [--tls-server-name NAME]
/// [--service NAME]`: asks the gRPC health service at ADDR once (Debian ships no
/// grpc_health_probe), for container HEALTHCHECKs and Kubernetes exec probes.
struct HealthCheckArgs {
  std::string address;          ///< "127.0.0.1:50052"
  std::string ca_file;          ///< PEM roots of a TLS server; empty: plaintext
  std::string tls_server_name;  ///< the name its certificate is checked against
  std::string service;          ///< "" : the whole server
};

/// Whether `args` (without the program name) ask for the health check mode.
bool IsHealthCheck(std::span<const std::string> args);

/// Parses `args`, which start with `--health-check ADDR`.
/// @throws std::invalid_argument naming an unknown flag or a missing value.
HealthCheckArgs ParseHealthCheckArgs(std::span<const std::string> args);

/// Asks once (2 s deadline) and prints the status to `out`; 0 when SERVING, else 1.
int RunHealthCheck(const HealthCheckArgs& args, std::ostream& out);

}  // namespace microdex::server
