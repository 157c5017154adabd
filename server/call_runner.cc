#include "server/call_runner.h"

#include <exception>
#include <stdexcept>
#include <string>

#include "server/device_bridge_execution.h"
#include "server/map_store.h"
#include "server/problem.h"

namespace microdex::server {

using grpc::Status;
using grpc::StatusCode;

Status StatusFromException() {
  // Rethrown to be matched by type; the specific errors (all std::runtime_error) come
  // before std::invalid_argument and std::exception, which would catch them too.
  try {
    throw;
  } catch (const LimitError& e) {
    return Status(StatusCode::RESOURCE_EXHAUSTED, e.what());
  } catch (const NotFoundError& e) {
    return Status(StatusCode::NOT_FOUND, e.what());
  } catch (const MapStore::Unavailable& e) {
    return Status(StatusCode::UNAVAILABLE, e.what());
  } catch (const DeviceUnavailable& e) {
    return Status(StatusCode::UNAVAILABLE, e.what());
  } catch (const DeviceMismatch& e) {
    return Status(StatusCode::FAILED_PRECONDITION, e.what());
  } catch (const std::invalid_argument& e) {
    return Status(StatusCode::INVALID_ARGUMENT, e.what());
  } catch (const std::exception& e) {
    return Status(StatusCode::INTERNAL, e.what());
  } catch (...) {
    return Status(StatusCode::INTERNAL, "unknown error");
  }
}

Status QueueFullStatus(const WorkerPool& pool) {
  return Status(StatusCode::RESOURCE_EXHAUSTED,
                "the server's queue is full (" + std::to_string(pool.capacity()) +
                    " requests waiting); retry later");
}

std::optional<Status> CallRunner::Admit(const grpc::CallbackServerContext& context) const {
  if (!auth_.required()) return std::nullopt;
  // A client may send several authorization entries: any accepted one lets it in.
  const auto range = context.client_metadata().equal_range("authorization");
  for (auto it = range.first; it != range.second; ++it) {
    if (auth_.Allows(std::string_view(it->second.data(), it->second.size()))) return std::nullopt;
  }
  return Status(StatusCode::UNAUTHENTICATED,
                range.first == range.second
                    ? "missing bearer token (metadata 'authorization: Bearer <token>')"
                    : "invalid bearer token");
}

}  // namespace microdex::server
