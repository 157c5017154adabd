#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <grpcpp/grpcpp.h>

#include "planner/maps/stop_condition.h"

namespace microdex::server {

/// Receives each finished call: method, status code and latency in seconds.
using CallRecorder = std::function<void(const std::string&, grpc::StatusCode, double)>;

/// What the tasks working for one call share with it: whether the client has gone
/// (cancellation or deadline), the call's deadline, and a hook that runs once when
/// the client goes (to withdraw from a map computation).
class CallControl {
 public:
  explicit CallControl(StopCondition::Clock::time_point deadline) : deadline_(deadline) {}

  /// The call's deadline (max() when the client set none).
  StopCondition::Clock::time_point deadline() const { return deadline_; }
  const std::atomic<bool>* cancelled() const { return &cancelled_; }
  bool IsCancelled() const { return cancelled_.load(); }
  /// Runs `hook` when the client goes, or now if it has gone already.
  void OnCancelled(std::function<void()> hook);
  /// Marks the call as cancelled and runs the hook.
  void Cancel();

 private:
  const StopCondition::Clock::time_point deadline_;
  std::atomic<bool> cancelled_{false};
  std::mutex mutex_;
  std::function<void()> hook_;
};

/// The deadline of `context` on the steady clock (max() when none).
StopCondition::Clock::time_point SteadyDeadline(const grpc::CallbackServerContext& context);

/// The longest error message a call finishes with. The message travels in a header
/// whose size gRPC clients limit (8 KiB by default, then the client sees
/// RESOURCE_EXHAUSTED instead of the error), and it may echo a request's text.
inline constexpr std::size_t kMaxStatusMessageBytes = 1024;

/// `status` with its message cut to kMaxStatusMessageBytes ("... (N bytes cut)").
grpc::Status WithBoundedMessage(const grpc::Status& status);

/// A unary call's reactor. Owned by shared pointers (the tasks working for the call
/// hold one), so that `Reply` is safe from any thread at any time: the first reply
/// (or the client's cancellation) finishes the call, later ones do nothing.
template <typename Reply>
class UnaryCall : public grpc::ServerUnaryReactor {
 public:
  /// Starts a call of `method` answering into `reply`.
  static std::shared_ptr<UnaryCall> Start(grpc::CallbackServerContext* context, Reply* reply,
                                          std::string method, CallRecorder recorder) {
    std::shared_ptr<UnaryCall> call(
        new UnaryCall(context, reply, std::move(method), std::move(recorder)));
    call->self_ = call;
    return call;
  }

  const std::shared_ptr<CallControl>& control() const { return control_; }

  /// Finishes with `status`, with `reply` as the answer when it is OK.
  void Finish(const grpc::Status& status, const Reply& reply = Reply()) {
    {
      std::lock_guard lock(mutex_);
      if (finished_) return;
      finished_ = true;
      if (status.ok()) *reply_ = reply;
    }
    recorder_(method_, status.error_code(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
    grpc::ServerUnaryReactor::Finish(WithBoundedMessage(status));
  }
  /// Finishes with an error (`status`), as StreamCall::Fail does.
  void Fail(const grpc::Status& status) { Finish(status); }

  void OnCancel() override {
    control_->Cancel();
    Finish(grpc::Status(grpc::StatusCode::CANCELLED, "the client cancelled the call"));
  }
  // gRPC's last use of the reactor: it drops its reference to itself, and lives on
  // only while a task working for the call still holds it (its Finish then does nothing).
  void OnDone() override { self_.reset(); }

 private:
  UnaryCall(grpc::CallbackServerContext* context, Reply* reply, std::string method,
            CallRecorder recorder)
      : control_(std::make_shared<CallControl>(SteadyDeadline(*context))),
        reply_(reply),
        method_(std::move(method)),
        recorder_(std::move(recorder)) {}

  const std::shared_ptr<CallControl> control_;
  Reply* const reply_;
  const std::string method_;
  const CallRecorder recorder_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::mutex mutex_;
  bool finished_ = false;
  std::shared_ptr<UnaryCall> self_;
};

/// A server-streaming call's reactor: queued events (in order) and progress events
/// (only the latest one waits while a write is under way), then the final events and
/// the status. Owned and safe from any thread like `UnaryCall`.
template <typename Event>
class StreamCall : public grpc::ServerWriteReactor<Event> {
 public:
  static std::shared_ptr<StreamCall> Start(grpc::CallbackServerContext* context,
                                           std::string method, CallRecorder recorder) {
    std::shared_ptr<StreamCall> call(new StreamCall(context, std::move(method), std::move(recorder)));
    call->self_ = call;
    return call;
  }

  const std::shared_ptr<CallControl>& control() const { return control_; }

  /// Sends `event` unless a newer progress event replaces it first.
  void Progress(Event event) {
    {
      std::lock_guard lock(mutex_);
      if (status_) return;
      progress_ = std::move(event);
    }
    Pump();
  }

  /// Sends `event` after every event sent before it; never replaced, unlike Progress.
  /// A progress event still waiting is dropped: it is older than `event`.
  void Send(Event event) {
    {
      std::lock_guard lock(mutex_);
      if (status_) return;
      progress_.reset();
      queued_.push_back(std::move(event));
    }
    Pump();
  }

  /// Sends `events`, then finishes with `status` (OK) ...
  void Finish(std::deque<Event> events, const grpc::Status& status) {
    {
      std::lock_guard lock(mutex_);
      if (status_) return;
      status_ = status;
      progress_.reset();
      finals_ = std::move(events);
    }
    Pump();
  }
  /// ... or finishes with an error at once.
  void Fail(const grpc::Status& status) { Finish({}, status); }

  void OnWriteDone(bool ok) override {
    {
      std::lock_guard lock(mutex_);
      writing_ = false;
      if (!ok && !status_) {
        status_ = grpc::Status(grpc::StatusCode::CANCELLED, "the client went away");
      }
      if (!ok) {
        finals_.clear();
        queued_.clear();
      }
    }
    Pump();
  }
  void OnCancel() override {
    control_->Cancel();
    Fail(grpc::Status(grpc::StatusCode::CANCELLED, "the client cancelled the call"));
  }
  void OnDone() override { self_.reset(); }

 private:
  StreamCall(grpc::CallbackServerContext* context, std::string method, CallRecorder recorder)
      : control_(std::make_shared<CallControl>(SteadyDeadline(*context))),
        method_(std::move(method)),
        recorder_(std::move(recorder)) {}

  // Starts the next write, or finishes once everything is written; outside the lock,
  // since gRPC may run a reaction inline.
  void Pump() {
    std::optional<grpc::Status> finish;
    {
      std::lock_guard lock(mutex_);
      if (writing_ || finished_) return;
      if (!queued_.empty()) {
        current_ = std::move(queued_.front());
        queued_.pop_front();
        writing_ = true;
      } else if (!finals_.empty()) {
        current_ = std::move(finals_.front());
        finals_.pop_front();
        writing_ = true;
      } else if (progress_) {
        current_ = std::move(*progress_);
        progress_.reset();
        writing_ = true;
      } else if (status_) {
        finished_ = true;
        finish = status_;
      } else {
        return;
      }
    }
    if (finish) {
      recorder_(method_, finish->error_code(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
      grpc::ServerWriteReactor<Event>::Finish(WithBoundedMessage(*finish));
    } else {
      this->StartWrite(&current_);
    }
  }

  const std::shared_ptr<CallControl> control_;
  const std::string method_;
  const CallRecorder recorder_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::mutex mutex_;
  bool writing_ = false;
  bool finished_ = false;
  Event current_;
  std::optional<Event> progress_;
  std::deque<Event> queued_;
  std::deque<Event> finals_;
  std::optional<grpc::Status> status_;
  std::shared_ptr<StreamCall> self_;
};

}  // namespace microdex::server
