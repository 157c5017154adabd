#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <grpcpp/grpcpp.h>

#include "server/calls.h"
#include "server/token_auth.h"
#include "server/worker_pool.h"

namespace microdex::server {

/// The status that the exception being handled stands for: RESOURCE_EXHAUSTED for a
/// LimitError, NOT_FOUND for a NotFoundError, UNAVAILABLE for an unreachable map store
/// or device, FAILED_PRECONDITION for a DeviceMismatch, INVALID_ARGUMENT for an
/// std::invalid_argument, INTERNAL for anything else. Call it inside a catch block only.
grpc::Status StatusFromException();

/// RESOURCE_EXHAUSTED: `pool`'s queue of requests is full.
grpc::Status QueueFullStatus(const WorkerPool& pool);

/// Runs `work(call)`, failing `call` with the status of anything it throws. For the
/// code that works for a call on any thread: a call always ends with a status.
template <typename Call, typename Work>
void RunGuarded(const std::shared_ptr<Call>& call, const Work& work) {
  try {
    work(call);
  } catch (...) {
    call->Fail(StatusFromException());
  }
}

/// A progress callback that sends each fraction it receives on `call` as a progress
/// event of `stage` ("maps", "experiment"): only the latest one waits while a write
/// is under way, so a fast producer never piles events up.
template <typename Event>
std::function<void(double)> ProgressSender(std::shared_ptr<StreamCall<Event>> call,
                                           std::string stage) {
  return [call = std::move(call), stage = std::move(stage)](double fraction) {
    Event event;
    event.mutable_progress()->set_stage(stage);
    event.mutable_progress()->set_fraction_done(fraction);
    call->Progress(std::move(event));
  };
}

/// Where the work of a call runs.
enum class RunOn {
  /// Queued on the worker pool: the call fails with RESOURCE_EXHAUSTED at once when the
  /// pool's queue is full, so that a burst of requests is refused rather than held.
  kWorker,
  /// At once, on the gRPC thread that delivered the call: for answers that must come
  /// while every worker is busy (listing, cancelling and watching jobs, the load). The
  /// work must never block, since gRPC 1.51 runs other calls' reactions on that thread.
  kHandler,
};

/// How the services start a call: the bearer token is checked first (UNAUTHENTICATED,
/// before any work), then the work runs where `RunOn` says, and whatever it throws
/// fails the call through StatusFromException. The work receives the call's reactor
/// (`UnaryCall` or `StreamCall`), owned by shared pointers: it may keep the reactor
/// and finish it later from any thread (a map computation's, a job's), and the
/// reactor lives until gRPC is done with it even when the work is long gone.
class CallRunner {
 public:
  /// `pool` outlives the runner; `recorder` receives every finished call.
  CallRunner(TokenAuth auth, WorkerPool& pool, CallRecorder recorder)
      : auth_(std::move(auth)), pool_(&pool), recorder_(std::move(recorder)) {}

  /// Nothing when the call's bearer token is accepted (or none is required), else
  /// UNAUTHENTICATED with the reason.
  std::optional<grpc::Status> Admit(const grpc::CallbackServerContext& context) const;
  /// Whether calls need a bearer token.
  bool auth_required() const { return auth_.required(); }

  /// A unary call of `method` answering into `reply`: `work(call)` must finish `call`
  /// (`call->Finish(status, answer)`), now or later.
  template <typename Reply, typename Work>
  grpc::ServerUnaryReactor* RunUnary(grpc::CallbackServerContext* context, Reply* reply,
                                     std::string method, Work work, RunOn on = RunOn::kWorker) const {
    auto call = UnaryCall<Reply>::Start(context, reply, std::move(method), recorder_);
    Launch(*context, call, std::move(work), on);
    return call.get();
  }

  /// A unary call whose answer `body(answer)` fills at once, returning the status.
  template <typename Reply, typename Body>
  grpc::ServerUnaryReactor* Answer(grpc::CallbackServerContext* context, Reply* reply,
                                   std::string method, Body body, RunOn on = RunOn::kWorker) const {
    return RunUnary(
        context, reply, std::move(method),
        [body = std::move(body)](const std::shared_ptr<UnaryCall<Reply>>& call) {
          Reply answer;
          const grpc::Status status = body(answer);
          call->Finish(status, answer);
        },
        on);
  }

  /// A server-streaming call of `method`: `work(call)` sends the call's events and
  /// must finish it (`call->Finish(final_events, status)` or `call->Fail(status)`), now
  /// or later.
  template <typename Event, typename Work>
  grpc::ServerWriteReactor<Event>* RunStream(grpc::CallbackServerContext* context,
                                             std::string method, Work work,
                                             RunOn on = RunOn::kWorker) const {
    auto call = StreamCall<Event>::Start(context, std::move(method), recorder_);
    Launch(*context, call, std::move(work), on);
    return call.get();
  }

 private:
  template <typename Call, typename Work>
  void Launch(const grpc::CallbackServerContext& context, const std::shared_ptr<Call>& call,
              Work work, RunOn on) const {
    if (const std::optional<grpc::Status> denied = Admit(context)) {
      call->Fail(*denied);
      return;
    }
    auto task = [call, work = std::move(work)] { RunGuarded(call, work); };
    if (on == RunOn::kHandler) {
      task();
    } else if (!pool_->TrySubmit(std::move(task))) {
      call->Fail(QueueFullStatus(*pool_));
    }
  }

  const TokenAuth auth_;
  WorkerPool* const pool_;
  const CallRecorder recorder_;
};

}  // namespace microdex::server
