#pragma once

#include <memory>
#include <string>

#include "microdex/v1/microdex.grpc.pb.h"
#include "planner/experiment/experiment_spec.h"
#include "server/call_runner.h"
#include "server/calls.h"
#include "server/job_registry.h"
#include "server/map_cache.h"
#include "server/problem.h"
#include "server/server_config.h"
#include "server/token_auth.h"
#include "server/worker_pool.h"

namespace microdex::server {

/// What the service runs on: the worker pool, the map cache, the problem builder and
/// the call recorder (metrics) and the job registry, all owned by the caller and outliving the service.
struct ServiceDeps {
  WorkerPool* pool;
  MapCache* cache;
  ProblemBuilder* problems;
  CallRecorder recorder;
  JobRegistry* jobs;  ///< the jobs of this replica (RunExperiment runs as one)
};

/// microdex.v1.Planner over the planner library, on gRPC's callback API. Handlers
/// only check the token and queue a task on the worker pool (RESOURCE_EXHAUSTED when
/// the queue is full), through CallRunner; the tasks validate, fetch the maps through
/// the cache and plan, polling a stop condition that the call's deadline and the
/// client's cancellation trigger. The job queries (list, watch, cancel) and the
/// server's info and load answer at once, without the pool.
class PlannerService final : public v1::Planner::CallbackService {
 public:
  PlannerService(const ServerConfig& config, TokenAuth auth, ServiceDeps deps);

  grpc::ServerUnaryReactor* RegisterObject(grpc::CallbackServerContext* context,
                                           const v1::RegisterObjectRequest* request,
                                           v1::RegisterObjectReply* reply) override;
  grpc::ServerWriteReactor<v1::MapsEvent>* ComputeMaps(grpc::CallbackServerContext* context,
                                                       const v1::MapsRequest* request) override;
  grpc::ServerUnaryReactor* GetMapImage(grpc::CallbackServerContext* context,
                                        const v1::MapImageRequest* request,
                                        v1::MapImage* reply) override;
  grpc::ServerUnaryReactor* Plan(grpc::CallbackServerContext* context,
                                 const v1::PlanRequest* request, v1::PlanReply* reply) override;
  grpc::ServerWriteReactor<v1::PlanEvent>* PlanStream(grpc::CallbackServerContext* context,
                                                      const v1::PlanRequest* request) override;
  grpc::ServerWriteReactor<v1::ExperimentEvent>* RunExperiment(
      grpc::CallbackServerContext* context, const v1::ExperimentRequest* request) override;
  grpc::ServerUnaryReactor* ListCache(grpc::CallbackServerContext* context,
                                      const v1::ListCacheRequest* request,
                                      v1::ListCacheReply* reply) override;
  grpc::ServerUnaryReactor* EvictCache(grpc::CallbackServerContext* context,
                                       const v1::EvictCacheRequest* request,
                                       v1::EvictCacheReply* reply) override;
  grpc::ServerUnaryReactor* GetServerInfo(grpc::CallbackServerContext* context,
                                          const v1::ServerInfoRequest* request,
                                          v1::ServerInfo* reply) override;
  // Jobs.
  grpc::ServerUnaryReactor* StartJob(grpc::CallbackServerContext* context,
                                     const v1::StartJobRequest* request, v1::JobInfo* reply) override;
  grpc::ServerUnaryReactor* ListJobs(grpc::CallbackServerContext* context,
                                     const v1::ListJobsRequest* request,
                                     v1::ListJobsReply* reply) override;
  grpc::ServerWriteReactor<v1::JobEvent>* WatchJob(grpc::CallbackServerContext* context,
                                                   const v1::JobRequest* request) override;
  grpc::ServerUnaryReactor* CancelJob(grpc::CallbackServerContext* context,
                                      const v1::JobRequest* request, v1::JobInfo* reply) override;
  grpc::ServerUnaryReactor* GetServerLoad(grpc::CallbackServerContext* context,
                                          const v1::ServerLoadRequest* request,
                                          v1::ServerLoad* reply) override;

  /// Plans `request` as Plan does (problem, cached maps, search), on the worker pool;
  /// `progress` (may be null) receives the maps' progress, `done` the reply or the
  /// status that says why there is none. For other services that plan (Execute, which
  /// plans the object as placed at `placed_rotation_deg`: ProblemBuilder::Build).
  void StartPlan(const v1::PlanRequest& request, const std::shared_ptr<CallControl>& control,
                 std::function<void(double)> progress,
                 const std::function<void(const grpc::Status&, const v1::PlanReply&)>& done,
                 double placed_rotation_deg = 0);
  /// How this service starts its calls (the token check, the worker pool), for the
  /// other services on the same pool and tokens (Device).
  const CallRunner& calls() const { return runner_; }

 private:
  // Receives the maps of a problem, or the status that says why there are none.
  using MapsDone = std::function<void(const grpc::Status&, const MapOutcome&)>;

  void FetchMaps(const std::shared_ptr<const Problem>& problem,
                 const std::shared_ptr<CallControl>& control,
                 std::function<void(double)> progress, MapsDone done);
  // Validates `spec` (throwing as the direct call would fail), registers its job and
  // queues its work; the job is cancelled at `deadline`. `registered` (may be null)
  // receives the job's info as registered, before a worker can start it.
  std::shared_ptr<Job> LaunchJob(const v1::JobSpec& spec, StopCondition::Clock::time_point deadline,
                                 v1::JobInfo* registered = nullptr);
  // The work of a study job and of a maps job, on a worker.
  void RunStudyJob(Job& job, const ExperimentSpec& study) const;
  void RunMapsJob(const std::shared_ptr<Job>& job, const std::shared_ptr<const Problem>& problem);
  v1::PlanReply Search(const v1::PlanRequest& request, const Problem& problem,
                       const MapOutcome& maps, const CallControl& control) const;

  const ServerConfig config_;
  const ServiceDeps deps_;
  const CallRunner runner_;
};

}  // namespace microdex::server
