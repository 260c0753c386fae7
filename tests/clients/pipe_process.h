// Test helper: runs a binary with its stdin and stdout on pipes so a test can
// play a terminal user: wait for a prompt, type a line, read what came back.
// Reads wait with poll() up to a timeout (no sleeps). Not thread-safe.
#ifndef TTR_TESTS_CLIENTS_PIPE_PROCESS_H_
#define TTR_TESTS_CLIENTS_PIPE_PROCESS_H_

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "absl/time/clock.h"
#include "absl/time/time.h"

namespace testing_util {

class PipeProcess {
 public:
  // Starts argv (argv[0] a path); stderr goes to the test's stderr.
  explicit PipeProcess(const std::vector<std::string>& argv) {
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(in[0], 0);
      dup2(out[1], 1);
      close(in[1]);
      close(out[0]);
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
    close(in[0]);
    close(out[1]);
    to_child_ = in[1];
    from_child_ = out[0];
  }
  ~PipeProcess() {
    CloseInput();
    if (from_child_ >= 0) close(from_child_);
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  bool started() const { return pid_ > 0; }
  // Everything read so far.
  const std::string& output() const { return output_; }

  // Reads until the output after `from` contains `text` (returns true) or the
  // child closes its stdout or `timeout` passes (returns false).
  bool ReadUntil(const std::string& text, size_t from, absl::Duration timeout) {
    return ReadUntilAny({text}, from, timeout) == 0;
  }
  // Reads until the output after `from` contains one of `texts`; returns its index,
  // or -1 when the child closes its stdout or `timeout` passes first.
  int ReadUntilAny(const std::vector<std::string>& texts, size_t from, absl::Duration timeout) {
    const absl::Time deadline = absl::Now() + timeout;
    while (true) {
      for (size_t i = 0; i < texts.size(); ++i) {
        if (output_.find(texts[i], from) != std::string::npos) return static_cast<int>(i);
      }
      const int ms = static_cast<int>(absl::ToInt64Milliseconds(deadline - absl::Now()));
      if (ms <= 0) return -1;
      pollfd p{from_child_, POLLIN, 0};
      if (poll(&p, 1, ms) <= 0) return -1;
      char buffer[4096];
      const ssize_t n = read(from_child_, buffer, sizeof(buffer));
      if (n <= 0) return -1;
      output_.append(buffer, static_cast<size_t>(n));
    }
  }
  void Type(const std::string& line) {
    const std::string with_newline = line + "\n";
    (void)!write(to_child_, with_newline.data(), with_newline.size());
  }
  void CloseInput() {
    if (to_child_ >= 0) close(to_child_);
    to_child_ = -1;
  }
  // Waits for exit (after CloseInput) and returns the exit code, -1 on timeout.
  int Wait(absl::Duration timeout) {
    ReadUntil("\x01never\x01", 0, timeout);  // Drain until EOF.
    int status = 0;
    if (waitpid(pid_, &status, 0) != pid_) return -1;
    reaped_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
  int to_child_ = -1, from_child_ = -1;
  bool reaped_ = false;
  std::string output_;
};

}  // namespace testing_util

#endif  // TTR_TESTS_CLIENTS_PIPE_PROCESS_H_
