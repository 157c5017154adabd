// Cross-process tests of microdex-server (issue 5, done-when): each test starts the
// real server binary on 127.0.0.1 with kernel-chosen ports and its own cache
// directory, and asserts on what a client sees (replies, status codes, /metrics).
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "client/lib/remote_client.h"
#include "identity/content_id.h"
#include "proto/convert.h"
#include "planner/contact/grasp_model.h"
#include "planner/geometry/sampling.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/config_file.h"
#include "planner/io/plan_json.h"
#include "planner/maps/lazy_maps.h"
#include "planner/maps/map_sizes.h"
#include "planner/search/planner.h"
#include "tests/integration/server_process.h"
#include "tests/integration/wait_until.h"

namespace microdex {
namespace {

namespace fs = std::filesystem;
using client::RemoteClient;
using client::RemoteError;
using testing::ServerProcess;
using testing::TempDir;
using testing::WaitUntil;

v1::ObjectRef Builtin(const std::string& name) {
  v1::ObjectRef object;
  object.set_builtin(name);
  return object;
}

// A map request whose computation takes tens of seconds (about 1000 samples, k = 3).
v1::MapsRequest LongMapsRequest() {
  v1::MapsRequest request;
  *request.mutable_object() = Builtin("disk");
  request.mutable_params()->set_step_um(0.3);
  return request;
}

// Reads a ComputeMaps stream to its end.
grpc::Status ReadMaps(const RemoteClient& client, const v1::MapsRequest& request,
                      v1::MapsSummary* summary, std::optional<std::chrono::milliseconds> timeout,
                      int* progress_events = nullptr) {
  grpc::ClientContext context;
  client.Prepare(context, timeout);
  auto reader = client.stub().ComputeMaps(&context, request);
  v1::MapsEvent event;
  while (reader->Read(&event)) {
    if (event.has_summary()) *summary = event.summary();
    if (event.has_progress() && progress_events != nullptr) ++*progress_events;
  }
  return reader->Finish();
}

v1::MapsSummary PolygonSummary(const RemoteClient& client) {
  v1::MapsSummary summary;
  v1::MapsRequest request;
  *request.mutable_object() = Builtin("polygon");
  const grpc::Status status = ReadMaps(client, request, &summary, std::chrono::seconds(120));
  EXPECT_TRUE(status.ok()) << status.error_message();
  return summary;
}

// The sizes of the polygon's maps computed in this process: an oracle independent
// of the server, its cache and its transport.
MapSizes OfflinePolygonSizes() {
  const ModelParams params = DefaultParamsFor("builtin:polygon");
  auto sampled = std::make_shared<const SampledContour>(Contour::Make(BuiltinObject("polygon")), params);
  const GraspModel model(sampled, params);
  FullMaps maps;
  ComputeFullMaps(model, kMaxFullK, 2, StopCondition(), nullptr, maps);
  return CountSizes(maps);
}

void ExpectSizes(const v1::MapsSummary& summary, const MapSizes& sizes) {
  for (int k = 1; k <= kMaxFullK; ++k) {
    EXPECT_EQ(summary.m().at(k), sizes.M[k]) << "M_" << k;
    EXPECT_EQ(summary.i().at(k), sizes.I[k]) << "I_" << k;
    if (k >= 2) EXPECT_EQ(summary.d().at(k), sizes.D[k]) << "D_" << k;
  }
}

std::vector<fs::path> Files(const fs::path& directory, const std::string& extension) {
  std::vector<fs::path> out;
  if (!fs::exists(directory)) return out;
  for (const auto& entry : fs::recursive_directory_iterator(directory)) {
    if (entry.is_regular_file() && entry.path().extension() == extension) out.push_back(entry.path());
  }
  return out;
}

std::map<int, std::uint64_t> AsMap(const google::protobuf::Map<int32_t, std::uint64_t>& sizes) {
  return {sizes.begin(), sizes.end()};
}

TEST(ServiceTest, RemotePlanEqualsOfflinePlan) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache");
  const RemoteClient client(server.connect());
  for (const std::string name : {"polygon", "arbitrary"}) {
    const std::string spec = "builtin:" + name;
    const ModelParams params = DefaultParamsFor(spec);
    PlanRequest request;
    request.rotate_deg = BuiltinDefaultRotationDeg(name);

    auto sampled = std::make_shared<const SampledContour>(Contour::Make(BuiltinObject(name)), params);
    auto model = std::make_shared<const GraspModel>(sampled, params);
    auto full = std::make_shared<FullMaps>();
    ComputeFullMaps(*model, kMaxFullK, 2, StopCondition(), nullptr, *full);
    const LazyMaps lazy(model, full);
    const HandModel hand(params.hand, params.fingers, sampled->contour(), params.radius_um,
                         params.object_position_um);
    nlohmann::json offline = PlanToJson(PlanRotation(lazy, hand, request));
    nlohmann::json remote = PlanToJson(client.PlanRotation(client::ObjectRefFor(spec), params, request));
    offline.erase("seconds");
    remote.erase("seconds");
    EXPECT_EQ(remote.dump(), offline.dump()) << name;
    EXPECT_EQ(remote["status"], "found") << name;
  }
}

TEST(ServiceTest, SecondIdenticalRequestIsAMemoryCacheHit) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache");
  const RemoteClient client(server.connect());
  v1::PlanRequest request;
  *request.mutable_object() = Builtin("polygon");
  std::vector<std::string> tiers;
  for (int i = 0; i < 2; ++i) {
    grpc::ClientContext context;
    v1::PlanReply reply;
    const grpc::Status status = client.stub().Plan(&context, request, &reply);
    ASSERT_TRUE(status.ok()) << status.error_message();
    tiers.push_back(reply.cache_tier());
  }
  EXPECT_EQ(tiers, (std::vector<std::string>{"computed", "memory"}));
  const std::string metrics = server.ScrapeMetrics();
  EXPECT_EQ(testing::ParseMetric(metrics, "microdex_cache_misses_total", {}), 1);
  EXPECT_EQ(testing::ParseMetric(metrics, "microdex_cache_hits_total", {{"tier", "memory"}}), 1);
  EXPECT_EQ(testing::ParseMetric(metrics, "microdex_map_computations_total", {}), 1);
  EXPECT_EQ(testing::ParseMetric(metrics, "microdex_requests_total",
                                 {{"method", "Plan"}, {"code", "OK"}}),
            2);
  EXPECT_EQ(testing::ParseMetric(metrics, "microdex_request_duration_seconds_count",
                                 {{"method", "Plan"}}),
            2);
  EXPECT_GT(testing::ParseMetric(metrics, "microdex_cache_memory_bytes", {}), 0);
}

TEST(ServiceTest, ConcurrentIdenticalMapRequestsComputeOnce) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache", {"--workers", "2"});
  const RemoteClient client(server.connect());
  v1::MapsRequest request;
  *request.mutable_object() = Builtin("arbitrary");
  constexpr int kCallers = 6;
  std::vector<std::future<std::pair<grpc::Status, v1::MapsSummary>>> calls;
  for (int i = 0; i < kCallers; ++i) {
    calls.push_back(std::async(std::launch::async, [&] {
      v1::MapsSummary summary;
      const grpc::Status status = ReadMaps(client, request, &summary, std::chrono::seconds(300));
      return std::make_pair(status, summary);
    }));
  }
  std::vector<v1::MapsSummary> summaries;
  for (auto& call : calls) {
    auto [status, summary] = call.get();
    ASSERT_TRUE(status.ok()) << status.error_message();
    summaries.push_back(summary);
  }
  for (const v1::MapsSummary& summary : summaries) {
    EXPECT_EQ(AsMap(summary.m()), AsMap(summaries[0].m()));
    EXPECT_EQ(AsMap(summary.d()), AsMap(summaries[0].d()));
    EXPECT_EQ(summary.map_key(), summaries[0].map_key());
  }
  const std::string metrics = server.ScrapeMetrics();
  EXPECT_EQ(testing::ParseMetric(metrics, "microdex_map_computations_total", {}), 1);
  // The callers arrive within milliseconds of a computation that takes seconds.
  EXPECT_GE(testing::ParseMetric(metrics, "microdex_cache_coalesced_total", {}), 1);
  EXPECT_EQ(testing::ParseMetric(metrics, "microdex_cache_coalesced_total", {}) +
                testing::ParseMetric(metrics, "microdex_cache_hits_total", {{"tier", "memory"}}),
            kCallers - 1);
}

TEST(ServiceTest, RestartedServerServesFromItsDiskCache) {
  TempDir dir;
  const fs::path cache = dir.path() / "cache";
  v1::MapsSummary first;
  {
    ServerProcess server(cache);
    first = PolygonSummary(RemoteClient(server.connect()));
    EXPECT_EQ(first.cache_tier(), "computed");
  }
  ServerProcess restarted(cache);
  const v1::MapsSummary second = PolygonSummary(RemoteClient(restarted.connect()));
  EXPECT_EQ(second.cache_tier(), "disk");
  EXPECT_EQ(AsMap(second.m()), AsMap(first.m()));
  EXPECT_EQ(AsMap(second.d()), AsMap(first.d()));
  EXPECT_EQ(AsMap(second.i()), AsMap(first.i()));
  EXPECT_EQ(restarted.Metric("microdex_cache_hits_total", {{"tier", "disk"}}), 1);
  EXPECT_EQ(restarted.Metric("microdex_map_computations_total"), 0);
}

// Verifies that a kill in the middle of a cache write (held open there by the
// fault-injection pause) leaves only a temporary, which the next start deletes, and
// that the next request recomputes rather than serving anything partial.
TEST(ServiceTest, SigkillWhileWritingLeavesNoEntryThatIsServed) {
  TempDir dir;
  const fs::path cache = dir.path() / "cache";
  {
    ServerProcess server(cache, {"--test-write-pause-ms", "60000"});
    const v1::MapsSummary summary = PolygonSummary(RemoteClient(server.connect()));
    EXPECT_EQ(summary.cache_tier(), "computed");
    ASSERT_TRUE(WaitUntil([&] { return !Files(cache / "tmp", ".tmp").empty(); },
                          std::chrono::seconds(30)));
    const int status = server.Stop(SIGKILL);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  }
  EXPECT_TRUE(Files(cache / "maps", ".maps").empty());
  ServerProcess restarted(cache);
  EXPECT_TRUE(Files(cache / "tmp", ".tmp").empty());
  const v1::MapsSummary again = PolygonSummary(RemoteClient(restarted.connect()));
  EXPECT_EQ(again.cache_tier(), "computed");
  ExpectSizes(again, OfflinePolygonSizes());
  EXPECT_EQ(restarted.Metric("microdex_cache_corrupt_entries_total"), 0);
}

void CorruptAndExpectRecompute(const std::function<void(const fs::path&)>& corrupt) {
  TempDir dir;
  const fs::path cache = dir.path() / "cache";
  {
    ServerProcess server(cache);
    PolygonSummary(RemoteClient(server.connect()));
  }
  const std::vector<fs::path> entries = Files(cache / "maps", ".maps");
  ASSERT_EQ(entries.size(), 1u);
  corrupt(entries[0]);
  ServerProcess restarted(cache);
  const RemoteClient client(restarted.connect());
  const v1::MapsSummary summary = PolygonSummary(client);
  EXPECT_EQ(summary.cache_tier(), "computed");
  ExpectSizes(summary, OfflinePolygonSizes());
  EXPECT_EQ(restarted.Metric("microdex_cache_corrupt_entries_total"), 1);
  EXPECT_EQ(restarted.Metric("microdex_map_computations_total"), 1);
  // The recomputed entry replaced the corrupt one on disk.
  ASSERT_TRUE(WaitUntil([&] { return Files(cache / "maps", ".maps").size() == 1; },
                        std::chrono::seconds(30)));
}

TEST(ServiceTest, FlippedByteOnDiskIsDetectedAndRecomputed) {
  CorruptAndExpectRecompute([](const fs::path& path) {
    std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
    const auto size = static_cast<std::streamoff>(fs::file_size(path));
    file.seekg(size / 2);
    char byte = 0;
    file.read(&byte, 1);
    byte = static_cast<char>(byte ^ 0x10);
    file.seekp(size / 2);
    file.write(&byte, 1);
  });
}

TEST(ServiceTest, TruncatedFileOnDiskIsDetectedAndRecomputed) {
  CorruptAndExpectRecompute(
      [](const fs::path& path) { fs::resize_file(path, fs::file_size(path) / 3); });
}

TEST(ServiceTest, DeadlineStopsALongComputationAndFreesItsWorker) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache", {"--workers", "1"});
  const RemoteClient client(server.connect());
  v1::MapsSummary summary;
  const auto start = std::chrono::steady_clock::now();
  const grpc::Status status =
      ReadMaps(client, LongMapsRequest(), &summary, std::chrono::milliseconds(1500));
  EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << status.error_message();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  ASSERT_TRUE(WaitUntil([&] { return server.Metric("microdex_workers_busy") == 0; },
                        std::chrono::seconds(10)));
  EXPECT_EQ(server.Metric("microdex_map_computations_stopped_total"), 1);
  // The single worker is free again: a small request is served.
  const v1::MapsSummary polygon = PolygonSummary(client);
  EXPECT_EQ(polygon.cache_tier(), "computed");
}

TEST(ServiceTest, FullQueueAnswersResourceExhausted) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache", {"--workers", "1", "--queue-capacity", "1"});
  const RemoteClient client(server.connect());
  auto long_call = [&client] {
    v1::MapsSummary summary;
    return ReadMaps(client, LongMapsRequest(), &summary, std::chrono::seconds(20));
  };
  auto running = std::async(std::launch::async, long_call);
  // Generous waits: CI shares two cores between this server and other tests.
  ASSERT_TRUE(WaitUntil([&] { return server.Metric("microdex_workers_busy") == 1; },
                        std::chrono::seconds(30)));
  auto queued = std::async(std::launch::async, long_call);
  ASSERT_TRUE(WaitUntil([&] { return server.Metric("microdex_queue_depth") == 1; },
                        std::chrono::seconds(30)));
  v1::MapsSummary summary;
  v1::MapsRequest request;
  *request.mutable_object() = Builtin("polygon");
  const grpc::Status rejected = ReadMaps(client, request, &summary, std::chrono::seconds(10));
  EXPECT_EQ(rejected.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_NE(rejected.error_message().find("queue is full"), std::string::npos)
      << rejected.error_message();
  // Draining lets the long calls finish or cancels them after the grace period; which
  // one depends on the machine's speed, so only their ending is awaited here.
  server.Stop(SIGTERM);
  running.wait();
  queued.wait();
}

grpc::Status PlanStatus(const RemoteClient& client, const v1::PlanRequest& request) {
  grpc::ClientContext context;
  client.Prepare(context, std::chrono::seconds(60));
  v1::PlanReply reply;
  return client.stub().Plan(&context, request, &reply);
}

TEST(ServiceTest, MalformedInputGetsInvalidArgumentWithTheReason) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache");
  const RemoteClient client(server.connect());
  struct Case {
    std::string what;
    v1::PlanRequest request;
    std::string reason;
  };
  std::vector<Case> cases;
  {
    Case bowtie{"self-intersecting contour", {}, "intersects itself"};
    v1::ObjectShape* shape = bowtie.request.mutable_object()->mutable_shape();
    shape->set_name("bowtie");
    shape->set_kind(v1::CONTOUR_KIND_POLYGON);
    for (auto [x, y] : {std::pair{0.0, 0.0}, {40.0, 40.0}, {40.0, 0.0}, {0.0, 20.0}}) {
      v1::Point* p = shape->add_points_um();
      p->set_x_um(x);
      p->set_y_um(y);
    }
    cases.push_back(bowtie);
  }
  {
    Case two_points{"two points", {}, "needs at least 3 distinct points, got 2"};
    v1::ObjectShape* shape = two_points.request.mutable_object()->mutable_shape();
    shape->set_kind(v1::CONTOUR_KIND_CURVE);
    shape->add_points_um()->set_x_um(1);
    shape->add_points_um()->set_y_um(1);
    cases.push_back(two_points);
  }
  {
    Case no_kind{"unspecified kind", {}, "object kind must be polygon or curve"};
    no_kind.request.mutable_object()->mutable_shape()->add_points_um();
    cases.push_back(no_kind);
  }
  {
    Case radius{"negative radius", {}, "radius_um must be positive, got -1"};
    *radius.request.mutable_object() = Builtin("polygon");
    radius.request.mutable_params()->set_radius_um(-1);
    cases.push_back(radius);
  }
  {
    Case unknown{"unknown built-in", {}, "unknown built-in object \"teapot\""};
    *unknown.request.mutable_object() = Builtin("teapot");
    cases.push_back(unknown);
  }
  cases.push_back({"no object", {}, "names no object"});
  for (const Case& c : cases) {
    const grpc::Status status = PlanStatus(client, c.request);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << c.what;
    EXPECT_NE(status.error_message().find(c.reason), std::string::npos)
        << c.what << ": " << status.error_message();
  }
  EXPECT_EQ(server.Metric("microdex_requests_total", {{"code", "INVALID_ARGUMENT"}}),
            static_cast<double>(cases.size()));
}

TEST(ServiceTest, RequestsOverTheServersLimitsGetResourceExhausted) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache", {"--max-samples", "500"});
  const RemoteClient client(server.connect());
  v1::PlanRequest request;
  *request.mutable_object() = Builtin("polygon");
  request.mutable_params()->set_step_um(0.1);
  const grpc::Status status = PlanStatus(client, request);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_NE(status.error_message().find("more than the server's limit of 500"), std::string::npos)
      << status.error_message();
}

TEST(ServiceTest, UnknownObjectIdIsNotFound) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache");
  v1::PlanRequest request;
  request.mutable_object()->set_object_id(std::string(64, 'a'));
  const grpc::Status status = PlanStatus(RemoteClient(server.connect()), request);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_NE(status.error_message().find("register the object first"), std::string::npos);
}

TEST(ServiceTest, RegisteredObjectSurvivesARestart) {
  TempDir dir;
  const fs::path cache = dir.path() / "cache";
  ObjectShape square{"square", ContourKind::kPolygon, {{0, 0}, {60, 0}, {60, 60}, {0, 60}}};
  std::string id;
  v1::PlanRequest request;
  request.mutable_params()->set_step_um(1);
  request.set_rotation_deg(30);
  {
    ServerProcess server(cache);
    const RemoteClient client(server.connect());
    id = client.RegisterObject(square);
    request.mutable_object()->set_object_id(id);
    EXPECT_TRUE(PlanStatus(client, request).ok());
  }
  // The same geometry listed clockwise and shifted names the same object.
  ObjectShape clockwise{"cw", ContourKind::kPolygon, {{0, 0}, {0, 60}, {60, 60}, {60, 0}}};
  ServerProcess restarted(cache);
  const RemoteClient client(restarted.connect());
  EXPECT_TRUE(PlanStatus(client, request).ok());
  EXPECT_EQ(client.RegisterObject(clockwise), id);
}

TEST(ServiceTest, MissingOrWrongTokenIsUnauthenticated) {
  TempDir dir;
  const fs::path tokens = dir.path() / "tokens";
  std::ofstream(tokens) << "# lab tokens\nfirst-token\n\nsecond-token\n";
  ServerProcess server(dir.path() / "cache", {"--tokens-file", tokens.string()});
  client::ConnectOptions options = server.connect();
  for (const std::string token : {"", "wrong-token", "first-token-x"}) {
    options.token = token;
    grpc::ClientContext context;
    RemoteClient(options).Prepare(context);
    v1::ServerInfo info;
    const grpc::Status status =
        RemoteClient(options).stub().GetServerInfo(&context, v1::ServerInfoRequest(), &info);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAUTHENTICATED) << "token '" << token << "'";
    EXPECT_NE(status.error_message().find(token.empty() ? "missing" : "invalid"),
              std::string::npos);
  }
  options.token = "second-token";
  const v1::ServerInfo info = RemoteClient(options).ServerInfo();
  EXPECT_TRUE(info.auth_required());
  // Unauthenticated callers may still ask for health.
  options.token.clear();
  EXPECT_EQ(RemoteClient(options).HealthStatus(), "SERVING");
}

TEST(ServiceTest, RegistrationNeedsTheTokenWhenTokensAreConfigured) {
  TempDir dir;
  const fs::path tokens = dir.path() / "tokens";
  std::ofstream(tokens) << "lab-token\n";
  ServerProcess server(dir.path() / "cache", {"--tokens-file", tokens.string()});
  const ObjectShape shape{"kite", ContourKind::kPolygon, {{0, 0}, {50, -10}, {70, 30}, {10, 40}}};
  v1::RegisterObjectRequest request;
  *request.mutable_shape() = ShapeToProto(shape);
  client::ConnectOptions options = server.connect();
  for (const std::string token : {"", "lab-token-x"}) {
    options.token = token;
    grpc::ClientContext context;
    RemoteClient(options).Prepare(context);
    v1::RegisterObjectReply reply;
    const grpc::Status status = RemoteClient(options).stub().RegisterObject(&context, request, &reply);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAUTHENTICATED) << "token '" << token << "'";
    EXPECT_TRUE(reply.object_id().empty());
  }
  // Nothing was kept, in memory or on disk: the object's id is unknown to a caller
  // with the token until that caller registers it.
  options.token = "lab-token";
  const RemoteClient client(options);
  v1::PlanRequest plan;
  plan.mutable_object()->set_object_id(ObjectId(Contour::Make(shape)));
  plan.mutable_params()->set_step_um(2);
  plan.set_rotation_deg(20);
  EXPECT_EQ(PlanStatus(client, plan).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(client.RegisterObject(shape), plan.object().object_id());
  EXPECT_TRUE(PlanStatus(client, plan).ok());
}

TEST(ServiceTest, HealthServiceAnswersForTheServerAndThePlanner) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache");
  const RemoteClient client(server.connect());
  EXPECT_EQ(client.HealthStatus(), "SERVING");
  EXPECT_EQ(client.HealthStatus("microdex.v1.Planner"), "SERVING");
  EXPECT_NE(client.HealthStatus("no.such.Service").find("UNREACHABLE"), std::string::npos);
  const v1::ServerInfo info = client.ServerInfo();
  EXPECT_EQ(info.model_version(), "microdex-model-1");
  EXPECT_FALSE(info.auth_required());
}

TEST(ServiceTest, TlsWithTokenServesAndRejectsPlaintext) {
  TempDir dir;
  const fs::path key = dir.path() / "key.pem", cert = dir.path() / "cert.pem";
  const std::string command = "openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=localhost "
                              "-addext subjectAltName=IP:127.0.0.1,DNS:localhost -keyout " +
                              key.string() + " -out " + cert.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const fs::path tokens = dir.path() / "tokens";
  std::ofstream(tokens) << "tls-token\n";
  client::ConnectOptions secure;
  secure.ca_file = cert.string();
  secure.token = "tls-token";
  ServerProcess server(dir.path() / "cache",
                       {"--tls-cert", cert.string(), "--tls-key", key.string(), "--tokens-file",
                        tokens.string()},
                       secure);
  secure.address = server.address();
  EXPECT_TRUE(RemoteClient(secure).ServerInfo().tls());
  client::ConnectOptions plaintext = server.connect();
  plaintext.token = "tls-token";
  EXPECT_THROW(RemoteClient(plaintext).ServerInfo(), RemoteError);
}

TEST(ServiceTest, RefusesNonLoopbackAddressesWithoutTokenAndTls) {
  std::string output;
  const int status = testing::RunServerToExit({"--listen", "0.0.0.0:0", "--metrics", "off"}, output);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(output.find("refusing to listen on non-loopback address '0.0.0.0:0'"), std::string::npos)
      << output;
  const int metrics_status =
      testing::RunServerToExit({"--listen", "127.0.0.1:0", "--metrics", "0.0.0.0:0"}, output);
  ASSERT_TRUE(WIFEXITED(metrics_status));
  EXPECT_EQ(WEXITSTATUS(metrics_status), 2);
  EXPECT_NE(output.find("must be on loopback"), std::string::npos) << output;
}

TEST(ServiceTest, PlanStreamSendsProgressThenThePlan) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache");
  const RemoteClient client(server.connect());
  v1::PlanRequest request;
  *request.mutable_object() = Builtin("arbitrary");
  grpc::ClientContext context;
  auto reader = client.stub().PlanStream(&context, request);
  v1::PlanEvent event;
  int progress = 0;
  std::optional<v1::PlanReply> reply;
  while (reader->Read(&event)) {
    if (event.has_progress()) {
      EXPECT_FALSE(reply.has_value()) << "progress after the reply";
      ++progress;
    }
    if (event.has_reply()) reply = event.reply();
  }
  ASSERT_TRUE(reader->Finish().ok());
  EXPECT_GT(progress, 0);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->plan().status(), v1::PLAN_STATUS_FOUND);
}

TEST(ServiceTest, TransferredMapsEqualTheOfflineMaps) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache");
  const RemoteClient client(server.connect());
  const ModelParams params = DefaultParamsFor("builtin:polygon");
  const client::RemoteMaps remote = client.ComputeMaps(Builtin("polygon"), params, true, nullptr);
  ASSERT_TRUE(remote.maps.has_value());
  auto sampled = std::make_shared<const SampledContour>(Contour::Make(BuiltinObject("polygon")), params);
  FullMaps offline;
  ComputeFullMaps(GraspModel(sampled, params), kMaxFullK, 2, StopCondition(), nullptr, offline);
  EXPECT_TRUE(*remote.maps == offline);
}

TEST(ServiceTest, SigtermDrainsAndExitsCleanly) {
  TempDir dir;
  ServerProcess server(dir.path() / "cache");
  const int status = server.Stop(SIGTERM);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace microdex
