#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace microdex::device {

/// The line protocol of an external stage controller (device/README.md, "The TCP stage
/// protocol"): ASCII lines ending in '\n', one request and one reply at a time, in the
/// style of common piezo-stage controllers. Axes count from 1: finger f has axis 2f+1
/// (x) and 2f+2 (y), positions in um, stage frame.
///
///   *IDN?                  OK <name> <version>
///   AXES?                  OK <number of axes>
///   LIM? <axis>            OK <min um> <max um>
///   VEL?                   OK <speed limit um/s>
///   MOV <axis> <um> ...    OK            (targets of one or more axes)
///   POS?                   OK <um> ...   (every axis, in order)
///   STOP                   OK            (every axis halts where it is)
///
/// A request the controller refuses gets `ERR <code> <message>` (StageError).
namespace stage_protocol {

/// The error codes of an `ERR` reply.
enum class StageError {
  kUnknownCommand = 1,  ///< not one of the requests above
  kBadArgument = 2,     ///< a missing, extra or non-numeric argument, or no such axis
  kOutOfTravel = 3,     ///< a MOV target outside the axis's travel
  kLineTooLong = 4,     ///< a request longer than kMaxLineBytes
};

/// The longest line either side sends or accepts, bytes (the newline included).
inline constexpr std::size_t kMaxLineBytes = 4096;

/// A reply line: "OK" with its values, or "ERR <code> <message>".
std::string Ok(const std::vector<double>& values = {});
std::string Err(StageError code, std::string_view message);

/// The words of `line` split at spaces (no empty words).
std::vector<std::string> Words(std::string_view line);

/// `word` as a finite number, or nullopt.
std::optional<double> Number(std::string_view word);

/// The values of an "OK v1 v2 ..." reply to `request`, `expected` of them (any
/// number when negative).
/// @throws std::runtime_error naming the request and the reply when the reply is an
/// ERR, malformed, or has another number of values.
std::vector<double> ParseOk(std::string_view request, std::string_view reply, int expected);

}  // namespace stage_protocol
}  // namespace microdex::device
