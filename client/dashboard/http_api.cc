#include "client/dashboard/http_api.h"

#include <chrono>
#include <regex>
#include <thread>

#include <fmt/format.h>

#include "client/cli_options.h"
#include "client/commands.h"
#include "client/dashboard/assets.h"
#include "client/dashboard/plan_answer.h"
#include "client/dashboard/requests.h"
#include "client/replay_summary.h"
#include "planner/experiment/experiment_csv.h"
#include "planner/experiment/experiment_report.h"
#include "planner/figures/canvas.h"
#include "proto/convert.h"

namespace microdex::dashboard {
namespace {

using nlohmann::json;

// How long a unary call to the server may take.
constexpr auto kCallTimeout = std::chrono::seconds(120);
// How long an SSE reader waits before a keep-alive comment (which also finds
// browsers that left).
constexpr auto kKeepAlive = std::chrono::seconds(10);

void SendJson(httplib::Response& response, const std::string& body, int status = 200) {
  response.status = status;
  response.set_content(body, "application/json");
}

void SendError(httplib::Response& response, int status, const std::string& message) {
  SendJson(response, json{{"error", message}}.dump(), status);
}

// The HTTP status for a failed gRPC call.
int HttpStatusOf(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::INVALID_ARGUMENT:
      return 400;
    case grpc::StatusCode::UNAUTHENTICATED:
      return 401;
    case grpc::StatusCode::PERMISSION_DENIED:
      return 403;
    case grpc::StatusCode::NOT_FOUND:
      return 404;
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
      return 429;
    case grpc::StatusCode::UNIMPLEMENTED:
      return 501;
    default:
      return 502;
  }
}

// `message` with the dashboard's upload directories taken out of file paths, so that an
// upload is named as the viewer named it.
std::string WithoutUploadDirs(std::string message, const std::filesystem::path& upload_root) {
  static const std::regex kUploadDir("form-[0-9]+/(object|config2?|recording)/");
  const std::string root = upload_root.string() + "/";
  for (size_t at; (at = message.find(root)) != std::string::npos;) message.erase(at, root.size());
  return std::regex_replace(message, kUploadDir, "");
}

// Answers with the exception being handled: bad input 400 with the CLI's message, a
// server's refusal with its code.
void SendCurrentError(httplib::Response& response, const std::filesystem::path& upload_root) {
  try {
    throw;
  } catch (const client::RemoteError& e) {
    SendError(response, HttpStatusOf(e.code()), e.what());
  } catch (const std::invalid_argument& e) {
    SendError(response, 400, WithoutUploadDirs(e.what(), upload_root));
  } catch (const std::exception& e) {
    SendError(response, 500, WithoutUploadDirs(e.what(), upload_root));
  }
}

// A context for a control action: the viewer's Authorization header (if any) is what
// the server sees, never the dashboard's own token.
void PrepareAsViewer(grpc::ClientContext& context, const httplib::Request& request) {
  const std::string authorization = request.get_header_value("Authorization");
  if (!authorization.empty()) context.AddMetadata("authorization", authorization);
  context.set_deadline(std::chrono::system_clock::now() + kCallTimeout);
}

json BodyOf(const httplib::Request& request) { return ParseRequestBody(request.body); }

// Streams `topic` to one browser as Server-Sent Events.
void ServeEvents(const std::shared_ptr<EventTopic>& topic, httplib::Response& response) {
  auto next = std::make_shared<std::uint64_t>(0);
  response.set_header("Cache-Control", "no-cache");
  response.set_header("X-Accel-Buffering", "no");
  response.set_chunked_content_provider(
      "text/event-stream", [topic, next](size_t, httplib::DataSink& sink) {
        const EventTopic::Batch batch =
            topic->Read(*next, std::chrono::duration_cast<std::chrono::milliseconds>(kKeepAlive));
        std::string out;
        for (const std::string& event : batch.events) out += "data: " + event + "\n\n";
        if (batch.ended) out += "event: end\ndata: {}\n\n";
        if (out.empty()) out = ": keep-alive\n\n";
        if (!sink.write(out.data(), out.size())) return false;
        if (batch.ended) sink.done();
        return true;
      });
}

}  // namespace

HttpApi::HttpApi(const client::RemoteClient& server, Upstreams& upstreams,
                 server::TokenAuth viewers, std::filesystem::path upload_root)
    : server_(server),
      upstreams_(upstreams),
      viewers_(std::move(viewers)),
      upload_root_(std::move(upload_root)) {}

void HttpApi::Install(httplib::Server& http) {
  // Events leave at once: without TCP_NODELAY, Nagle's algorithm holds an event back
  // while the viewer's acknowledgement of the previous one is delayed (up to 40 ms and
  // more on Linux). Accepted sockets inherit the option from the listening one.
  http.set_tcp_nodelay(true);
  http.set_payload_max_length(kMaxRequestBytes);
  // httplib's own refusals (an unknown path, a body over the bound) come without a
  // body: give them a message the page can show.
  http.set_error_handler(httplib::Server::HandlerWithResponse(
      [](const httplib::Request& request, httplib::Response& response) {
        if (!response.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
        SendError(response, response.status,
                  response.status == 413
                      ? "the request has more than " + std::to_string(kMaxRequestBytes) +
                            " bytes (an upload may have at most " +
                            std::to_string(kMaxUploadBytes) + ")"
                      : "HTTP " + std::to_string(response.status) + " for " + request.path);
        return httplib::Server::HandlerResponse::Handled;
      }));
  const auto asset = [&http](const std::string& path, std::string_view body, const char* type) {
    http.Get(path, [body, type](const httplib::Request&, httplib::Response& response) {
      response.set_content(std::string(body), type);
    });
  };
  asset("/", kIndexHtml, "text/html; charset=utf-8");
  asset("/app.js", kAppJs, "text/javascript; charset=utf-8");
  asset("/app.css", kAppCss, "text/css; charset=utf-8");

  // With a viewers' tokens file every API request needs one of its tokens (SSE,
  // which cannot send headers, as ?access_token=).
  http.set_pre_routing_handler(
      [this](const httplib::Request& request, httplib::Response& response) {
        if (!viewers_.required() || !request.path.starts_with("/api/")) {
          return httplib::Server::HandlerResponse::Unhandled;
        }
        std::string authorization = request.get_header_value("Authorization");
        if (authorization.empty() && request.has_param("access_token")) {
          authorization = "Bearer " + request.get_param_value("access_token");
        }
        if (viewers_.Allows(authorization)) return httplib::Server::HandlerResponse::Unhandled;
        SendError(response, 401, "this dashboard needs a viewer's bearer token");
        return httplib::Server::HandlerResponse::Handled;
      });

  http.Get("/api/overview",
           [this](const httplib::Request&, httplib::Response& response) { Overview(response); });
  http.Get("/api/jobs", [this](const httplib::Request&, httplib::Response& response) {
    grpc::ClientContext context;
    server_.Prepare(context, kCallTimeout);
    v1::ListJobsReply reply;
    const grpc::Status status = server_.stub().ListJobs(&context, {}, &reply);
    if (!status.ok())
      return SendError(response, HttpStatusOf(status.error_code()), status.error_message());
    SendJson(response, ToJson(reply));
  });
  http.Get("/api/jobs/events",
           [this](const httplib::Request& request, httplib::Response& response) {
             if (!request.has_param("id")) return SendError(response, 400, "missing ?id=JOB");
             ServeEvents(upstreams_.Job(request.get_param_value("id")), response);
           });
  http.Get("/api/jobs/report", [this](const httplib::Request& request,
                                      httplib::Response& response) { Report(request, response); });
  http.Post("/api/jobs/start",
            [this](const httplib::Request& request, httplib::Response& response) {
              StartStudy(request, response);
            });
  http.Post(
      "/api/jobs/cancel", [this](const httplib::Request& request, httplib::Response& response) {
        grpc::ClientContext context;
        PrepareAsViewer(context, request);
        v1::JobRequest cancel;
        cancel.set_job_id(request.get_param_value("id"));
        v1::JobInfo info;
        const grpc::Status status = server_.stub().CancelJob(&context, cancel, &info);
        if (!status.ok())
          return SendError(response, HttpStatusOf(status.error_code()), status.error_message());
        SendJson(response, ToJson(info));
      });
  http.Post("/api/plan", [this](const httplib::Request& request, httplib::Response& response) {
    PlanPage(request, response);
  });
  http.Post("/api/maps", [this](const httplib::Request& request, httplib::Response& response) {
    Maps(request, response);
  });
  http.Post("/api/recording", [this](const httplib::Request& request, httplib::Response& response) {
    Recording(request, response);
  });
  http.Get("/api/device/events", [this](const httplib::Request&, httplib::Response& response) {
    ServeEvents(upstreams_.Device(), response);
  });
  http.Get("/api/device/execution.svg",
           [this](const httplib::Request&, httplib::Response& response) {
             const std::optional<std::string> svg = upstreams_.execution().Svg();
             if (!svg) return SendError(response, 404, "no execution has reported progress yet");
             response.set_content(*svg, "image/svg+xml");
           });
  http.Post("/api/device/execute",
            [this](const httplib::Request& request, httplib::Response& response) {
              Execute(request, response);
            });
  // The emergency stop needs no viewer token: a stop never harms. Its release does.
  http.Post(
      "/api/device/estop", [this](const httplib::Request& request, httplib::Response& response) {
        const bool release = request.has_param("release");
        grpc::ClientContext context;
        if (release) {
          PrepareAsViewer(context, request);
        } else {
          server_.Prepare(context, kCallTimeout);
        }
        v1::EmergencyStopRequest stop;
        stop.set_reason(release ? "" : "emergency stop from the dashboard");
        stop.set_release(release);
        v1::EmergencyStopReply reply;
        const grpc::Status status = server_.device_stub().EmergencyStop(&context, stop, &reply);
        if (!status.ok())
          return SendError(response, HttpStatusOf(status.error_code()), status.error_message());
        upstreams_.Device()->Publish(Envelope("estop", json{{"released", release}}.dump()));
        SendJson(response, json{{"ok", true}, {"released", release}}.dump());
      });
}

void HttpApi::Overview(httplib::Response& response) {
  json out;
  out["health"] = server_.HealthStatus(v1::Planner::service_full_name());
  const auto call = [this, &out](const char* key, auto method, const auto& request, auto reply) {
    grpc::ClientContext context;
    server_.Prepare(context, std::chrono::seconds(10));
    const grpc::Status status = (server_.stub().*method)(&context, request, &reply);
    out[key] = status.ok() ? json::parse(ToJson(reply)) : json{{"error", status.error_message()}};
  };
  call("info", &v1::Planner::Stub::GetServerInfo, v1::ServerInfoRequest(), v1::ServerInfo());
  call("load", &v1::Planner::Stub::GetServerLoad, v1::ServerLoadRequest(), v1::ServerLoad());
  call("cache", &v1::Planner::Stub::ListCache, v1::ListCacheRequest(), v1::ListCacheReply());
  SendJson(response, out.dump());
}

void HttpApi::StartStudy(const httplib::Request& request, httplib::Response& response) {
  try {
    const Form form(BodyOf(request), upload_root_);
    ExperimentSpec spec = cli::ExperimentSpecFromArgs(form.args());
    // An upload is named as the viewer named it (in the list of jobs and the report).
    for (ExperimentObject& object : spec.objects)
      object.source = WithoutUploadDirs(object.source, upload_root_);
    v1::StartJobRequest start;
    *start.mutable_spec()->mutable_study() = client::ExperimentRequestMessage(spec);
    grpc::ClientContext context;
    PrepareAsViewer(context, request);
    v1::JobInfo info;
    client::ThrowIfFailed(server_.stub().StartJob(&context, start, &info));
    SendJson(response, ToJson(info));
  } catch (...) {
    SendCurrentError(response, upload_root_);
  }
}

void HttpApi::Report(const httplib::Request& request, httplib::Response& response) {
  try {
    const std::shared_ptr<EventTopic> topic = upstreams_.Job(request.get_param_value("id"));
    std::uint64_t next = 0;
    std::string report_json;
    for (auto until = std::chrono::steady_clock::now() + kCallTimeout;
         std::chrono::steady_clock::now() < until;) {
      const EventTopic::Batch batch = topic->Read(next, std::chrono::seconds(1));
      for (const std::string& text : batch.events) {
        const json event = json::parse(text);
        const json& data = event.at("data");
        if (data.contains("study") && data.at("study").contains("report_json")) {
          report_json = data.at("study").at("report_json").get<std::string>();
        }
      }
      if (batch.ended) break;
    }
    if (report_json.empty()) return SendError(response, 404, "the job has no report (yet)");
    const std::string format = request.get_param_value("format");
    if (format == "json" || format.empty()) {
      response.set_header("Content-Disposition", "attachment; filename=\"experiment.json\"");
      return SendJson(response, report_json);
    }
    const ExperimentReport report =
        ParseExperimentReport(json::parse(report_json), "the server's Experiment JSON");
    std::string csv;
    if (format == "results.csv") {
      csv = ResultsCsv(report);
    } else if (format == "trials.csv") {
      csv = RecordsCsv(report);
    } else if (format == "paired.csv") {
      csv = PairedCsv(report);
    } else {
      return SendError(
          response, 400,
          "format must be json, results.csv, trials.csv or paired.csv, got '" + format + "'");
    }
    response.set_header("Content-Disposition", "attachment; filename=\"" + format + "\"");
    response.set_content(csv, "text/csv");
  } catch (...) {
    SendCurrentError(response, upload_root_);
  }
}

void HttpApi::PlanPage(const httplib::Request& request, httplib::Response& response) {
  try {
    const Form form(BodyOf(request), upload_root_);
    json answer = PlanAnswer(server_, PlanCallFromArgs(form.args()), kCallTimeout);
    answer["spec"] = WithoutUploadDirs(answer["spec"], upload_root_);
    SendJson(response, answer.dump());
  } catch (...) {
    SendCurrentError(response, upload_root_);
  }
}

void HttpApi::Maps(const httplib::Request& request, httplib::Response& response) {
  try {
    const json body = BodyOf(request);
    const Form form(body, upload_root_);
    const PlanCall call = PlanCallFromArgs(form.args());
    const int slice = body.value("slice_sample", 0);
    const client::RemoteMaps maps =
        server_.ComputeMaps(call.object, call.setup.params, false, nullptr);
    json out = json::parse(ToJson(maps.summary));
    out["object"] = call.setup.name;
    for (const auto& [key, kind] : {std::pair{"m2_png", v1::MAP_IMAGE_KIND_M2},
                                    std::pair{"d3_png", v1::MAP_IMAGE_KIND_D3_SLICE}}) {
      v1::MapImageRequest image_request;
      *image_request.mutable_object() = call.object;
      *image_request.mutable_params() = ParamsToProto(call.setup.params);
      image_request.set_kind(kind);
      image_request.set_slice_sample(slice);
      grpc::ClientContext context;
      server_.Prepare(context, kCallTimeout);
      v1::MapImage image;
      client::ThrowIfFailed(server_.stub().GetMapImage(&context, image_request, &image));
      out[key] = json::parse(ToJson(image)).at("png");  // base64
    }
    SendJson(response, out.dump());
  } catch (...) {
    SendCurrentError(response, upload_root_);
  }
}

void HttpApi::Recording(const httplib::Request& request, httplib::Response& response) {
  try {
    const Form form(BodyOf(request), upload_root_);
    if (form.args().size() != 1)
      throw std::invalid_argument("the form must name one recording (\"args\": [\"@recording\"])");
    const std::string& path = form.args()[0];
    const device::RecordingSummary summary = cli::ReadRecordingSummary(path);
    const std::string name = WithoutUploadDirs(path, upload_root_);
    json out;
    out["summary"] = cli::ReplayJson(name, summary);
    out["figure_svg"] = FigureSvg(ExecutionFigure(summary.trace, cli::ReplayFigureTitle(summary)));
    SendJson(response, out.dump());
  } catch (...) {
    SendCurrentError(response, upload_root_);
  }
}

void HttpApi::Execute(const httplib::Request& request, httplib::Response& response) {
  try {
    const json body = BodyOf(request);
    const Form form(body, upload_root_);
    const PlanCall call = PlanCallFromArgs(form.args());
    v1::ExecuteRequest execute;
    *execute.mutable_plan() =
        client::PlanRequestMessage(call.object, call.setup.params, call.request);
    execute.set_mode(body.value("mode", "open") == "closed" ? v1::EXECUTION_MODE_CLOSED_LOOP
                                                            : v1::EXECUTION_MODE_OPEN_LOOP);
    if (body.contains("speed_um_s")) {
      const json& speed = body.at("speed_um_s");
      if (!speed.is_number() || !(speed.get<double>() > 0)) {
        throw std::invalid_argument("--speed-um-s must be a positive number, got " + speed.dump());
      }
      execute.set_finger_speed_um_per_s(speed.get<double>());
    }
    // The contour as the planner has it (normalized), the frame of the plan's fingers.
    const Contour contour = Contour::Make(call.setup.shape);
    json outline = json::array();
    for (const Vec2& p : contour.points()) outline.push_back({p.x, p.y});
    const std::shared_ptr<EventTopic> topic = upstreams_.Device();
    topic->Publish(Envelope("execution_start",
                            json{{"object", call.setup.name}, {"outline", outline}}.dump()));
    // The execution outlives this request: its events reach every viewer through the
    // device topic.
    auto context = std::make_shared<grpc::ClientContext>();
    PrepareAsViewer(*context, request);
    context->set_deadline(std::chrono::system_clock::time_point::max());
    std::thread([this, context, execute, topic] {
      auto reader = server_.device_stub().Execute(context.get(), execute);
      v1::ExecuteEvent event;
      while (reader->Read(&event)) topic->Publish(Envelope("execute", ToJson(event)));
      const grpc::Status status = reader->Finish();
      topic->Publish(Envelope(
          "execution_end",
          json{{"code", status.error_code()}, {"message", status.error_message()}}.dump()));
    }).detach();
    SendJson(response, json{{"started", true}}.dump());
  } catch (...) {
    SendCurrentError(response, upload_root_);
  }
}

}  // namespace microdex::dashboard
