// Test helper: starts a project binary as a child process with its stderr in a
// temporary file, waits for a log line, signals it and collects its exit code.
// The destructor kills a child that is still running. Not thread-safe.
#ifndef TTR_TESTS_COMMON_SUBPROCESS_H_
#define TTR_TESTS_COMMON_SUBPROCESS_H_

#include <sys/types.h>

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"

namespace testing_util {

// build/bin/<name>, from TTR_BIN_DIR (set by CTest).
std::string BinaryPath(const std::string& name);

class Subprocess {
 public:
  // Starts argv[0] (a path) with argv; `env` entries "K=V" are added to the
  // environment.
  static absl::StatusOr<std::unique_ptr<Subprocess>> Spawn(const std::vector<std::string>& argv,
                                                           const std::vector<std::string>& env = {});
  ~Subprocess();

  pid_t pid() const { return pid_; }
  // Everything the child wrote to stderr and stdout so far.
  std::string Output() const;
  // Waits until the output matches `pattern` (RE2-free: a std::regex with one
  // capture group) and returns the group. Fails if the child exits first.
  absl::StatusOr<std::string> WaitForOutput(const std::string& pattern, absl::Duration timeout);
  // Sends `signo`.
  void Signal(int signo);
  // Waits for exit; returns the exit code, or 128+signal when killed.
  absl::StatusOr<int> WaitForExit(absl::Duration timeout);

 private:
  Subprocess(pid_t pid, std::string log_path) : pid_(pid), log_path_(std::move(log_path)) {}
  bool Reap(int* code);

  pid_t pid_;
  std::string log_path_;
  bool exited_ = false;
  int exit_code_ = -1;
};

// Starts a server binary on 127.0.0.1:0 with `extra_args` and returns it with the
// port it bound (read from its "listening on HOST:PORT" line).
struct StartedServer {
  std::unique_ptr<Subprocess> process;
  int port = 0;
  std::string address() const { return "127.0.0.1:" + std::to_string(port); }
};
absl::StatusOr<StartedServer> StartServer(const std::string& binary,
                                          const std::vector<std::string>& extra_args = {},
                                          const std::vector<std::string>& env = {});

}  // namespace testing_util

#endif  // TTR_TESTS_COMMON_SUBPROCESS_H_
