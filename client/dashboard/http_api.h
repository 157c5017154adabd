#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <httplib.h>

#include "client/dashboard/upstreams.h"
#include "client/lib/remote_client.h"
#include "server/token_auth.h"

namespace microdex::dashboard {

/// The dashboard's HTTP side: the embedded page and its JSON and Server-Sent Events
/// API over one microdex-server. Reads go with the dashboard's own token; control
/// actions (start and cancel a study, execute, release an emergency stop) carry the
/// viewer's `Authorization` header to the server, which decides; the emergency stop
/// itself is open to every viewer.
class HttpApi {
 public:
  /// `viewers` (may accept everyone) guards every /api/ request when required;
  /// uploads are written under `upload_root`.
  HttpApi(const client::RemoteClient& server, Upstreams& upstreams, server::TokenAuth viewers,
          std::filesystem::path upload_root);

  /// Adds every route to `http`.
  void Install(httplib::Server& http);

 private:
  void StartStudy(const httplib::Request& request, httplib::Response& response);
  void Report(const httplib::Request& request, httplib::Response& response);
  void PlanPage(const httplib::Request& request, httplib::Response& response);
  void Maps(const httplib::Request& request, httplib::Response& response);
  /// An uploaded execution recording as `microdex replay --json` summarises it, and its
  /// figure (`microdex replay --figure`).
  void Recording(const httplib::Request& request, httplib::Response& response);
  void Execute(const httplib::Request& request, httplib::Response& response);
  void Overview(httplib::Response& response);

  const client::RemoteClient& server_;
  Upstreams& upstreams_;
  const server::TokenAuth viewers_;
  const std::filesystem::path upload_root_;
};

}  // namespace microdex::dashboard
