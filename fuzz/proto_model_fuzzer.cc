// libFuzzer target: the server's conversion of a request's object and parameters
// (protobuf) into a model to plan with: ProblemBuilder::Build under the default
// limits, as Plan, ComputeMaps and the other calls run it, and the start's conversion.
// The same bytes are also read as a PlanReply, whose plan the client and the device
// bridge convert back (PlanFromProto).
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "microdex/v1/microdex.pb.h"
#include "proto/convert.h"
#include "server/problem.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace microdex;
  static server::ProblemBuilder builder(server::ServerLimits{}, nullptr);
  v1::PlanRequest request;
  if (request.ParseFromArray(data, static_cast<int>(size))) {
    try {
      builder.Build(request.object(), request.params());
    } catch (const std::invalid_argument&) {
    } catch (const server::LimitError&) {
    } catch (const server::NotFoundError&) {
    }
    try {
      StartFromProto(request.start());
    } catch (const std::invalid_argument&) {
    }
    builder.Clear();
  }
  v1::PlanReply reply;
  if (reply.ParseFromArray(data, static_cast<int>(size))) {
    try {
      PlanFromProto(reply.plan());
    } catch (const std::invalid_argument&) {
    }
  }
  return 0;
}
