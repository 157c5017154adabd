// microdex_soak --minutes N: drives a real microdex-server with a disk map store, one
// with the shared Redis store and a real microdex-device over DDS with mixed traffic
// (plans, maps, studies, executions, cancellations, cache evictions) while it injects
// faults (kill -9 of each server, of Redis and of the daemon, a stalled Redis,
// corrupted and swapped entries on disk and in Redis, a full disk), and checks
// throughout: every answer equals the offline answer or is a clean error, resident
// memory and open descriptors stay bounded, nothing corrupt is served, and the stage
// never moves without a goal after a fault. Prints the figures; exits 1 on any
// violation. Everything stays on 127.0.0.1 and a DDS domain of its own.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "client/lib/remote_client.h"
#include "planner/io/builtin_objects.h"
#include "proto/convert.h"
#include "proto/status_code.h"
#include "tests/integration/server_process.h"
#include "tests/integration/soak_oracle.h"
#include "tests/integration/soak_rig.h"

namespace microdex::soak {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// Bounds checked on every sample: the server's deployment limit (deploy/README.md)
// and a descriptor count far above what a server with a few clients holds.
constexpr std::uint64_t kMaxServerRssBytes = std::uint64_t{1536} << 20;
constexpr std::uint64_t kMaxDeviceRssBytes = std::uint64_t{1024} << 20;
constexpr int kMaxFds = 1024;
// A call that has not returned after this long has hung (every call is bounded).
constexpr auto kHungCall = 300s;

// What the soak counted; every method is thread-safe.
class Tally {
 public:
  void Ok(const std::string& kind) { Add(ok_, kind); }
  void Error(const std::string& kind, grpc::StatusCode code) {
    Add(errors_, kind + " " + StatusCodeName(code));
  }
  void Fault(const std::string& kind, bool injected) { Add(injected ? faults_ : skipped_, kind); }
  void Violation(const std::string& what) {
    std::lock_guard lock(mutex_);
    std::cerr << "microdex_soak: VIOLATION: " << what << std::endl;
    violations_.push_back(what);
  }
  void Sample(const std::vector<std::pair<std::string, Usage>>& usages) {
    for (const auto& [name, usage] : usages) {
      {
        std::lock_guard lock(mutex_);
        Usage& peak = peaks_[name];
        peak.rss_bytes = std::max(peak.rss_bytes, usage.rss_bytes);
        peak.fds = std::max(peak.fds, usage.fds);
      }
      const std::uint64_t rss_bound = name == "device" ? kMaxDeviceRssBytes : kMaxServerRssBytes;
      if (usage.rss_bytes > rss_bound || usage.fds > kMaxFds) {
        Violation(name + " holds " + std::to_string(usage.rss_bytes >> 20) + " MiB and " +
                  std::to_string(usage.fds) + " descriptors");
      }
    }
  }
  std::size_t violations() const {
    std::lock_guard lock(mutex_);
    return violations_.size();
  }
  /// One line of the totals so far, for a long run's progress.
  std::string Totals() const {
    std::lock_guard lock(mutex_);
    const auto sum = [](const std::map<std::string, long>& counts) {
      long total = 0;
      for (const auto& [kind, n] : counts) total += n;
      return std::to_string(total);
    };
    return sum(ok_) + " answers, " + sum(errors_) + " clean errors, " + sum(faults_) +
           " faults, " + std::to_string(violations_.size()) + " violations";
  }
  void Print(std::ostream& out) const {
    std::lock_guard lock(mutex_);
    const auto print = [&out](const char* title, const std::map<std::string, long>& counts) {
      long total = 0;
      for (const auto& [kind, n] : counts) total += n;
      out << title << ": " << total << "\n";
      for (const auto& [kind, n] : counts) out << "  " << kind << " " << n << "\n";
    };
    print("answers equal to the offline ones", ok_);
    print("clean errors, by call and code", errors_);
    print("faults injected", faults_);
    print("faults skipped (nothing to damage yet)", skipped_);
    out << "peak resident memory and descriptors:\n";
    for (const auto& [name, peak] : peaks_) {
      out << "  " << name << " " << (peak.rss_bytes >> 20) << " MiB, " << peak.fds << " fds\n";
    }
    out << "violations: " << violations_.size() << "\n";
    for (const std::string& v : violations_) out << "  " << v << "\n";
  }

 private:
  void Add(std::map<std::string, long>& counts, const std::string& kind) {
    std::lock_guard lock(mutex_);
    ++counts[kind];
  }
  mutable std::mutex mutex_;
  std::map<std::string, long> ok_, errors_, faults_, skipped_;
  std::map<std::string, Usage> peaks_;
  std::vector<std::string> violations_;
};

// The codes a server may answer under faults: it was down, its queue full, the
// caller's deadline or cancellation, or the device absent or not ready.
bool IsCleanError(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::UNAVAILABLE:
    case grpc::StatusCode::DEADLINE_EXCEEDED:
    case grpc::StatusCode::CANCELLED:
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
    case grpc::StatusCode::ABORTED:
    case grpc::StatusCode::FAILED_PRECONDITION:
      return true;
    default:
      return false;
  }
}

// The stage, taken in turn by executions and by the checks that it stays still. A
// check waiting goes first: a plain mutex let the execution thread, which takes it
// again right after releasing it, starve the checks and with them the fault schedule.
class StageTurn {
 public:
  void LockForExecution() {
    std::unique_lock lock(mutex_);
    released_.wait(lock, [this] { return !held_ && checks_waiting_ == 0; });
    held_ = true;
  }
  void LockForCheck() {
    std::unique_lock lock(mutex_);
    ++checks_waiting_;
    released_.wait(lock, [this] { return !held_; });
    --checks_waiting_;
    held_ = true;
  }
  void Unlock() {
    {
      std::lock_guard lock(mutex_);
      held_ = false;
    }
    released_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable released_;
  bool held_ = false;
  int checks_waiting_ = 0;
};

// Holds the stage's turn for one scope.
class StageHeld {
 public:
  StageHeld(StageTurn& turn, bool check) : turn_(turn) {
    if (check) {
      turn.LockForCheck();
    } else {
      turn.LockForExecution();
    }
  }
  ~StageHeld() { turn_.Unlock(); }
  StageHeld(const StageHeld&) = delete;
  StageHeld& operator=(const StageHeld&) = delete;

 private:
  StageTurn& turn_;
};

struct Shared {
  SoakRig& rig;
  const std::vector<SoakProblem>& problems;
  const SoakStudy& study;
  Tally& tally;
  std::atomic<bool> stop{false};
  StageTurn stage;  // held by an execution, and by a check that the stage stays still
};

// One plan through the raw stub with `timeout`; compares it with the offline plan.
void PlanCall(Shared& s, const client::RemoteClient& client, const SoakProblem& problem,
              std::chrono::milliseconds timeout, const std::string& kind) {
  grpc::ClientContext context;
  client.Prepare(context, timeout);
  v1::PlanReply reply;
  client::ThrowIfFailed(client.stub().Plan(
      &context, client::PlanRequestMessage(problem.object, problem.params, problem.request), &reply));
  v1::Plan plan = reply.plan();
  plan.clear_seconds();
  if (plan.SerializeAsString() != problem.plan.SerializeAsString()) {
    s.tally.Violation(kind + " of " + problem.name + " differs from the offline plan: " +
                      plan.ShortDebugString().substr(0, 300));
    return;
  }
  s.tally.Ok(kind);
}

// The calls other than executions, on either server, until stop.
void Traffic(Shared& s, std::uint64_t seed, std::atomic<std::int64_t>& beat) {
  std::mt19937_64 random(seed);
  while (!s.stop) {
    beat = Clock::now().time_since_epoch().count();
    const Tier tier = random() % 2 ? Tier::kDisk : Tier::kRedis;
    const std::shared_ptr<const client::RemoteClient> client = s.rig.Client(tier);
    if (!client) {
      std::this_thread::sleep_for(100ms);
      continue;
    }
    const SoakProblem& problem = s.problems[random() % s.problems.size()];
    const int pick = static_cast<int>(random() % 100);
    std::string kind = tier == Tier::kDisk ? "disk " : "redis ";
    try {
      if (pick < 45) {
        kind += "plan";
        PlanCall(s, *client, problem, 120s, kind);
      } else if (pick < 65) {
        kind += "maps";
        const client::RemoteMaps maps = client->ComputeMaps(problem.object, problem.params, true, nullptr);
        if (!maps.maps || !(*maps.maps == problem.maps)) {
          s.tally.Violation(kind + " of " + problem.name + " differ from the offline maps");
        } else {
          s.tally.Ok(kind);
        }
      } else if (pick < 72) {
        kind += "study";
        const client::RemoteExperiment study = client->RunExperiment(s.study.spec, nullptr);
        if (WithoutTiming(nlohmann::json::parse(study.report_json)) != s.study.report) {
          s.tally.Violation(kind + " differs from the offline study");
        } else {
          s.tally.Ok(kind);
        }
      } else if (pick < 87) {
        // A caller that gives up: a deadline of 1 to 200 ms (an uncached plan needs
        // its maps first, which takes longer).
        kind += "plan cancelled by its deadline";
        PlanCall(s, *client, problem, std::chrono::milliseconds(1 + random() % 200), kind);
      } else {
        kind += "evict memory";
        grpc::ClientContext context;
        client->Prepare(context, 30s);
        v1::EvictCacheRequest request;  // every entry, from memory only: the stores answer next
        v1::EvictCacheReply reply;
        client::ThrowIfFailed(client->stub().EvictCache(&context, request, &reply));
        s.tally.Ok(kind);
      }
    } catch (const client::RemoteError& e) {
      s.tally.Error(kind, e.code());
      if (!IsCleanError(e.code())) s.tally.Violation(kind + ": " + e.what());
    } catch (const std::exception& e) {
      s.tally.Violation(kind + " of " + problem.name + ": " + e.what());
    }
  }
}

// Home, a new scene, then one execution of the arbitrary object's plan, open loop
// (one in four cancelled once its goal executes), until stop.
void Executions(Shared& s, std::uint64_t seed, std::atomic<std::int64_t>& beat) {
  std::mt19937_64 random(seed);
  v1::ExecuteRequest request;
  request.mutable_plan()->mutable_object()->set_builtin("arbitrary");
  request.mutable_plan()->set_rotation_deg(BuiltinDefaultRotationDeg("arbitrary"));
  request.set_mode(v1::EXECUTION_MODE_OPEN_LOOP);
  request.set_finger_speed_um_per_s(150);
  while (!s.stop) {
    beat = Clock::now().time_since_epoch().count();
    const std::shared_ptr<const client::RemoteClient> client = s.rig.Client(Tier::kDisk);
    if (!client) {
      std::this_thread::sleep_for(100ms);
      continue;
    }
    const StageHeld stage(s.stage, false);
    std::string kind = "home";
    try {
      if (client->Home(v1::HomeRequest()).state() != v1::GOAL_STATE_SUCCEEDED) {
        s.tally.Error(kind, grpc::StatusCode::ABORTED);
        continue;
      }
      kind = "reset scene";
      if (client->ResetScene(v1::ResetSceneRequest()).state() != v1::GOAL_STATE_SUCCEEDED) {
        s.tally.Error(kind, grpc::StatusCode::ABORTED);
        continue;
      }
      if (random() % 4 == 0) {
        kind = "execute cancelled";
        grpc::ClientContext context;
        client->Prepare(context);
        auto reader = client->device_stub().Execute(&context, request);
        v1::ExecuteEvent event;
        while (reader->Read(&event)) {
          if (event.has_goal() && event.goal().state() == v1::GOAL_STATE_EXECUTING) break;
        }
        context.TryCancel();
        while (reader->Read(&event)) {
        }
        const grpc::Status status = reader->Finish();
        if (status.error_code() != grpc::StatusCode::CANCELLED) client::ThrowIfFailed(status);
        s.tally.Ok(kind);
        continue;
      }
      kind = "execute";
      const v1::ExecuteResult result = client->Execute(request, nullptr);
      if (!result.completed()) {
        s.tally.Error(kind + " (not completed)", grpc::StatusCode::ABORTED);
      } else if (std::abs(result.tracked_final_deg() - result.planned_reached_deg()) > 2.0) {
        s.tally.Violation("an execution tracked " + std::to_string(result.tracked_final_deg()) +
                          " degrees for a plan reaching " + std::to_string(result.planned_reached_deg()));
      } else {
        s.tally.Ok(kind);
      }
    } catch (const client::RemoteError& e) {
      s.tally.Error(kind, e.code());
      if (!IsCleanError(e.code())) s.tally.Violation(kind + ": " + e.what());
    } catch (const std::exception& e) {
      s.tally.Violation(kind + ": " + e.what());
    }
  }
}

double MaxDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() != b.size() || a.empty()) return INFINITY;
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, Norm(a[i] - b[i]));
  return d;
}

// After `fault`, with no execution running: the fingers stay exactly where they are
// for 2 s (no goal of before the fault is carried out).
void CheckStageStill(Shared& s, const std::string& fault) {
  const StageHeld stage(s.stage, true);
  std::this_thread::sleep_for(1s);  // past the link timeout of an aborted goal
  const std::vector<Vec2> before = s.rig.FreshFingers();
  std::this_thread::sleep_for(2s);
  const double moved = MaxDistance(before, s.rig.FreshFingers());
  if (moved != 0.0) {
    s.tally.Violation("the stage moved by " + std::to_string(moved) + " um with no goal after " + fault);
  }
}

// Every problem once more on both servers, after the last fault: the system must
// have recovered by itself and answer each exactly.
void FinalPass(Shared& s) {
  for (const Tier tier : {Tier::kDisk, Tier::kRedis}) {
    const std::shared_ptr<const client::RemoteClient> client = s.rig.Client(tier);
    for (const SoakProblem& problem : s.problems) {
      const std::string kind = std::string(tier == Tier::kDisk ? "disk" : "redis") + " final plan";
      try {
        PlanCall(s, *client, problem, 300s, kind);
      } catch (const std::exception& e) {
        s.tally.Violation(kind + " of " + problem.name + " after the faults: " + e.what());
      }
    }
  }
}

struct Options {
  double minutes = 2;
  std::uint64_t seed = 1;
  double fault_every_s = 3;
};

Options ParseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument("usage: microdex_soak [--minutes N] [--seed S] [--fault-every-s X]");
    const std::string value = argv[++i];
    if (flag == "--minutes") {
      o.minutes = std::stod(value);
    } else if (flag == "--seed") {
      o.seed = std::stoull(value);
    } else if (flag == "--fault-every-s") {
      o.fault_every_s = std::stod(value);
    } else {
      throw std::invalid_argument("unknown flag " + flag);
    }
  }
  if (!(o.minutes > 0) || !(o.fault_every_s > 0)) throw std::invalid_argument("--minutes and --fault-every-s must be positive");
  return o;
}

int Run(const Options& o) {
  std::cout << "microdex_soak: computing the offline answers" << std::endl;
  const std::vector<SoakProblem> problems = MakeSoakProblems();
  const SoakStudy study = MakeSoakStudy();
  testing::TempDir dir;
  SoakRig rig(dir.path(), 32);
  Tally tally;
  Shared s{rig, problems, study, tally};
  std::cout << "microdex_soak: " << o.minutes << " minutes, seed " << o.seed << ", a fault every "
            << o.fault_every_s << " s, DDS domain " << rig.domain() << ", full disk "
            << (rig.full_disk() ? "on a 32 MiB tmpfs" : "not injected (no tmpfs could be mounted)")
            << std::endl;

  std::atomic<std::int64_t> beats[3];
  for (auto& beat : beats) beat = Clock::now().time_since_epoch().count();
  std::vector<std::thread> threads;
  threads.emplace_back(Traffic, std::ref(s), o.seed * 3 + 1, std::ref(beats[0]));
  threads.emplace_back(Traffic, std::ref(s), o.seed * 3 + 2, std::ref(beats[1]));
  threads.emplace_back(Executions, std::ref(s), o.seed * 3 + 3, std::ref(beats[2]));

  std::mt19937_64 random(o.seed);
  const std::vector<std::string> faults = {
      "kill -9 disk server", "redis killed",       "disk entry corrupted", "daemon killed",
      "redis stalled",       "redis entry corrupted", "kill -9 redis server", "disk entries swapped",
      "disk full",           "redis entries swapped"};
  const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                    std::chrono::duration<double>(o.minutes * 60));
  Clock::time_point next_fault = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                    std::chrono::duration<double>(o.fault_every_s));
  std::size_t fault = 0;
  Clock::time_point next_progress = Clock::now() + 5min;
  while (Clock::now() < end) {
    std::this_thread::sleep_for(1s);
    if (Clock::now() >= next_progress) {
      std::cout << "microdex_soak: so far " << tally.Totals() << std::endl;
      next_progress += 5min;
    }
    tally.Sample(rig.Usages());
    for (const auto& beat : beats) {
      if (Clock::now().time_since_epoch().count() - beat > std::chrono::nanoseconds(kHungCall).count()) {
        tally.Violation("a call has not returned for 5 minutes");
        tally.Print(std::cout);
        std::_Exit(1);  // the hung thread cannot be joined
      }
    }
    if (Clock::now() < next_fault) continue;
    const std::string& name = faults[fault++ % faults.size()];
    bool injected = true;
    try {
      if (name == "kill -9 disk server") {
        rig.KillServer(Tier::kDisk);
        CheckStageStill(s, name);
      } else if (name == "kill -9 redis server") {
        rig.KillServer(Tier::kRedis);
      } else if (name == "redis killed") {
        rig.KillRedis();
      } else if (name == "redis stalled") {
        rig.StallRedis(3);
      } else if (name == "daemon killed") {
        rig.KillDevice();
        CheckStageStill(s, name);
      } else if (name == "disk entry corrupted") {
        injected = rig.CorruptDiskEntry(random);
      } else if (name == "disk entries swapped") {
        injected = rig.SwapDiskEntries(random);
      } else if (name == "redis entry corrupted") {
        injected = rig.CorruptRedisEntry(random);
      } else if (name == "redis entries swapped") {
        injected = rig.SwapRedisEntries(random);
      } else if (name == "disk full") {
        injected = rig.FillDisk(3);
      }
    } catch (const std::exception& e) {
      tally.Violation("the fault '" + name + "' could not be injected or recovered from: " + e.what());
    }
    tally.Fault(name, injected);
    next_fault = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(o.fault_every_s));
  }
  s.stop = true;
  for (std::thread& t : threads) t.join();
  FinalPass(s);
  tally.Sample(rig.Usages());
  tally.Print(std::cout);
  return tally.violations() == 0 ? 0 : 1;
}

}  // namespace
}  // namespace microdex::soak

int main(int argc, char** argv) {
  try {
    return microdex::soak::Run(microdex::soak::ParseOptions(argc, argv));
  } catch (const std::exception& e) {
    std::cerr << "microdex_soak: " << e.what() << std::endl;
    return 1;
  }
}
