// microdex_load_bench: throughput and latency of cache-hit plans (issue 5). Starts
// its own microdex-server on 127.0.0.1 (or uses --server ADDR), computes the maps of
// the built-in objects once, then runs N concurrent callers, each on its own
// connection, planning the objects' default rotations for a fixed time. With
// --map-callers M, M more callers ask meanwhile for maps that are never cached (the
// disk at ever new steps), so the latency of cached plans under map computations
// shows; --map-workers W is passed to the server (W = --workers is the baseline in
// which computations may take every worker).
//
//   microdex_load_bench [--callers 16] [--seconds 10] [--objects polygon,arbitrary]
//                       [--server 127.0.0.1:50051] [--workers N] [--map-callers M]
//                       [--map-workers W]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "microdex/v1/microdex.grpc.pb.h"
#include "tests/integration/server_process.h"

namespace microdex {
namespace {

struct Options {
  int callers = 16;
  double seconds = 10;
  std::vector<std::string> objects = {"polygon", "arbitrary"};
  std::string server;
  std::string workers;
  int map_callers = 0;
  std::string map_workers;
};

Options Parse(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
    const std::string value = argv[++i];
    if (flag == "--callers") {
      options.callers = std::stoi(value);
    } else if (flag == "--seconds") {
      options.seconds = std::stod(value);
    } else if (flag == "--server") {
      options.server = value;
    } else if (flag == "--workers") {
      options.workers = value;
    } else if (flag == "--map-callers") {
      options.map_callers = std::stoi(value);
    } else if (flag == "--map-workers") {
      options.map_workers = value;
    } else if (flag == "--objects") {
      options.objects.clear();
      std::istringstream list(value);
      for (std::string name; std::getline(list, name, ',');) options.objects.push_back(name);
    } else {
      throw std::invalid_argument("unknown flag " + flag);
    }
  }
  if (options.callers < 1 || !(options.seconds > 0) || options.objects.empty()) {
    throw std::invalid_argument("--callers, --seconds and --objects must be positive");
  }
  return options;
}

v1::PlanRequest RequestFor(const std::string& object) {
  v1::PlanRequest request;
  request.mutable_object()->set_builtin(object);
  return request;
}

// A stub on a connection of its own (no subchannel sharing between callers).
std::unique_ptr<v1::Planner::Stub> OwnStub(const std::string& address) {
  grpc::ChannelArguments args;
  args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
  return v1::Planner::NewStub(
      grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args));
}

double Percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const size_t index = std::min(sorted.size() - 1, static_cast<size_t>(q * sorted.size()));
  return sorted[index];
}

int Run(const Options& options) {
  std::optional<testing::TempDir> dir;
  std::unique_ptr<testing::ServerProcess> server;
  std::string address = options.server;
  if (address.empty()) {
    dir.emplace();
    std::vector<std::string> args;
    if (!options.workers.empty()) args.insert(args.end(), {"--workers", options.workers});
    if (!options.map_workers.empty()) args.insert(args.end(), {"--map-workers", options.map_workers});
    server = std::make_unique<testing::ServerProcess>(dir->path() / "cache", args);
    address = server->address();
  }
  std::cout << "server " << address << ", " << options.callers << " callers, " << options.seconds
            << " s, objects:";
  for (const std::string& name : options.objects) std::cout << " " << name;
  std::cout << std::endl;

  const auto warm = OwnStub(address);
  for (const std::string& name : options.objects) {
    grpc::ClientContext context;
    v1::PlanReply reply;
    const grpc::Status status = warm->Plan(&context, RequestFor(name), &reply);
    if (!status.ok()) {
      std::cerr << "warm-up plan of " << name << " failed: " << status.error_message() << "\n";
      return 1;
    }
    std::cout << "warm-up " << name << ": maps " << reply.cache_tier() << ", plan "
              << reply.plan().cost_um() << " um, " << reply.plan().steps_size() << " steps"
              << std::endl;
  }

  std::atomic<std::uint64_t> errors{0}, misses{0};
  std::vector<std::vector<double>> latencies(options.callers);
  const auto start = std::chrono::steady_clock::now();
  const auto end = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(options.seconds));
  std::vector<std::thread> callers;
  std::atomic<int> maps_computed{0};
  for (int m = 0; m < options.map_callers; ++m) {
    callers.emplace_back([&, m] {
      const auto stub = OwnStub(address);
      for (int i = 0; std::chrono::steady_clock::now() < end; ++i) {
        v1::MapsRequest request;
        request.mutable_object()->set_builtin("disk");
        request.mutable_params()->set_step_um(0.3 + 0.001 * (m + options.map_callers * i));
        grpc::ClientContext context;
        context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(600));
        auto reader = stub->ComputeMaps(&context, request);
        v1::MapsEvent event;
        while (reader->Read(&event)) {
          if (std::chrono::steady_clock::now() >= end) context.TryCancel();
        }
        if (reader->Finish().ok()) ++maps_computed;
      }
    });
  }
  for (int c = 0; c < options.callers; ++c) {
    callers.emplace_back([&, c] {
      const auto stub = OwnStub(address);
      std::vector<v1::PlanRequest> requests;
      for (const std::string& name : options.objects) requests.push_back(RequestFor(name));
      for (size_t i = c; std::chrono::steady_clock::now() < end; ++i) {
        grpc::ClientContext context;
        context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
        v1::PlanReply reply;
        const auto sent = std::chrono::steady_clock::now();
        const grpc::Status status = stub->Plan(&context, requests[i % requests.size()], &reply);
        latencies[c].push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sent).count());
        if (!status.ok()) ++errors;
        if (status.ok() && reply.cache_tier() != "memory") ++misses;
      }
    });
  }
  for (std::thread& thread : callers) thread.join();
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.map_callers > 0) std::printf("uncached maps completed meanwhile: %d\n", maps_computed.load());
  std::vector<double> all;
  for (const auto& list : latencies) all.insert(all.end(), list.begin(), list.end());
  std::sort(all.begin(), all.end());
  std::printf("plans %zu in %.2f s: %.0f plans/s; errors %llu; not from memory %llu\n", all.size(),
              elapsed, all.size() / elapsed, static_cast<unsigned long long>(errors.load()),
              static_cast<unsigned long long>(misses.load()));
  std::printf("latency ms: p50 %.2f  p90 %.2f  p99 %.2f  max %.2f\n", Percentile(all, 0.50),
              Percentile(all, 0.90), Percentile(all, 0.99), all.empty() ? 0.0 : all.back());
  if (server != nullptr) {
    std::printf("server: memory hits %.0f, map computations %.0f\n",
                server->Metric("microdex_cache_hits_total", {{"tier", "memory"}}),
                server->Metric("microdex_map_computations_total"));
  }
  return errors.load() == 0 ? 0 : 1;
}

}  // namespace
}  // namespace microdex

int main(int argc, char** argv) {
  try {
    return microdex::Run(microdex::Parse(argc, argv));
  } catch (const std::exception& e) {
    std::cerr << "microdex_load_bench: error: " << e.what() << "\n";
    return 2;
  }
}
