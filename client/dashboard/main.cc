// microdex-dashboard: the lab's live dashboard over one microdex-server. A gRPC client
// of the server (the CLI's --server, --token-file, --ca-file) that serves the page and
// its API over HTTP on loopback by default; studies, plans, maps, the stage and the
// server's state, live through Server-Sent Events. Stops on SIGTERM or SIGINT.
// `--check-config[=secrets-later]` checks the flags and the files they name and starts
// nothing, as the server's and the device's do.
#include <signal.h>
#include <sys/socket.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <httplib.h>

#include "client/cli_options.h"
#include "client/dashboard/http_api.h"
#include "client/dashboard/upstreams.h"
#include "client/server_flags.h"
#include "common/ready_file.h"
#include "common/stop_signals.h"
#include "planner/io/check_config.h"
#include "server/loopback_address.h"
#include "server/token_auth.h"

namespace microdex::dashboard {
namespace {

// Threads serving browsers: every open page holds one per event stream.
constexpr int kHttpThreads = 96;

struct Options {
  cli::ServerFlags server;
  std::string http = "127.0.0.1:8080";
  std::optional<std::string> ready_file;
  std::optional<std::string> tls_cert;
  std::optional<std::string> tls_key;
  std::optional<std::string> tokens_file;
  bool help = false;
};

cli::FlagParser MakeParser(Options& o) {
  cli::FlagParser parser;
  cli::AddServerFlags(parser, o.server, "show the studies, plans, maps and stage of");
  parser.AddString("http", &o.http, "HOST:PORT", "serve the dashboard here (port 0: a free one) [127.0.0.1:8080]");
  parser.AddString("ready-file", &o.ready_file, "FILE", "written once serving: 'http=PORT'");
  parser.AddString("tls-cert", &o.tls_cert, "FILE", "PEM certificate chain (with --tls-key: serve HTTPS)");
  parser.AddString("tls-key", &o.tls_key, "FILE", "PEM private key");
  parser.AddString("tokens-file", &o.tokens_file, "FILE",
                   "viewers' bearer tokens, one a line (default: every viewer who reaches the page)");
  parser.AddBool("help", &o.help, "print this help");
  return parser;
}

void CheckOptions(const Options& o) {
  if (!o.server.server) throw cli::UsageError("--server ADDR is required (see --help)");
  if (o.tls_cert.has_value() != o.tls_key.has_value()) {
    throw cli::UsageError("HTTPS needs both --tls-cert and --tls-key");
  }
  if (!server::IsLoopbackAddress(o.http) && (!o.tls_cert || !o.tokens_file)) {
    throw cli::UsageError("refusing to serve on non-loopback address '" + o.http +
                          "' without both viewers' tokens (--tokens-file) and TLS (--tls-cert, --tls-key)");
  }
}

// The --check-config mode: every file the flags name (all of them secrets but the
// ready file's directory) checked; nothing connected, nothing served.
void CheckConfig(const Options& o, SecretFiles secrets) {
  CheckNamedFiles({{"token file", o.server.token_file.value_or(""), true},
                   {"CA file", o.server.ca_file.value_or(""), true},
                   {"TLS certificate", o.tls_cert.value_or(""), true},
                   {"TLS key", o.tls_key.value_or(""), true},
                   {"viewers' tokens file", o.tokens_file.value_or(""), true}},
                  secrets);
  CheckParentDirectory("the ready file", o.ready_file.value_or(""));
  std::cout << "microdex-dashboard: config OK (serve on " << o.http << " for " << *o.server.server
            << (secrets == SecretFiles::kMountedLater ? "; secret files not checked" : "") << ")" << std::endl;
}

// "HOST:PORT" split; the port checked.
std::pair<std::string, int> SplitAddress(const std::string& address) {
  const size_t colon = address.rfind(':');
  if (colon == std::string::npos) throw cli::UsageError("--http expects HOST:PORT, got '" + address + "'");
  std::string host = address.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[') host = host.substr(1, host.size() - 2);
  const int port = flags::ParseIntegerFlag<int>("http", address.substr(colon + 1));
  if (port < 0 || port > 65535) throw cli::UsageError("--http port must be 0..65535, got " + std::to_string(port));
  return {host, port};
}

int Run(std::vector<std::string> args) {
  const std::optional<SecretFiles> check = TakeCheckConfigFlag(args);
  Options options;
  const cli::FlagParser parser = MakeParser(options);
  const std::vector<std::string> positional = parser.Parse(args);
  if (options.help) {
    std::cout << "usage: microdex-dashboard --server ADDR [flags]\n\nServes the lab's live dashboard "
                 "of one microdex-server: studies (jobs), plans, maps, the stage and the server.\n\n"
                 "flags:\n"
              << parser.Help()
              << "  --check-config[=secrets-later]  check the flags and the files they name\n"
                 "      (secrets-later: not the token, CA, TLS and tokens files), start nothing\n";
    return 0;
  }
  if (!positional.empty()) throw cli::UsageError("unexpected argument '" + positional[0] + "'");
  CheckOptions(options);
  const auto [host, port] = SplitAddress(options.http);
  if (check) {
    CheckConfig(options, *check);
    return 0;
  }
  const server::TokenAuth viewers =
      options.tokens_file ? server::TokenAuth::FromFile(*options.tokens_file) : server::TokenAuth();
  const std::unique_ptr<client::RemoteClient> remote = cli::ConnectToServer(options.server);

  std::unique_ptr<httplib::Server> http =
      options.tls_cert ? std::make_unique<httplib::SSLServer>(options.tls_cert->c_str(), options.tls_key->c_str())
                       : std::make_unique<httplib::Server>();
  if (!http->is_valid()) throw std::runtime_error("cannot set up HTTPS with the given certificate and key");
  http->new_task_queue = [] { return new httplib::ThreadPool(kHttpThreads); };
  Upstreams upstreams(*remote);
  const std::filesystem::path uploads =
      std::filesystem::temp_directory_path() / ("microdex-dashboard-" + std::to_string(::getpid()));
  HttpApi api(*remote, upstreams, viewers, uploads);
  api.Install(*http);

  // httplib 0.11 listens with a backlog of 5: twenty browsers opening a page at once
  // overflow it, and each dropped connection waits a second for its SYN's retry. The
  // listening socket is listened on again with the system's largest backlog.
  socket_t listening = INVALID_SOCKET;
  http->set_socket_options([&listening](socket_t sock) {
    httplib::default_socket_options(sock);
    listening = sock;
  });
  const int bound = port == 0 ? http->bind_to_any_port(host) : (http->bind_to_port(host, port) ? port : -1);
  if (bound <= 0) throw std::runtime_error("cannot listen on " + options.http);
  if (::listen(listening, SOMAXCONN) != 0) throw std::runtime_error("cannot listen on " + options.http);
  std::thread serving([&http] { http->listen_after_bind(); });
  if (options.ready_file) WriteReadyFile(*options.ready_file, "http=" + std::to_string(bound));
  std::cout << "microdex-dashboard: serving " << (options.tls_cert ? "https" : "http") << "://"
            << host << ":" << bound << "/ for microdex-server at " << *options.server.server << std::endl;

  const int received = WaitForStopSignal();
  std::cout << "microdex-dashboard: stopping (signal " << received << ")" << std::endl;
  upstreams.Shutdown();  // closes every topic, so that event streams end
  http->stop();
  serving.join();
  std::error_code error;
  std::filesystem::remove_all(uploads, error);
  return 0;
}

}  // namespace
}  // namespace microdex::dashboard

int main(int argc, char** argv) {
  microdex::BlockStopSignals();
  signal(SIGPIPE, SIG_IGN);
  try {
    const int rc = microdex::dashboard::Run(std::vector<std::string>(argv + 1, argv + argc));
    std::cout.flush();
    std::_Exit(rc);  // gRPC 1.51's teardown at exit can wait a second or more
  } catch (const std::invalid_argument& e) {
    std::cerr << "microdex-dashboard: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "microdex-dashboard: error: " << e.what() << "\n";
    return 1;
  }
}
