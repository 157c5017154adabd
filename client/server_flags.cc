#include "client/server_flags.h"

#include <chrono>

#include "client/exit_codes.h"

namespace microdex::cli {

void AddServerFlags(FlagParser& parser, ServerFlags& flags, const std::string& what) {
  parser.AddString("server", &flags.server, "ADDR", what + " on microdex-server at ADDR [in-process]");
  parser.AddString("token-file", &flags.token_file, "FILE", "bearer token for --server [$MICRODEX_TOKEN]");
  parser.AddString("ca-file", &flags.ca_file, "FILE", "CA certificate of a TLS --server");
}

std::unique_ptr<client::RemoteClient> ConnectToServer(const ServerFlags& flags) {
  auto remote = std::make_unique<client::RemoteClient>(client::MakeConnectOptions(
      flags.server.value(), flags.token_file.value_or(""), flags.ca_file.value_or("")));
  if (!remote->WaitUntilServing(std::chrono::seconds(10))) {
    throw ExitError(kExitServerUnreachable, "microdex-server at " + *flags.server +
                                                " is not serving: " + remote->HealthStatus());
  }
  return remote;
}

}  // namespace microdex::cli
