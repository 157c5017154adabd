#pragma once

#include <memory>
#include <optional>
#include <string>

#include "client/cli_options.h"
#include "client/lib/remote_client.h"

namespace microdex::cli {

/// The flags that send a command to microdex-server instead of running it in-process.
struct ServerFlags {
  std::optional<std::string> server;      ///< ADDR; none: in-process
  std::optional<std::string> token_file;  ///< bearer token [$MICRODEX_TOKEN]
  std::optional<std::string> ca_file;     ///< CA certificate of a TLS server
};

/// Adds `--server ADDR`, `--token-file FILE` and `--ca-file FILE`; `what` says what the
/// server does ("plan", "compute the maps", ...).
void AddServerFlags(FlagParser& parser, ServerFlags& flags, const std::string& what);

/// A client of the server that `flags` name, once its health service answers SERVING.
/// @throws ExitError(kExitServerUnreachable) naming the address and the health status
/// when it does not within 10 s; std::invalid_argument for an unreadable token or CA
/// file.
std::unique_ptr<client::RemoteClient> ConnectToServer(const ServerFlags& flags);

}  // namespace microdex::cli
