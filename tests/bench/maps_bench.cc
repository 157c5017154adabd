// Benchmarks of the map kernels (ARCHITECTURE.md, "Performance"): nanoseconds per
// membership test for the fast kernels against GLPK on the same contact sets, and the
// wall time and memory of ComputeFullMaps. Run: see tests/bench/README.md.

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "planner/contact/grasp_model.h"
#include "planner/io/builtin_objects.h"
#include "planner/maps/full_maps.h"
#include "planner/maps/map_sizes.h"
#include "planner/maps/pair_tests.h"
#include "tests/bench/bench_clock.h"
#include "tests/support/glpk_reference.h"
#include "tests/support/random_contacts.h"

namespace microdex::test {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kPoolSize = 4096;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

double CpuSeconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// CPU nanoseconds of this thread per call of `op(i)` over the pool: the best of 3
// rounds, each repeating the pool for at least `min_seconds`. CPU time rather than wall
// time, so that other work on a shared machine does not count.
double NanosecondsPerCall(const std::function<void(int)>& op, double min_seconds) {
  double best = 1e300;
  for (int round = 0; round < 3; ++round) {
    long calls = 0;
    const double start = CpuSeconds(CLOCK_THREAD_CPUTIME_ID);
    double elapsed = 0;
    do {
      for (int i = 0; i < kPoolSize; ++i) op(i);
      calls += kPoolSize;
      elapsed = CpuSeconds(CLOCK_THREAD_CPUTIME_ID) - start;
    } while (elapsed < min_seconds);
    best = std::min(best, 1e9 * elapsed / calls);
  }
  return best;
}


// A fixed pool of admissible triples {a, b, c} with what the map passes precompute per
// pair {a, b}: the cone cut by G(a) and G(b), and the cone cut by their edges.
struct TriplePool {
  std::vector<std::array<int, 3>> triples;
  std::vector<PolarCone> pair_cones;
  std::vector<PolarCone> pair_edge_cones;
  std::vector<Vec3> removal_q;                     // D_3 removing c: -w_ext - u_c - apex(a, b)
  std::vector<std::vector<Vec3>> generators;       // G({a, b, c}) for GLPK
  std::vector<std::vector<ContactWrenches>> rest;  // K_a, K_b for GLPK
  std::vector<Vec3> removal_q_lp;                  // -w_ext - u_c (GLPK keeps the bounds on b)
};

TriplePool MakePool(const GraspModel& model, const LpGraspReference& reference) {
  std::mt19937_64 rng(5);
  TriplePool pool;
  while (static_cast<int>(pool.triples.size()) < kPoolSize) {
    const std::vector<int> set = RandomAdmissibleSet(model, 3, rng);
    if (set.empty()) continue;
    const std::array<int, 3> t{set[0], set[1], set[2]};
    pool.triples.push_back(t);
    PolarCone cone, edges;
    model.CutGenerators(cone, t[0]);
    model.CutGenerators(cone, t[1]);
    model.CutEdges(edges, t[0]);
    model.CutEdges(edges, t[1]);
    pool.pair_cones.push_back(cone);
    pool.pair_edge_cones.push_back(edges);
    const std::array<int, 2> ab{t[0], t[1]};
    const Vec3 q = -model.external_wrench() - model.wrenches(t[2]).pull_off;
    pool.removal_q.push_back(q - model.PullOffSum(ab));
    pool.removal_q_lp.push_back(q);
    pool.generators.push_back(reference.Generators(set));
    pool.rest.push_back(reference.Contacts(ab, true));
  }
  return pool;
}

void PrintRow(const char* what, double kernel_ns, double glpk_ns) {
  std::printf("  %-44s %10.1f ns %12.0f ns %9.0fx\n", what, kernel_ns, glpk_ns,
              glpk_ns / kernel_ns);
}

void BenchKernels(const char* label, const ModelParams& params) {
  const auto model = std::make_shared<const GraspModel>(
      std::make_shared<const SampledContour>(Contour::Make(BuiltinObject("arbitrary")), params),
      params);
  const LpGraspReference reference(*model);
  const TriplePool pool = MakePool(*model, reference);
  std::printf(
      "\n(a) membership tests on `arbitrary`, %s (S = %d, mu = %g, pull_off = %g uN), "
      "pool of %d admissible triples\n",
      label, model->samples(), params.mu, params.pull_off_uN, kPoolSize);
  std::printf("  %-44s %13s %15s %10s\n", "test (CPU ns per call)", "fast kernel", "GLPK",
              "speed-up");

  long disagreements = 0;
  for (int i = 0; i < kPoolSize; ++i) {
    const bool strict = pool.pair_cones[i].IsZeroWith(model->UnitGenerators(pool.triples[i][2]));
    disagreements += strict != LpOriginInterior(pool.generators[i]);
    disagreements += pool.pair_edge_cones[i].ConeContains(pool.removal_q[i]) !=
                     (LpWrenchResidual(pool.rest[i], pool.removal_q_lp[i]) <= kMembershipTolerance);
  }

  const double strict = NanosecondsPerCall(
      [&](int i) {
        benchmark::DoNotOptimize(
            pool.pair_cones[i].IsZeroWith(model->UnitGenerators(pool.triples[i][2])));
      },
      0.2);
  const double strict_lp = NanosecondsPerCall(
      [&](int i) { benchmark::DoNotOptimize(LpOriginInterior(pool.generators[i])); }, 0.5);
  PrintRow("strict test, pair cone given (IsZeroWith)", strict, strict_lp);

  const double member = NanosecondsPerCall(
      [&](int i) {
        benchmark::DoNotOptimize(pool.pair_edge_cones[i].ConeContains(pool.removal_q[i]));
      },
      0.2);
  const double member_lp = NanosecondsPerCall(
      [&](int i) {
        benchmark::DoNotOptimize(LpWrenchResidual(pool.rest[i], pool.removal_q_lp[i]));
      },
      0.5);
  PrintRow("D_3 membership, pair edge cone given", member, member_lp);

  const double in_m = NanosecondsPerCall(
      [&](int i) { benchmark::DoNotOptimize(model->InM(pool.triples[i])); }, 0.2);
  const double in_m_lp = NanosecondsPerCall(
      [&](int i) { benchmark::DoNotOptimize(reference.InM(pool.triples[i])); }, 0.5);
  PrintRow("GraspModel::InM (k = 3)", in_m, in_m_lp);

  const double in_d = NanosecondsPerCall(
      [&](int i) { benchmark::DoNotOptimize(model->InD(pool.triples[i], 2)); }, 0.2);
  const double in_d_lp = NanosecondsPerCall(
      [&](int i) { benchmark::DoNotOptimize(reference.InD(pool.triples[i], 2)); }, 0.5);
  PrintRow("GraspModel::InD (k = 3, removing one member)", in_d, in_d_lp);
  std::printf("  kernel vs GLPK disagreements on the pool (not skipping boundaries): %ld of %d\n",
              disagreements, 2 * kPoolSize);
}

// The strict triple tests that ComputeFullMaps makes (TriplePass in map_passes.cc):
// triples {a, x, c}, a < x < c, admissible with no pair in M_2 (the others are in M_3
// by monotonicity). The pool takes windows of kWindow consecutive tests in the pass's
// order (task x, then c, then a) from random tasks, each task with its pairs {a, x}
// prepared as the pass prepares them, so that memory is touched as in the pass.
struct MapPathPool {
  static constexpr int kWindow = 256;
  long long tests_in_maps = 0;   // strict triple tests of one full map run
  long long pairs_prepared = 0;  // StrictPairTest::Reset calls of that run
  std::vector<std::vector<internal::StrictPairTest>> tasks;  // per window, by a
  std::vector<int> window;                                   // per test
  std::vector<std::array<int, 3>> triples;
  std::vector<std::vector<Vec3>> generators;  // G({a, x, c}) for GLPK
};

MapPathPool MakeMapPathPool(const GraspModel& model, const LpGraspReference& reference) {
  const int n = model.samples();
  // ok: admissible pair; open: admissible and not in M_2 (as the pass reads M_2).
  std::vector<char> ok(n * n), open(n * n);
  for (int b = 0; b < n; ++b) {
    for (int a = 0; a < b; ++a) {
      const int pair[] = {a, b};
      ok[a * n + b] = model.IsAdmissibleSet(pair);
      open[a * n + b] = ok[a * n + b] && !model.InM(pair);
    }
  }
  MapPathPool pool;
  std::vector<std::vector<std::array<int, 3>>> by_task(n);
  for (int x = 1; x < n; ++x) {
    for (int a = 0; a < x; ++a) pool.pairs_prepared += open[a * n + x];
    for (int c = x + 1; c < n; ++c) {
      if (!open[x * n + c]) continue;
      for (int a = 0; a < x; ++a) {
        if (open[a * n + x] && open[a * n + c]) by_task[x].push_back({a, x, c});
      }
    }
    pool.tests_in_maps += by_task[x].size();
  }
  if (pool.tests_in_maps == 0) return pool;
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> pick_task(1, n - 1);
  while (static_cast<int>(pool.triples.size()) < kPoolSize) {
    const int x = pick_task(rng);
    const auto& tests = by_task[x];
    if (tests.empty()) continue;
    const int start = std::uniform_int_distribution<int>(
        0, std::max<int>(0, static_cast<int>(tests.size()) - MapPathPool::kWindow))(rng);
    auto& pairs = pool.tasks.emplace_back(n);
    for (int a = 0; a < x; ++a) {
      if (open[a * n + x]) pairs[a].Reset(model, a, x);
    }
    const int end = std::min<int>(start + MapPathPool::kWindow, static_cast<int>(tests.size()));
    for (int i = start; i < end && static_cast<int>(pool.triples.size()) < kPoolSize; ++i) {
      const std::array<int, 3>& t = tests[i];
      pool.window.push_back(static_cast<int>(pool.tasks.size()) - 1);
      pool.triples.push_back(t);
      pool.generators.push_back(reference.Generators(t));
    }
  }
  return pool;
}

// The strict triple test as ComputeFullMaps makes it (StrictPairTest: the pair's
// PolarCone, then IsZeroWith the third contact) against GLPK on the same triples.
void BenchMapPath(const char* label, const ModelParams& params) {
  const auto model = std::make_shared<const GraspModel>(
      std::make_shared<const SampledContour>(Contour::Make(BuiltinObject("arbitrary")), params),
      params);
  const LpGraspReference reference(*model);
  MapPathPool pool = MakeMapPathPool(*model, reference);
  std::printf(
      "\n(a) strict triple tests of the full maps on `arbitrary`, %s (S = %d, pull_off = %g uN, "
      "w_ext = (%g, %g, %g)): %lld tests, %lld pairs prepared\n",
      label, model->samples(), params.pull_off_uN, params.w_ext.x, params.w_ext.y, params.w_ext.z,
      pool.tests_in_maps, pool.pairs_prepared);
  if (pool.tests_in_maps == 0) {
    std::printf("  none: every admissible pair is in M_2, so every admissible triple is in M_3\n");
    return;
  }
  std::printf("  %-44s %13s %15s %10s\n", "test (CPU ns per call)", "map path", "GLPK",
              "speed-up");
  auto map_path = [&](int i) {
    return pool.tasks[pool.window[i]][pool.triples[i][0]].SpansWith(pool.triples[i][2]);
  };
  long disagreements = 0, spanning = 0;
  for (int i = 0; i < kPoolSize; ++i) {
    const bool lp = LpOriginInterior(pool.generators[i]);
    disagreements += map_path(i) != lp;
    spanning += lp;
  }
  const double spans =
      NanosecondsPerCall([&](int i) { benchmark::DoNotOptimize(map_path(i)); }, 0.2);
  const double lp = NanosecondsPerCall(
      [&](int i) { benchmark::DoNotOptimize(LpOriginInterior(pool.generators[i])); }, 0.5);
  PrintRow("StrictPairTest::SpansWith, pair prepared", spans, lp);
  internal::StrictPairTest fresh;
  const double reset = NanosecondsPerCall(
      [&](int i) {
        fresh.Reset(*model, pool.triples[i][0], pool.triples[i][1]);
        benchmark::DoNotOptimize(fresh);
      },
      0.2);
  const double tests_per_pair = static_cast<double>(pool.tests_in_maps) / pool.pairs_prepared;
  const double amortized = spans + reset / tests_per_pair;
  char row[96];
  std::snprintf(row, sizeof row, "with pair preparation (%.0f ns / %.0f tests)", reset,
                tests_per_pair);
  PrintRow(row, amortized, lp);
  std::printf("  %ld of %d pool triples span; map path vs GLPK disagreements: %ld\n", spanning,
              kPoolSize, disagreements);
}

// Kilobytes of a field of /proc/self/status ("VmHWM", "VmRSS").
long StatusKb(const std::string& field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  }
  return -1;
}

// Resets VmHWM to the current RSS (Linux >= 4.0), so that each run reports its own peak.
void ResetPeakRss() { std::ofstream("/proc/self/clear_refs") << "5"; }

void BenchFullMaps(const std::string& object, double pull_off_uN, int target_samples, int threads) {
  ModelParams params = BuiltinScenarioParams(object);
  params.pull_off_uN = pull_off_uN;
  const auto model = ModelWithSamples(BuiltinObject(object), params, target_samples);
  FullMaps maps;
  malloc_trim(0);
  ResetPeakRss();
  const long rss_before_kb = StatusKb("VmRSS");
  const auto start = Clock::now();
  const double cpu_start = CpuSeconds(CLOCK_PROCESS_CPUTIME_ID);
  const MapStatus status = ComputeFullMaps(
      *model, 3, threads, StopCondition(), [](double) {}, maps);
  const double cpu = CpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - cpu_start;
  const double seconds = Seconds(start);
  const long peak_kb = StatusKb("VmHWM");
  const MapSizes sizes = CountSizes(maps);
  std::printf(
      "  %-9s %-10s %5d %6.3f %3d %8.2f %8.2f %9.1f %9.1f %9.1f  %llu %llu %llu %llu%s\n",
      object.c_str(), pull_off_uN > 0 ? "sticky" : "non-sticky", model->samples(),
      model->sampled().step_um(), threads, seconds, cpu, maps.bytes() / 1e6,
      (peak_kb - rss_before_kb) / 1e3, peak_kb / 1e3, static_cast<unsigned long long>(sizes.M[2]),
      static_cast<unsigned long long>(sizes.M[3]), static_cast<unsigned long long>(sizes.D[3]),
      static_cast<unsigned long long>(sizes.I[3]),
      status == MapStatus::kComplete ? "" : "  (stopped)");
}

}  // namespace
}  // namespace microdex::test

// Usage: maps_bench [kernels | maps]   (no argument: both parts)
int main(int argc, char** argv) {
  using namespace microdex;
  using namespace microdex::test;
  const std::string part = argc > 1 ? argv[1] : "";
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // rows appear as they are measured
  std::printf("maps_bench: %u hardware threads, load average %s\n",
              std::thread::hardware_concurrency(), LoadAverage().c_str());
  if (part.empty() || part == "kernels") {
    std::printf(
        "(a) times are CPU time of the calling thread; GLPK builds its LP in every call.\n");
    const ModelParams sticky = BuiltinScenarioParams("arbitrary");
    ModelParams plain = sticky;
    plain.pull_off_uN = 0;
    BenchKernels("sticky (paper params)", sticky);
    BenchKernels("non-sticky", plain);
    ModelParams loaded = sticky;
    loaded.w_ext = {0.05, -0.1, 0.5};
    BenchMapPath("sticky (paper params)", sticky);
    BenchMapPath("sticky with a load", loaded);
    BenchMapPath("non-sticky", plain);
  }
  if (part.empty() || part == "maps") {
    std::printf(
        "\n(b) ComputeFullMaps(max_k = 3): M_1..M_3, D_2, D_3, I_2, I_3; scenario params "
        "of each object (sticky) or with pull_off = 0 (non-sticky)\n");
    std::printf("  %-9s %-10s %5s %6s %3s %8s %8s %9s %9s %9s  %s\n", "object", "fingers", "S",
                "step", "thr", "wall s", "CPU s", "bytes MB", "peak+ MB", "VmHWM MB",
                "|M2| |M3| |D3| |I3|");
    for (int samples : {200, 1000}) {
      for (const char* object : {"arbitrary", "polygon"}) {
        for (double pull_off : {BuiltinScenarioParams(object).pull_off_uN, 0.0}) {
          for (int threads : {1, 2}) BenchFullMaps(object, pull_off, samples, threads);
        }
      }
    }
    std::printf(
        "\nbytes = FullMaps::bytes(); peak+ = VmHWM during the run minus VmRSS before it; "
        "load average now %s\n",
        LoadAverage().c_str());
  }
  std::printf(
      "Targets (ARCHITECTURE.md): >= 300x faster than GLPK per test; full maps at "
      "about 1000 samples <= 10 s on 2 threads and <= 100 MB.\n");
  return 0;
}
