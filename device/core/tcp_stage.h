#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "device/core/line_socket.h"
#include "device/core/stage_driver.h"

namespace microdex::device {

/// Where a TcpStage finds its controller and how long it waits for an answer.
struct TcpStageOptions {
  std::string host = "127.0.0.1";  ///< numeric IPv4
  int port = 0;
  std::chrono::milliseconds timeout{250};  ///< for every request and for connecting
};

/// A stage behind an external controller that speaks the line protocol of
/// stage_protocol.h over TCP. The constructor reads the controller's axes, travel and
/// speed limit; `Command` sends the changed targets (MOV), `Update` polls the
/// positions (POS?), `Stop` sends STOP, each waiting for the reply.
///
/// A controller that does not answer within the timeout, refuses a request or closes
/// the connection makes the stage faulted (`Fault` says why): the connection is
/// closed, commands are dropped and `Read` keeps the last positions, and `Update`
/// reconnects at most once a second; the fault clears once the controller answers
/// again. So the control loop waits at most the timeout per period and learns why the
/// stage does not move.
class TcpStage : public StageDriver {
 public:
  /// @throws std::runtime_error naming the controller's address when it cannot be
  /// reached or its answers do not describe a stage (an odd number of axes, a travel
  /// whose min exceeds its max, a non-positive speed).
  explicit TcpStage(TcpStageOptions options);

  const StageLimits& Limits() const override { return limits_; }
  /// @throws std::invalid_argument when the count differs from the stage's fingers.
  void Command(std::span<const FingerTarget> setpoints) override;
  std::vector<Vec2> Read() const override { return positions_; }
  void Stop() override;
  void Update(double dt_s) override;
  std::optional<std::string> Fault() const override { return fault_; }

  /// "tcp:HOST:PORT".
  std::string address() const;
  /// The controller's answer to *IDN?.
  const std::string& identity() const { return identity_; }

 private:
  using Clock = std::chrono::steady_clock;
  /// Sends `request` and returns the values of its OK reply (`expected` of them, any
  /// number when negative).
  /// @throws std::runtime_error for no reply in time, an ERR or a malformed reply.
  std::vector<double> Ask(const std::string& request, int expected);
  /// Runs `request` through Ask; a failure makes the stage faulted. Whether it worked.
  bool AskOrFault(const std::string& request, int expected, std::vector<double>* values = nullptr);
  void Connect();
  void ReadPositions(const std::vector<double>& values);

  TcpStageOptions options_;
  std::optional<LineSocket> socket_;
  std::string identity_;
  StageLimits limits_;
  std::vector<Vec2> positions_;
  std::vector<Vec2> sent_targets_;  // the last MOV of each finger (none after a Stop)
  std::optional<std::string> fault_;
  Clock::time_point next_retry_;
};

}  // namespace microdex::device
