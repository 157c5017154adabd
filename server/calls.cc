#include "server/calls.h"

namespace microdex::server {

void CallControl::OnCancelled(std::function<void()> hook) {
  // Under the lock, as Cancel takes the hook: a hook set while the call is cancelled
  // runs exactly once, here or in Cancel.
  {
    std::lock_guard lock(mutex_);
    if (!cancelled_.load()) {
      hook_ = std::move(hook);
      return;
    }
  }
  hook();
}

void CallControl::Cancel() {
  std::function<void()> hook;
  {
    std::lock_guard lock(mutex_);
    if (cancelled_.exchange(true)) return;
    hook.swap(hook_);
  }
  if (hook) hook();
}

StopCondition::Clock::time_point SteadyDeadline(const grpc::CallbackServerContext& context) {
  // gRPC gives the deadline on the system clock; the work polls the steady clock, which
  // no clock adjustment moves. Converted once, when the call starts. A deadline over a
  // year away counts as none, which also keeps the conversion from overflowing.
  const auto deadline = context.deadline();
  if (deadline == std::chrono::system_clock::time_point::max()) {
    return StopCondition::Clock::time_point::max();
  }
  const auto left = deadline - std::chrono::system_clock::now();
  if (left > std::chrono::hours(24 * 365)) return StopCondition::Clock::time_point::max();
  return StopCondition::Clock::now() +
         std::chrono::duration_cast<StopCondition::Clock::duration>(left);
}

grpc::Status WithBoundedMessage(const grpc::Status& status) {
  const std::string& message = status.error_message();
  if (message.size() <= kMaxStatusMessageBytes) return status;
  // 64 bytes of the limit are kept for the suffix.
  const std::string suffix = "... (" + std::to_string(message.size() - kMaxStatusMessageBytes + 64) + " bytes cut)";
  return grpc::Status(status.error_code(),
                      message.substr(0, kMaxStatusMessageBytes - 64) + suffix);
}

}  // namespace microdex::server
