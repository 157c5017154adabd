#include "server/planner_service.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

#include "planner/base/number_text.h"
#include "planner/io/builtin_objects.h"
#include "planner/io/map_figures.h"
#include "planner/experiment/run_experiment.h"
#include "planner/maps/map_sizes.h"
#include "planner/search/planner.h"
#include "proto/convert.h"
#include "server/experiment_call.h"
#include "server/map_key.h"

namespace microdex::server {
namespace {

using grpc::Status;
using grpc::StatusCode;

// The size of one chunk of streamed maps (under gRPC's 4 MiB message limit).
constexpr size_t kMapsChunkBytes = size_t{1} << 20;

// The status of the exception being handled.
Status CurrentExceptionStatus() {
  try {
    throw;
  } catch (const LimitError& e) {
    return Status(StatusCode::RESOURCE_EXHAUSTED, e.what());
  } catch (const NotFoundError& e) {
    return Status(StatusCode::NOT_FOUND, e.what());
  } catch (const MapStore::Unavailable& e) {
    return Status(StatusCode::UNAVAILABLE, e.what());
  } catch (const std::invalid_argument& e) {
    return Status(StatusCode::INVALID_ARGUMENT, e.what());
  } catch (const std::exception& e) {
    return Status(StatusCode::INTERNAL, e.what());
  } catch (...) {
    return Status(StatusCode::INTERNAL, "unknown error");
  }
}

Status QueueFull(const WorkerPool& pool) {
  return Status(StatusCode::RESOURCE_EXHAUSTED,
                "the server's queue is full (" + std::to_string(pool.capacity()) +
                    " requests waiting); retry later");
}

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
      [call](const v1::JobEvent& event) {
        v1::ExperimentEvent progress;
        progress.mutable_progress()->set_stage("experiment");
        progress.mutable_progress()->set_fraction_done(event.state().fraction_done());
        call->Progress(std::move(progress));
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
    : config_(config), auth_(std::move(auth)), deps_(std::move(deps)) {}

std::optional<Status> PlannerService::Admit(const grpc::CallbackServerContext& context) const {
  if (!auth_.required()) return std::nullopt;
  const auto range = context.client_metadata().equal_range("authorization");
  for (auto it = range.first; it != range.second; ++it) {
    if (auth_.Allows(std::string_view(it->second.data(), it->second.size()))) return std::nullopt;
  }
  return Status(StatusCode::UNAUTHENTICATED,
                range.first == range.second
                    ? "missing bearer token (metadata 'authorization: Bearer <token>')"
                    : "invalid bearer token");
}

template <typename Reply, typename Body>
grpc::ServerUnaryReactor* PlannerService::RunUnary(grpc::CallbackServerContext* context,
                                                   Reply* reply, const std::string& method,
                                                   Body body) {
  auto call = UnaryCall<Reply>::Start(context, reply, method, deps_.recorder);
  if (const std::optional<Status> denied = Admit(*context)) {
    call->Finish(*denied);
  } else if (!deps_.pool->TrySubmit([call, body = std::move(body)] {
               Reply answer;
               Status status;
               try {
                 status = body(answer);
               } catch (...) {
                 status = CurrentExceptionStatus();
               }
               call->Finish(status, answer);
             })) {
    call->Finish(QueueFull(*deps_.pool));
  }
  return call.get();
}

void PlannerService::FetchMaps(const std::shared_ptr<const Problem>& problem,
                               const std::shared_ptr<CallControl>& control,
                               std::function<void(double)> progress, MapsDone done) {
  MapCache::Ticket ticket = MapCache::MakeTicket(
      problem->map_key(), std::move(progress), [done = std::move(done)](MapOutcome outcome) {
        done(outcome.maps != nullptr ? Status::OK : MissingMapsStatus(outcome), outcome);
      });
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
  const std::uint64_t max_expansions = config_.limits.max_expansions;
  plan_request.max_expansions = request.max_expansions() > 0
                                    ? std::min<std::uint64_t>(request.max_expansions(), max_expansions)
                                    : max_expansions;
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
  return reply;
}

void PlannerService::StartPlan(const v1::PlanRequest& request,
                               const std::shared_ptr<CallControl>& control,
                               std::function<void(double)> progress,
                               std::function<void(const Status&, const v1::PlanReply&)> done) {
  std::shared_ptr<const Problem> problem;
  try {
    problem = deps_.problems->Build(request.object(), request.params());
  } catch (...) {
    done(CurrentExceptionStatus(), {});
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
                  result = CurrentExceptionStatus();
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
  auto call = UnaryCall<v1::PlanReply>::Start(context, reply, "Plan", deps_.recorder);
  if (const std::optional<Status> denied = Admit(*context)) {
    call->Finish(*denied);
  } else if (!deps_.pool->TrySubmit([this, call, request = *request] {
               StartPlan(request, call->control(), nullptr,
                         [call](const Status& status, const v1::PlanReply& answer) {
                           call->Finish(status, answer);
                         });
             })) {
    call->Finish(QueueFull(*deps_.pool));
  }
  return call.get();
}

grpc::ServerWriteReactor<v1::PlanEvent>* PlannerService::PlanStream(
    grpc::CallbackServerContext* context, const v1::PlanRequest* request) {
  auto call = StreamCall<v1::PlanEvent>::Start(context, "PlanStream", deps_.recorder);
  if (const std::optional<Status> denied = Admit(*context)) {
    call->Fail(*denied);
  } else if (!deps_.pool->TrySubmit([this, call, request = *request] {
               auto progress = [call](double fraction) {
                 v1::PlanEvent event;
                 event.mutable_progress()->set_stage("maps");
                 event.mutable_progress()->set_fraction_done(fraction);
                 call->Progress(std::move(event));
               };
               StartPlan(request, call->control(), progress,
                         [call](const Status& status, const v1::PlanReply& answer) {
                           if (!status.ok()) {
                             call->Fail(status);
                             return;
                           }
                           v1::PlanEvent event;
                           *event.mutable_reply() = answer;
                           call->Finish({std::move(event)}, Status::OK);
                         });
             })) {
    call->Fail(QueueFull(*deps_.pool));
  }
  return call.get();
}

grpc::ServerWriteReactor<v1::MapsEvent>* PlannerService::ComputeMaps(
    grpc::CallbackServerContext* context, const v1::MapsRequest* request) {
  auto call = StreamCall<v1::MapsEvent>::Start(context, "ComputeMaps", deps_.recorder);
  if (const std::optional<Status> denied = Admit(*context)) {
    call->Fail(*denied);
  } else if (!deps_.pool->TrySubmit([this, call, request = *request] {
               std::shared_ptr<const Problem> problem;
               try {
                 problem = deps_.problems->Build(request.object(), request.params());
               } catch (...) {
                 call->Fail(CurrentExceptionStatus());
                 return;
               }
               auto progress = [call](double fraction) {
                 v1::MapsEvent event;
                 event.mutable_progress()->set_stage("maps");
                 event.mutable_progress()->set_fraction_done(fraction);
                 call->Progress(std::move(event));
               };
               FetchMaps(problem, call->control(), progress,
                         [call, problem, include = request.include_maps()](
                             const Status& status, const MapOutcome& outcome) {
                           if (!status.ok()) {
                             call->Fail(status);
                             return;
                           }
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
             })) {
    call->Fail(QueueFull(*deps_.pool));
  }
  return call.get();
}

grpc::ServerUnaryReactor* PlannerService::GetMapImage(grpc::CallbackServerContext* context,
                                                      const v1::MapImageRequest* request,
                                                      v1::MapImage* reply) {
  auto call = UnaryCall<v1::MapImage>::Start(context, reply, "GetMapImage", deps_.recorder);
  if (const std::optional<Status> denied = Admit(*context)) {
    call->Finish(*denied);
  } else if (!deps_.pool->TrySubmit([this, call, request = *request] {
               std::shared_ptr<const Problem> problem;
               try {
                 problem = deps_.problems->Build(request.object(), request.params());
                 if (request.kind() != v1::MAP_IMAGE_KIND_M2 &&
                     request.kind() != v1::MAP_IMAGE_KIND_D3_SLICE) {
                   throw std::invalid_argument("map image kind must be M2 or D3_SLICE, got " +
                                               std::to_string(request.kind()));
                 }
               } catch (...) {
                 call->Finish(CurrentExceptionStatus());
                 return;
               }
               FetchMaps(problem, call->control(), nullptr,
                         [call, problem, request](const Status& status, const MapOutcome& outcome) {
                           if (!status.ok()) {
                             call->Finish(status);
                             return;
                           }
                           v1::MapImage image;
                           try {
                             const std::string& name = problem->object_name();
                             const Figure figure =
                                 request.kind() == v1::MAP_IMAGE_KIND_M2
                                     ? M2Figure(*outcome.maps, "M_2 of " + name)
                                     : D3SliceFigure(*outcome.maps, nullptr, request.slice_sample(),
                                                     "D_3 of " + name + ", removed sample " +
                                                         std::to_string(request.slice_sample()));
                             image.set_width(figure.width);
                             image.set_height(figure.height);
                             image.set_png(FigurePng(figure));
                           } catch (...) {
                             call->Finish(CurrentExceptionStatus());
                             return;
                           }
                           call->Finish(Status::OK, image);
                         });
             })) {
    call->Finish(QueueFull(*deps_.pool));
  }
  return call.get();
}

grpc::ServerWriteReactor<v1::ExperimentEvent>* PlannerService::RunExperiment(
    grpc::CallbackServerContext* context, const v1::ExperimentRequest* request) {
  auto call = StreamCall<v1::ExperimentEvent>::Start(context, "RunExperiment", deps_.recorder);
  if (const std::optional<Status> denied = Admit(*context)) {
    call->Fail(*denied);
  } else if (!deps_.pool->TrySubmit([this, call, request = *request] {
               v1::JobSpec spec;
               *spec.mutable_study() = request;
               std::shared_ptr<Job> job;
               try {
                 job = LaunchJob(spec, call->control()->deadline());
               } catch (...) {
                 call->Fail(CurrentExceptionStatus());
                 return;
               }
               // The study runs as a job (listed, kept, watchable), which this call
               // follows and stops when its caller leaves.
               call->control()->OnCancelled([job] { job->Cancel("the RunExperiment caller left"); });
               job->Watch(ExperimentWatcher(call));
             })) {
    call->Fail(QueueFull(*deps_.pool));
  }
  return call.get();
}

grpc::ServerUnaryReactor* PlannerService::RegisterObject(grpc::CallbackServerContext* context,
                                                         const v1::RegisterObjectRequest* request,
                                                         v1::RegisterObjectReply* reply) {
  return RunUnary(context, reply, "RegisterObject",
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
  return RunUnary(context, reply, "ListCache", [this](v1::ListCacheReply& answer) {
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
  return RunUnary(context, reply, "EvictCache",
                  [this, request = *request](v1::EvictCacheReply& answer) {
                    if (!request.map_key().empty() && !IsContentKey(request.map_key())) {
                      return Status(StatusCode::INVALID_ARGUMENT,
                                    "map_key must be 64 lowercase hex digits, got '" +
                                        request.map_key() + "'");
                    }
                    answer.set_evicted(deps_.cache->Evict(request.map_key(), request.from_disk()));
                    deps_.problems->Clear();
                    return Status::OK;
                  });
}

grpc::ServerUnaryReactor* PlannerService::GetServerInfo(grpc::CallbackServerContext* context,
                                                        const v1::ServerInfoRequest*,
                                                        v1::ServerInfo* reply) {
  auto call = UnaryCall<v1::ServerInfo>::Start(context, reply, "GetServerInfo", deps_.recorder);
  if (const std::optional<Status> denied = Admit(*context)) {
    call->Finish(*denied);
    return call.get();
  }
  v1::ServerInfo info;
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
  info.set_auth_required(auth_.required());
  info.set_tls(!config_.tls_cert_file.empty());
  for (const std::string& name : BuiltinObjectNames()) info.add_builtin_objects(name);
  call->Finish(Status::OK, info);
  return call.get();
}

// ---- jobs ----

std::shared_ptr<Job> PlannerService::LaunchJob(const v1::JobSpec& spec,
                                               StopCondition::Clock::time_point deadline) {
  std::shared_ptr<Job> job;
  if (spec.has_study()) {
    ExperimentSpec study = StudyFromProto(spec.study(), *deps_.problems, config_.limits);
    job = deps_.jobs->Create(spec, deadline);
    deps_.pool->Submit([this, job, study = std::move(study)] { RunStudyJob(*job, study); });
  } else if (spec.has_maps()) {
    std::shared_ptr<const Problem> problem =
        deps_.problems->Build(spec.maps().object(), spec.maps().params());
    job = deps_.jobs->Create(spec, deadline);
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
    job.Finish(CurrentExceptionStatus());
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
  return RunUnary(context, reply, "StartJob", [this, spec = request->spec()](v1::JobInfo& answer) {
    answer = LaunchJob(spec, StopCondition::Clock::time_point::max())->Info();
    return Status::OK;
  });
}

grpc::ServerUnaryReactor* PlannerService::ListJobs(grpc::CallbackServerContext* context,
                                                   const v1::ListJobsRequest*,
                                                   v1::ListJobsReply* reply) {
  // Not on the worker pool (nor CancelJob, GetServerLoad): these must answer while
  // every worker runs a job.
  auto call = UnaryCall<v1::ListJobsReply>::Start(context, reply, "ListJobs", deps_.recorder);
  if (const std::optional<Status> denied = Admit(*context)) {
    call->Finish(*denied);
    return call.get();
  }
  v1::ListJobsReply jobs;
  for (const v1::JobInfo& info : deps_.jobs->List()) *jobs.add_jobs() = info;
  call->Finish(Status::OK, jobs);
  return call.get();
}

grpc::ServerWriteReactor<v1::JobEvent>* PlannerService::WatchJob(
    grpc::CallbackServerContext* context, const v1::JobRequest* request) {
  auto call = StreamCall<v1::JobEvent>::Start(context, "WatchJob", deps_.recorder);
  if (const std::optional<Status> denied = Admit(*context)) {
    call->Fail(*denied);
    return call.get();
  }
  // Not on the worker pool: watching is queueing only, and must not wait behind jobs.
  try {
    deps_.jobs->Find(request->job_id())->Watch(StreamWatcher(call));
  } catch (...) {
    call->Fail(CurrentExceptionStatus());
  }
  return call.get();
}

grpc::ServerUnaryReactor* PlannerService::CancelJob(grpc::CallbackServerContext* context,
                                                    const v1::JobRequest* request,
                                                    v1::JobInfo* reply) {
  auto call = UnaryCall<v1::JobInfo>::Start(context, reply, "CancelJob", deps_.recorder);
  if (const std::optional<Status> denied = Admit(*context)) {
    call->Finish(*denied);
    return call.get();
  }
  try {
    const std::shared_ptr<Job> job = deps_.jobs->Find(request->job_id());
    job->Cancel("cancelled by CancelJob");
    call->Finish(Status::OK, job->Info());
  } catch (...) {
    call->Finish(CurrentExceptionStatus());
  }
  return call.get();
}

grpc::ServerUnaryReactor* PlannerService::GetServerLoad(grpc::CallbackServerContext* context,
                                                        const v1::ServerLoadRequest*,
                                                        v1::ServerLoad* reply) {
  auto call = UnaryCall<v1::ServerLoad>::Start(context, reply, "GetServerLoad", deps_.recorder);
  if (const std::optional<Status> denied = Admit(*context)) {
    call->Finish(*denied);
    return call.get();
  }
  v1::ServerLoad load;
  load.set_workers(deps_.pool->workers());
  load.set_workers_busy(deps_.pool->busy());
  load.set_queued(static_cast<int>(deps_.pool->queued()));
  load.set_queue_capacity(deps_.pool->capacity());
  load.set_jobs_running(deps_.jobs->active());
  load.set_jobs_kept(deps_.jobs->kept());
  load.set_replica(deps_.jobs->replica());
  call->Finish(Status::OK, load);
  return call.get();
}

}  // namespace microdex::server
