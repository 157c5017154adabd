#include "tests/integration/cli_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "tests/integration/server_process.h"
#include "tests/integration/wait_until.h"

extern char** environ;

namespace microdex::testing {

namespace fs = std::filesystem;

CliRun RunCli(const fs::path& cwd, const std::vector<std::string>& args) {
  return RunProgram(cwd, MICRODEX_CLI_BIN, args);
}

CliRun RunProgram(const fs::path& cwd, const std::string& binary, const std::vector<std::string>& args) {
  const fs::path out = cwd / ".cli-stdout", err = cwd / ".cli-stderr";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> argv_text = {binary};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& arg : argv_text) argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + binary);
  int status = 0;
  const auto end = std::chrono::steady_clock::now() + Scaled(std::chrono::seconds(300));
  while (waitpid(pid, &status, WNOHANG) != pid) {
    if (std::chrono::steady_clock::now() > end) {
      ::kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = ReadFile(out);
  run.err = ReadFile(err);
  fs::remove(out);
  fs::remove(err);
  return run;
}

std::map<std::string, std::string> ReadTree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) {
      files[fs::relative(entry.path(), dir).string()] = ReadFile(entry.path());
    }
  }
  return files;
}

std::string MaskTimingLines(const std::string& text, const std::vector<std::string>& timing_markers) {
  std::istringstream lines(text);
  std::string masked;
  for (std::string line; std::getline(lines, line);) {
    for (const std::string& marker : timing_markers) {
      if (line.find(marker) != std::string::npos) {
        line = "<timing>";
        break;
      }
    }
    masked += line + "\n";
  }
  return masked;
}

}  // namespace microdex::testing
