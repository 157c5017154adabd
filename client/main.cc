// microdex: the command-line client. Each command lives in client/<name>_command.cc
// and is registered in kCommands below.
#include <algorithm>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "client/commands.h"
#include "client/lib/remote_client.h"

namespace microdex::cli {
namespace {

constexpr Command kCommands[] = {
    {"maps", "compute the maps M_k, D_k, I_k of an object, print their sizes, draw them",
     RunMapsCommand},
    {"plan", "plan the optimal in-hand rotation of an object and draw its storyboard",
     RunPlanCommand},
    {"experiment", "run a Monte-Carlo study of sticky vs non-sticky fingers (Fig. 11-14)",
     RunExperimentCommand},
    {"contour", "extract an object file from an image of the object (vision)",
     RunContourCommand},
    {"report", "execute the paper's two rotations on the simulated stage and report the errors",
     RunReportCommand},
    {"execute", "plan on the server and execute the plan on its device (DDS), print the errors",
     RunExecuteCommand},
    {"watch", "stream the device's tracked pose and goal updates through the server",
     RunWatchCommand},
    {"device", "send the server's device home or reset its simulated scene (object, pose, hand)",
     RunDeviceCommand},
    {"replay", "summarise and plot the recording of an execution that microdex-device wrote",
     RunReplayCommand},
};

std::string Usage() {
  std::string out =
      "usage: microdex <command> [flags]\n"
      "       microdex <command> --help\n\ncommands:\n";
  std::size_t width = 0;
  for (const Command& command : kCommands) width = std::max(width, command.name.size());
  for (const Command& command : kCommands) {
    out += "  " + std::string(command.name) + std::string(width - command.name.size() + 2, ' ') +
           std::string(command.summary) + "\n";
  }
  out += "\nexit statuses (every command; docs/exit-codes.md):\n" + ExitCodeTable() +
         "\ndocumentation: docs/cli.md (every command's flags), docs/formats.md, docs/model.md\n";
  return out;
}

int Main(const std::vector<std::string>& args) {
  if (args.empty()) {
    std::cerr << Usage();
    return kExitBadInput;
  }
  if (args[0] == "--help" || args[0] == "help") {
    std::cout << Usage();
    return kExitOk;
  }
  for (const Command& command : kCommands) {
    if (args[0] == command.name) {
      return command.run(std::span<const std::string>(args).subspan(1));
    }
  }
  throw std::invalid_argument("unknown command '" + args[0] + "' (see 'microdex --help')");
}

}  // namespace
}  // namespace microdex::cli

int main(int argc, char** argv) {
  using namespace microdex::cli;
  try {
    return Main(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::invalid_argument& e) {
    std::cerr << "microdex: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const nlohmann::json::exception& e) {
    // Every JSON that the client reads is user input (object, configuration).
    std::cerr << "microdex: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ExitError& e) {
    std::cerr << "microdex: error: " << e.what() << "\n";
    return e.code();
  } catch (const microdex::client::RemoteError& e) {
    // UNAVAILABLE: the server went away during the call.
    std::cerr << "microdex: error: " << e.what() << "\n";
    return e.code() == grpc::StatusCode::UNAVAILABLE ? kExitServerUnreachable : kExitServerError;
  } catch (const std::exception& e) {
    std::cerr << "microdex: error: " << e.what() << "\n";
    return kExitFailure;
  }
}
