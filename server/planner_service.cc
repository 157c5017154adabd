#include "server/planner_service.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "planner/base/number_text.h"
#include "planner/io/builtin_objects.h"
#include "planner/figures/map_figures.h"
#include "planner/experiment/run_experiment.h"
#include "planner/maps/map_sizes.h"
#include "planner/search/planner.h"
#include "proto/convert.h"
#include "server/call_runner.h"
#include "server/experiment_call.h"
#include "server/map_key.h"

namespace microdex::server {
namespace {

using grpc::Status;
using grpc::StatusCode;

// The size of one chunk of streamed maps (under gRPC's 4 MiB message limit).
constexpr size_t kMapsChunkBytes = size_t{1} << 20;

// The steady-clock time `seconds` from now.
StopCondition::Clock::time_point SecondsFromNow(double seconds) {
  return StopCondition::Clock::now() + std::chrono::duration_cast<StopCondition::Clock::duration>(
                                           std::chrono::duration<double>(seconds));
}

// Why work for the call of `control` stopped early: the client cancelled, its
// deadline passed, or else the server's time limit (`limit`) ran out.
Status StoppedStatus(const CallControl& control, const std::string& limit) {
  if (control.IsCancelled()) return Status(StatusCode::CANCELLED, "the client cancelled the call");
  if (StopCondition::Clock::now() >= control.deadline()) {
    return Status(StatusCode::DEADLINE_EXCEEDED, "the call's deadline passed");
  }
  return Status(StatusCode::RESOURCE_EXHAUSTED, limit);
}

Status MissingMapsStatus(const MapOutcome& outcome) {
  if (outcome.limit_exceeded) return Status(StatusCode::RESOURCE_EXHAUSTED, outcome.error);
  if (outcome.shutting_down) return Status(StatusCode::UNAVAILABLE, outcome.error);
  return Status(StatusCode::INTERNAL, outcome.error);
}

v1::MapsSummary Summarize(const Problem& problem, const MapOutcome& outcome) {
  v1::MapsSummary summary;
  const FullMaps& maps = *outcome.maps;
  const MapSizes sizes = CountSizes(maps);
  summary.set_samples(maps.samples);
  summary.set_step_um(maps.step_um);
  for (int k = 1; k <= maps.max_k; ++k) {
    (*summary.mutable_m())[k] = sizes.M[k];
    (*summary.mutable_i())[k] = sizes.I[k];
    if (k >= 2) (*summary.mutable_d())[k] = sizes.D[k];
  }
  summary.set_seconds(outcome.source == MapSource::kComputed ? outcome.compute_seconds : 0);
  summary.set_map_key(problem.map_key());
  summary.set_cache_tier(std::string(ToString(outcome.source)));
  summary.set_bytes(maps.bytes());
  summary.mutable_warnings()->Add(problem.warnings().begin(), problem.warnings().end());
  return summary;
}


// The status that a job's final `info` stands for (OK for a success).
Status FinalStatus(const v1::JobInfo& info) {
  if (info.state() == v1::JOB_STATE_SUCCEEDED) return Status::OK;
  const int code = info.grpc_code() != 0 ? info.grpc_code() : static_cast<int>(StatusCode::UNKNOWN);
  return Status(static_cast<StatusCode>(code), info.error());
}

// A RunExperiment call following its job: the study's events, progress, then the
// job's outcome as the call's status.
JobWatcher ExperimentWatcher(const std::shared_ptr<StreamCall<v1::ExperimentEvent>>& call) {
  auto last = std::make_shared<v1::JobInfo>();
  return JobWatcher{
      [call] { return call->control()->IsCancelled(); },
      [call, last](const v1::JobEvent& event) {
        if (event.has_study()) call->Send(event.study());
        if (event.has_state()) *last = event.state();
      },
      [progress = ProgressSender(call, "experiment")](const v1::JobEvent& event) {
        progress(event.state().fraction_done());
      },
      [call, last] {
        const Status status = FinalStatus(*last);
        if (status.ok()) {
          call->Finish({}, Status::OK);
        } else {
          call->Fail(status);
        }
      }};
}

// A WatchJob call: every event as it is, ending OK after the final state.
JobWatcher StreamWatcher(const std::shared_ptr<StreamCall<v1::JobEvent>>& call) {
  return JobWatcher{[call] { return call->control()->IsCancelled(); },
                    [call](const v1::JobEvent& event) { call->Send(event); },
                    [call](const v1::JobEvent& event) { call->Progress(event); },
                    [call] { call->Finish({}, Status::OK); }};
}

// The figure that `request` asks for, drawn from the `maps` of `problem`.
v1::MapImage MapImageOf(const Problem& problem, const FullMaps& maps,
                        const v1::MapImageRequest& request) {
  const std::string& name = problem.object_name();
  // A removed sample out of range has no abscissa: D3SliceFigure refuses it, naming it.
  const int removed = request.slice_sample();
  const SampledContour& sampled = problem.sampled();
  const double removed_s_um =
      removed >= 0 && removed < sampled.size() ? sampled.sample(removed).s_um : 0.0;
  const Figure figure =
      request.kind() == v1::MAP_IMAGE_KIND_M2
          ? M2Figure(maps, M2Title(name, problem.params()))
          : D3SliceFigure(maps, nullptr, removed,
                          D3SliceTitle(name, removed_s_um, problem.params()));
  v1::MapImage image;
  image.set_width(figure.width);
  image.set_height(figure.height);
  image.set_png(FigurePng(figure));
  return image;
}

v1::JobEvent TrialEvent(const TrialRecord& record) {
  v1::JobEvent event;
  v1::TrialOutcome* trial = event.mutable_trial();
  trial->set_object(record.object);
  trial->set_condition(ToString(record.condition));
  trial->set_rotation_deg(record.rotation_deg);
  trial->set_trial(record.trial);
  trial->set_status(RecordStatusName(record.status));
  trial->set_cost_um(record.cost_um);
  trial->set_gaiting_steps(record.gaiting_steps);
  return event;
}

// The plans of `spec` in its shard.
int StudyPlans(const ExperimentSpec& spec) {
  const int objects = static_cast<int>(spec.objects.size());
  const int amplitudes = static_cast<int>(spec.rotations_deg.size());
  int units = 0;
  for (int o = 0; o < objects; ++o) {
    for (int a = 0; a < amplitudes; ++a) {
      for (int t = 0; t < spec.trials; ++t) units += InShard(spec.shard, o, a, t, amplitudes, spec.trials);
    }
  }
  return units * static_cast<int>(spec.conditions.size());
}

}  // namespace

PlannerService::PlannerService(const ServerConfig& config, TokenAuth auth, ServiceDeps deps)
    : config_(config), deps_(std::move(deps)), runner_(std::move(auth), *deps_.pool, deps_.recorder) {}

void PlannerService::FetchMaps(const std::shared_ptr<const Problem>& problem,
                               const std::shared_ptr<CallControl>& control,
                               std::function<void(double)> progress, MapsDone done) {
  MapCache::Ticket ticket = MapCache::MakeTicket(
      problem->map_key(), std::move(progress), [done = std::move(done)](const MapOutcome& outcome) {
        done(outcome.maps != nullptr ? Status::OK : MissingMapsStatus(outcome), outcome);
      });
  // When the client goes, its ticket is withdrawn: `done` is not called, and a
  // computation that no request waits for any more stops and frees its worker. (The
  // call itself is finished by its reactor's OnCancel.)
  MapCache* cache = deps_.cache;
  control->OnCancelled([cache, ticket] { cache->Cancel(ticket); });
  const MapCache::EntryInfo info{problem->object_name(), problem->sampled().size()};
  cache->Get(ticket, info, MapsComputation(*problem, config_.map_threads));
}

v1::PlanReply PlannerService::Search(const v1::PlanRequest& request, const Problem& problem,
                                     const MapOutcome& maps, const CallControl& control) const {
  PlanRequest plan_request;
  if (request.has_rotation_deg()) {
    plan_request.rotate_deg = request.rotation_deg();
  } else if (request.object().has_builtin()) {
    plan_request.rotate_deg = BuiltinDefaultRotationDeg(request.object().builtin());
  }
  plan_request.start = StartFromProto(request.start());
  // A request may ask for less than the server's limits (expansions, seconds), never
  // for more; the call's deadline and the client's cancellation stop it too.
  const std::uint64_t max_expansions = config_.limits.max_expansions;
  plan_request.max_expansions = request.max_expansions() > 0
                                    ? std::min<std::uint64_t>(request.max_expansions(), max_expansions)
                                    : max_expansions;
  plan_request.max_search_bytes = kDefaultMaxSearchBytes;  // as offline `plan` and studies
  plan_request.check_gaiting = !request.has_check_gaiting() || request.check_gaiting();
  plan_request.gaiting_clearance_um = request.gaiting_clearance_um();
  double seconds = config_.limits.max_plan_seconds;
  if (request.has_max_seconds()) {
    if (!(request.max_seconds() > 0)) {
      throw std::invalid_argument("max_seconds must be positive, got " +
                                  NumberText(request.max_seconds()));
    }
    seconds = std::min(seconds, request.max_seconds());
  }
  const auto deadline = std::min(control.deadline(), SecondsFromNow(seconds));
  const StopCondition stop(deadline, control.cancelled());
  const std::shared_ptr<const LazyMaps> lazy = problem.Lazy(maps.maps);
  v1::PlanReply reply;
  *reply.mutable_plan() = PlanToProto(PlanRotation(*lazy, problem.hand(), plan_request, stop));
  reply.set_map_key(problem.map_key());
  reply.set_cache_tier(std::string(ToString(maps.source)));
  reply.mutable_warnings()->Add(problem.warnings().begin(), problem.warnings().end());
  return reply;
}

void PlannerService::StartPlan(const v1::PlanRequest& request,
                               const std::shared_ptr<CallControl>& control,
                               std::function<void(double)> progress,
                               const std::function<void(const Status&, const v1::PlanReply&)>& done,
                               double placed_rotation_deg) {
  // Every failure goes to `done`, which answers the call (Plan, PlanStream, Execute).
  std::shared_ptr<const Problem> problem;
  try {
    problem = deps_.problems->Build(request.object(), request.params(), placed_rotation_deg);
  } catch (...) {
    done(StatusFromException(), {});
    return;
  }
  WorkerPool* pool = deps_.pool;
  FetchMaps(problem, control, std::move(progress),
            [this, pool, request, problem, control, done](const Status& status,
                                                          const MapOutcome& outcome) {
              if (!status.ok()) {
                done(status, {});
                return;
              }
              auto search = [this, request, problem, control, done, outcome] {
                v1::PlanReply reply;
                Status result;
                try {
                  reply = Search(request, *problem, outcome, *control);
                } catch (...) {
                  result = StatusFromException();
                }
                done(result, reply);
              };
              // A computed or coalesced request is woken on the computing (background)
              // worker: plan on a request worker.
              if (outcome.source == MapSource::kCoalesced || outcome.source == MapSource::kComputed) {
                pool->Submit(std::move(search));
              } else {
                search();
              }
            });
}

grpc::ServerUnaryReactor* PlannerService::Plan(grpc::CallbackServerContext* context,
                                               const v1::PlanRequest* request,
                                               v1::PlanReply* reply) {
  return runner_.RunUnary(
      context, reply, "Plan",
      [this, request = *request](const std::shared_ptr<UnaryCall<v1::PlanReply>>& call) {
        StartPlan(request, call->control(), nullptr,
                  [call](const Status& status, const v1::PlanReply& answer) {
                    call->Finish(status, answer);
                  });
      });
}

grpc::ServerWriteReactor<v1::PlanEvent>* PlannerService::PlanStream(
    grpc::CallbackServerContext* context, const v1::PlanRequest* request) {
  return runner_.RunStream<v1::PlanEvent>(
      context, "PlanStream",
      [this, request = *request](const std::shared_ptr<StreamCall<v1::PlanEvent>>& call) {
        StartPlan(request, call->control(), ProgressSender(call, "maps"),
                  [call](const Status& status, const v1::PlanReply& answer) {
                    if (!status.ok()) {
                      call->Fail(status);
                      return;
                    }
                    v1::PlanEvent event;
                    *event.mutable_reply() = answer;
                    call->Finish({std::move(event)}, Status::OK);
                  });
      });
}

grpc::ServerWriteReactor<v1::MapsEvent>* PlannerService::ComputeMaps(
    grpc::CallbackServerContext* context, const v1::MapsRequest* request) {
  return runner_.RunStream<v1::MapsEvent>(
      context, "ComputeMaps",
      [this, request = *request](const std::shared_ptr<StreamCall<v1::MapsEvent>>& call) {
        std::shared_ptr<const Problem> problem =
            deps_.problems->Build(request.object(), request.params());
        FetchMaps(problem, call->control(), ProgressSender(call, "maps"),
                  [call, problem, include = request.include_maps()](const Status& status,
                                                                    const MapOutcome& outcome) {
                    if (!status.ok()) {
                      call->Fail(status);
                      return;
                    }
                    // The maps (when asked for) and the summary are the final events:
                    // a progress event still waiting is dropped, not sent after them.
                    std::deque<v1::MapsEvent> events;
                    if (include) {
                      const std::string bytes = SerializeMaps(*outcome.maps);
                      for (size_t at = 0; at < bytes.size(); at += kMapsChunkBytes) {
                        events.emplace_back().set_maps_chunk(bytes.substr(at, kMapsChunkBytes));
                      }
                    }
                    *events.emplace_back().mutable_summary() = Summarize(*problem, outcome);
                    call->Finish(std::move(events), Status::OK);
                  });
      });
}

grpc::ServerUnaryReactor* PlannerService::GetMapImage(grpc::CallbackServerContext* context,
                                                      const v1::MapImageRequest* request,
                                                      v1::MapImage* reply) {
  return runner_.RunUnary(
      context, reply, "GetMapImage",
      [this, request = *request](const std::shared_ptr<UnaryCall<v1::MapImage>>& call) {
        std::shared_ptr<const Problem> problem =
            deps_.problems->Build(request.object(), request.params());
        if (request.kind() != v1::MAP_IMAGE_KIND_M2 &&
            request.kind() != v1::MAP_IMAGE_KIND_D3_SLICE) {
          throw std::invalid_argument("map image kind must be M2 or D3_SLICE, got " +
                                      std::to_string(request.kind()));
        }
        FetchMaps(problem, call->control(), nullptr,
                  [call, problem, request](const Status& status, const MapOutcome& outcome) {
                    if (!status.ok()) {
                      call->Finish(status);
                      return;
                    }
                    // Guarded here too: this may run on the computing worker, after the
                    // task above has returned.
                    RunGuarded(call, [&](const auto& guarded) {
                      guarded->Finish(Status::OK, MapImageOf(*problem, *outcome.maps, request));
                    });
                  });
      });
}

grpc::ServerWriteReactor<v1::ExperimentEvent>* PlannerService::RunExperiment(
    grpc::CallbackServerContext* context, const v1::ExperimentRequest* request) {
  return runner_.RunStream<v1::ExperimentEvent>(
      context, "RunExperiment",
      [this, request = *request](const std::shared_ptr<StreamCall<v1::ExperimentEvent>>& call) {
        v1::JobSpec spec;
        *spec.mutable_study() = request;
        const std::shared_ptr<Job> job = LaunchJob(spec, call->control()->deadline());
        // The study runs as a job (listed, kept, watchable), which this call
        // follows and stops when its caller leaves.
        call->control()->OnCancelled([job] { job->Cancel("the RunExperiment caller left"); });
        job->Watch(ExperimentWatcher(call));
      });
}

grpc::ServerUnaryReactor* PlannerService::RegisterObject(grpc::CallbackServerContext* context,
                                                         const v1::RegisterObjectRequest* request,
                                                         v1::RegisterObjectReply* reply) {
  return runner_.Answer(context, reply, "RegisterObject",
                        [this, shape = request->shape()](v1::RegisterObjectReply& answer) {
                          const std::shared_ptr<const Contour> contour =
                              deps_.problems->Register(ShapeFromProto(shape));
                          answer.set_object_id(ObjectId(*contour));
                          answer.set_name(contour->name());
                          answer.set_points(static_cast<int>(contour->points().size()));
                          answer.set_perimeter_um(contour->perimeter_um());
                          answer.set_area_um2(contour->area_um2());
                          return Status::OK;
                        });
}

grpc::ServerUnaryReactor* PlannerService::ListCache(grpc::CallbackServerContext* context,
                                                    const v1::ListCacheRequest*,
                                                    v1::ListCacheReply* reply) {
  // On a worker: listing a shared store is a round trip to Redis.
  return runner_.Answer(context, reply, "ListCache", [this](v1::ListCacheReply& answer) {
    for (const MapCache::ListedEntry& e : deps_.cache->List()) {
      v1::CacheEntry* entry = answer.add_entries();
      entry->set_map_key(e.key);
      entry->set_object_name(e.info.object_name);
      entry->set_samples(e.info.samples);
      entry->set_bytes(e.bytes);
      entry->set_in_memory(e.in_memory);
      entry->set_on_disk(e.on_disk);
    }
    answer.set_memory_bytes(deps_.cache->stats().memory_bytes);
    answer.set_memory_budget_bytes(deps_.cache->memory_budget_bytes());
    return Status::OK;
  });
}

grpc::ServerUnaryReactor* PlannerService::EvictCache(grpc::CallbackServerContext* context,
                                                     const v1::EvictCacheRequest* request,
                                                     v1::EvictCacheReply* reply) {
  return runner_.Answer(context, reply, "EvictCache",
                        [this, request = *request](v1::EvictCacheReply& answer) {
                          if (!request.map_key().empty() && !IsContentKey(request.map_key())) {
                            return Status(StatusCode::INVALID_ARGUMENT,
                                          "map_key must be 64 lowercase hex digits, got '" +
                                              request.map_key() + "'");
                          }
                          answer.set_evicted(
                              deps_.cache->Evict(request.map_key(), request.from_disk()));
                          // The problems hold lazily expanded maps of the evicted entries.
                          deps_.problems->Clear();
                          return Status::OK;
                        });
}

grpc::ServerUnaryReactor* PlannerService::GetServerInfo(grpc::CallbackServerContext* context,
                                                        const v1::ServerInfoRequest*,
                                                        v1::ServerInfo* reply) {
  return runner_.Answer(
      context, reply, "GetServerInfo",
      [this](v1::ServerInfo& info) {
        info.set_version(MICRODEX_VERSION);
        info.set_model_version(std::string(kModelVersion));
        v1::Limits* limits = info.mutable_limits();
        limits->set_max_points(config_.limits.max_points);
        limits->set_max_perimeter_um(config_.limits.max_perimeter_um);
        limits->set_max_samples(config_.limits.max_samples);
        limits->set_max_expansions(config_.limits.max_expansions);
        limits->set_max_seconds(config_.limits.max_plan_seconds);
        limits->set_queue_capacity(deps_.pool->capacity());
        limits->set_workers(deps_.pool->workers());
        info.set_auth_required(runner_.auth_required());
        info.set_tls(!config_.tls_cert_file.empty());
        for (const std::string& name : BuiltinObjectNames()) info.add_builtin_objects(name);
        return Status::OK;
      },
      RunOn::kHandler);
}

// ---- jobs ----

std::shared_ptr<Job> PlannerService::LaunchJob(const v1::JobSpec& spec,
                                               StopCondition::Clock::time_point deadline,
                                               v1::JobInfo* registered) {
  std::shared_ptr<Job> job;
  if (spec.has_study()) {
    std::vector<std::string> warnings;
    ExperimentSpec study = StudyFromProto(spec.study(), *deps_.problems, config_.limits, &warnings);
    job = deps_.jobs->Create(spec, deadline);
    if (registered != nullptr) *registered = job->Info();
    // The objects' warnings open the job's log, before a worker can start it.
    for (std::string& warning : warnings) {
      v1::JobEvent event;
      event.mutable_study()->set_warning(std::move(warning));
      job->Append(std::move(event));
    }
    deps_.pool->Submit([this, job, study = std::move(study)] { RunStudyJob(*job, study); });
  } else if (spec.has_maps()) {
    std::shared_ptr<const Problem> problem =
        deps_.problems->Build(spec.maps().object(), spec.maps().params());
    job = deps_.jobs->Create(spec, deadline);
    if (registered != nullptr) *registered = job->Info();
    deps_.pool->Submit([this, job, problem] { RunMapsJob(job, problem); });
  } else {
    throw std::invalid_argument("a job needs a study or a maps request");
  }
  return job;
}

void PlannerService::RunStudyJob(Job& job, const ExperimentSpec& study) const {
  if (!job.MarkRunning(StudyPlans(study))) return;  // cancelled while queued
  const CallControl& control = *job.control();
  const double limit = config_.limits.max_experiment_seconds;
  const StopCondition stop(std::min(control.deadline(), SecondsFromNow(limit)), control.cancelled());
  try {
    auto events = RunStudy(study, config_.map_threads, stop, [&job](double f) { job.Progress(f); },
                           [&job](const TrialRecord& record) { job.Append(TrialEvent(record)); });
    if (!events) {
      std::ostringstream why;
      why << "the experiment ran longer than the server's limit of " << limit << " s";
      job.Finish(StoppedStatus(control, why.str()));
      return;
    }
    for (v1::ExperimentEvent& event : *events) {
      v1::JobEvent kept;
      *kept.mutable_study() = std::move(event);
      job.Append(std::move(kept));
    }
    job.Finish(Status::OK);
  } catch (...) {
    job.Finish(StatusFromException());
  }
}

void PlannerService::RunMapsJob(const std::shared_ptr<Job>& job,
                                const std::shared_ptr<const Problem>& problem) {
  if (!job->MarkRunning(0)) return;
  FetchMaps(problem, job->control(), [job](double f) { job->Progress(f); },
            [job, problem](const Status& status, const MapOutcome& outcome) {
              if (status.ok()) {
                v1::JobEvent event;
                *event.mutable_maps()->mutable_summary() = Summarize(*problem, outcome);
                job->Append(std::move(event));
              }
              job->Finish(status);
            });
}

grpc::ServerUnaryReactor* PlannerService::StartJob(grpc::CallbackServerContext* context,
                                                   const v1::StartJobRequest* request,
                                                   v1::JobInfo* reply) {
  return runner_.Answer(context, reply, "StartJob",
                        [this, spec = request->spec()](v1::JobInfo& answer) {
                          // The state as registered (queued): read after the submit, it
                          // could already be running.
                          LaunchJob(spec, StopCondition::Clock::time_point::max(), &answer);
                          return Status::OK;
                        });
}

// ListJobs, WatchJob, CancelJob and GetServerLoad run on gRPC's thread, not on the
// worker pool: they must answer while every worker runs a job, and they only read
// the registry or queue events (watching is queueing only).

grpc::ServerUnaryReactor* PlannerService::ListJobs(grpc::CallbackServerContext* context,
                                                   const v1::ListJobsRequest*,
                                                   v1::ListJobsReply* reply) {
  return runner_.Answer(
      context, reply, "ListJobs",
      [this](v1::ListJobsReply& jobs) {
        for (const v1::JobInfo& info : deps_.jobs->List()) *jobs.add_jobs() = info;
        return Status::OK;
      },
      RunOn::kHandler);
}

grpc::ServerWriteReactor<v1::JobEvent>* PlannerService::WatchJob(
    grpc::CallbackServerContext* context, const v1::JobRequest* request) {
  return runner_.RunStream<v1::JobEvent>(
      context, "WatchJob",
      [this, id = request->job_id()](const std::shared_ptr<StreamCall<v1::JobEvent>>& call) {
        deps_.jobs->Find(id)->Watch(StreamWatcher(call));
      },
      RunOn::kHandler);
}

grpc::ServerUnaryReactor* PlannerService::CancelJob(grpc::CallbackServerContext* context,
                                                    const v1::JobRequest* request,
                                                    v1::JobInfo* reply) {
  // At once on gRPC's thread: a cancel must not wait for a worker, since the job it
  // stops may hold the last one. A cancel of another replica's job writes to the shared
  // Redis store, bounded by --redis-timeout-ms.
  return runner_.Answer(
      context, reply, "CancelJob",
      [this, id = request->job_id()](v1::JobInfo& answer) {
        answer = deps_.jobs->Cancel(id, "cancelled by CancelJob");
        return Status::OK;
      },
      RunOn::kHandler);
}

grpc::ServerUnaryReactor* PlannerService::GetServerLoad(grpc::CallbackServerContext* context,
                                                        const v1::ServerLoadRequest*,
                                                        v1::ServerLoad* reply) {
  return runner_.Answer(
      context, reply, "GetServerLoad",
      [this](v1::ServerLoad& load) {
        load.set_workers(deps_.pool->workers());
        load.set_workers_busy(deps_.pool->busy());
        load.set_queued(static_cast<int>(deps_.pool->queued()));
        load.set_queue_capacity(deps_.pool->capacity());
        load.set_jobs_running(deps_.jobs->active());
        load.set_jobs_kept(deps_.jobs->kept());
        load.set_replica(deps_.jobs->replica());
        return Status::OK;
      },
      RunOn::kHandler);
}

}  // namespace microdex::server
