#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include "device/core/simulation_errors.h"

namespace microdex::device {

/// Everything `microdex-device` is configured with (its flags).
struct DaemonConfig {
  int domain_id = -1;                 ///< DDS domain (required)
  std::string stage = "sim";          ///< the stage driver: "sim" or "tcp:HOST:PORT"
  double stage_timeout_ms = 250;      ///< a TCP stage controller's answer deadline
  bool allow_remote_stage = false;    ///< a TCP stage controller off loopback
  double rate_hz = 200;               ///< control loop rate
  double camera_hz = 10;              ///< camera frames (tracked poses) per second
  /// The tracker predicts each frame's pose from the commanded finger motion and
  /// searches around it (false: the former tracker, for comparison: its
  /// constant-velocity guess, no search).
  bool motion_prediction = true;
  double link_timeout_ms = 500;       ///< executor heartbeat timeout during a goal
  double feedback_hz = 20;            ///< feedback and stage state rate
  std::string object = "builtin:arbitrary";  ///< builtin:NAME or an object file
  std::string config_file;            ///< configuration JSON over the object's defaults
  double max_speed_um_per_s = 1000;   ///< the stage's speed limit
  double start_tolerance_um = 5;      ///< how far a goal may start from the fingers
  SimulationErrors errors;            ///< the simulation's error sources (defaults: issue 6)
  std::string ready_file;             ///< written once serving: "domain=N"
  std::string device_id = "microdex-device";  ///< the name in the device info
  std::string recordings_dir;         ///< where executions are recorded (empty: DefaultRecordingsDir)
  int recordings_keep = 100;          ///< the newest recordings kept; 0 records nothing
};

/// Parses the daemon's arguments (without the program name): `--domain N --stage
/// sim|tcp:HOST:PORT [--stage-timeout-ms X] [--allow-remote-stage] [--rate-hz X]
/// [--camera-hz X] [--link-timeout-ms X] [--feedback-hz X] [--object SPEC] [--config FILE]
/// [--max-speed-um-s X] [--start-tolerance-um X] [--tracker-prediction KIND]
/// [--radius-scale X] [--calibration-scale-error X] [--calibration-rotation-deg X]
/// [--repeatability X] [--no-errors] [--seed N] [--ready-file FILE] [--device-id NAME]
/// [--recordings DIR] [--recordings-keep N]`.
/// A TCP stage controller off 127.0.0.0/8 is refused without --allow-remote-stage.
/// @throws std::invalid_argument naming an unknown flag or a bad value.
DaemonConfig ParseDaemonArgs(std::span<const std::string> args);

/// The host and port of a `--stage tcp:HOST:PORT`, or nullopt for the simulated stage.
std::optional<std::pair<std::string, int>> TcpStageAddress(const std::string& stage);

/// The usage text of `microdex-device`.
std::string DaemonUsage();

}  // namespace microdex::device
