#include "device/core/tcp_stage.h"

#include <stdexcept>

#include <fmt/format.h>

#include "device/core/stage_protocol.h"

namespace microdex::device {
namespace {

// How long a faulted stage waits before it reconnects.
constexpr std::chrono::seconds kRetryPeriod{1};

}  // namespace

TcpStage::TcpStage(TcpStageOptions options) : options_(std::move(options)) {
  try {
    Connect();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("stage controller " + address() + ": " + e.what());
  }
}

std::string TcpStage::address() const {
  return "tcp:" + options_.host + ":" + std::to_string(options_.port);
}

void TcpStage::Connect() {
  socket_.reset();
  socket_ = LineSocket::Connect(options_.host, options_.port, options_.timeout);
  socket_->WriteLine("*IDN?", options_.timeout);
  const std::optional<std::string> idn = socket_->ReadLine(options_.timeout);
  if (!idn) {
    throw std::runtime_error("no answer to '*IDN?' within " + std::to_string(options_.timeout.count()) + " ms");
  }
  // The identity is text, not numbers: only its OK is checked.
  if (idn->rfind("OK ", 0) != 0) throw std::runtime_error("the answer to '*IDN?' is '" + *idn + "', not OK");
  identity_ = idn->substr(3);
  const std::vector<double> axes = Ask("AXES?", 1);
  const int count = static_cast<int>(axes[0]);
  if (count <= 0 || count % 2 != 0 || count != axes[0]) {
    throw std::runtime_error(fmt::format("{:g} axes: a stage of 2-DOF fingers needs an even number", axes[0]));
  }
  StageLimits limits;
  for (int axis = 1; axis <= count; axis += 2) {
    const std::vector<double> x = Ask("LIM? " + std::to_string(axis), 2);
    const std::vector<double> y = Ask("LIM? " + std::to_string(axis + 1), 2);
    if (!(x[0] <= x[1]) || !(y[0] <= y[1])) {
      throw std::runtime_error(fmt::format("axes {}, {}: travel min exceeds max", axis, axis + 1));
    }
    limits.travel.push_back({{x[0], y[0]}, {x[1], y[1]}});
  }
  limits.max_speed_um_per_s = Ask("VEL?", 1)[0];
  if (!(limits.max_speed_um_per_s > 0)) {
    throw std::runtime_error(fmt::format("speed limit {:g} um/s is not positive", limits.max_speed_um_per_s));
  }
  if (!limits_.travel.empty() && limits.travel.size() != limits_.travel.size()) {
    throw std::runtime_error(fmt::format("{} fingers now, {} before", limits.travel.size(), limits_.travel.size()));
  }
  limits_ = std::move(limits);
  ReadPositions(Ask("POS?", count));
  sent_targets_.clear();
}

std::vector<double> TcpStage::Ask(const std::string& request, int expected) {
  socket_->WriteLine(request, options_.timeout);
  const std::optional<std::string> reply = socket_->ReadLine(options_.timeout);
  if (!reply) {
    throw std::runtime_error("no answer to '" + request + "' within " +
                             std::to_string(options_.timeout.count()) + " ms");
  }
  return stage_protocol::ParseOk(request, *reply, expected);
}

bool TcpStage::AskOrFault(const std::string& request, int expected, std::vector<double>* values) {
  if (fault_) return false;
  try {
    std::vector<double> answer = Ask(request, expected);
    if (values != nullptr) *values = std::move(answer);
    return true;
  } catch (const std::runtime_error& e) {
    // After a failed request the stream's state is unknown: only a new connection
    // pairs requests and replies again.
    socket_.reset();
    fault_ = "stage controller " + address() + " failed: " + e.what();
    next_retry_ = Clock::now() + kRetryPeriod;
    return false;
  }
}

void TcpStage::ReadPositions(const std::vector<double>& values) {
  positions_.clear();
  for (std::size_t i = 0; i + 1 < values.size(); i += 2) positions_.push_back({values[i], values[i + 1]});
}

void TcpStage::Command(std::span<const FingerTarget> setpoints) {
  if (setpoints.size() != limits_.travel.size()) {
    throw std::invalid_argument(fmt::format("{} setpoints for a stage of {} fingers", setpoints.size(),
                                           limits_.travel.size()));
  }
  std::string request = "MOV";
  for (std::size_t f = 0; f < setpoints.size(); ++f) {
    const Vec2 p = setpoints[f].position_um;
    if (f < sent_targets_.size() && sent_targets_[f] == p) continue;
    request += fmt::format(" {} {:.6f} {} {:.6f}", 2 * f + 1, p.x, 2 * f + 2, p.y);
  }
  if (request == "MOV") return;  // nothing changed
  if (AskOrFault(request, 0)) {
    sent_targets_.clear();
    for (const FingerTarget& s : setpoints) sent_targets_.push_back(s.position_um);
  }
}

void TcpStage::Stop() {
  sent_targets_.clear();
  AskOrFault("STOP", 0);
}

void TcpStage::Update(double /*dt_s*/) {
  if (fault_) {
    if (Clock::now() < next_retry_) return;
    try {
      Connect();
      fault_.reset();
    } catch (const std::runtime_error&) {
      socket_.reset();  // still faulted, with the reason of the first failure
      next_retry_ = Clock::now() + kRetryPeriod;
      return;
    }
  }
  std::vector<double> values;
  if (AskOrFault("POS?", static_cast<int>(2 * limits_.travel.size()), &values)) ReadPositions(values);
}

}  // namespace microdex::device
