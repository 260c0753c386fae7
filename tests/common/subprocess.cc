#include "tests/common/subprocess.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"

extern char** environ;

namespace testing_util {

std::string BinaryPath(const std::string& name) {
  const char* dir = std::getenv("TTR_BIN_DIR");
  return absl::StrCat(dir != nullptr ? dir : "build/bin", "/", name);
}

absl::StatusOr<std::unique_ptr<Subprocess>> Subprocess::Spawn(const std::vector<std::string>& argv,
                                                              const std::vector<std::string>& env) {
  char log_template[] = "/tmp/ttr-test-XXXXXX";
  int fd = mkstemp(log_template);
  if (fd < 0) return absl::InternalError("mkstemp failed");
  close(fd);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_template, O_WRONLY | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) env_strings.push_back(*e);
  for (const std::string& e : env) env_strings.push_back(e);
  std::vector<char*> envp, args;
  for (auto& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::vector<std::string> argv_copy = argv;
  for (auto& a : argv_copy) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid;
  int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return absl::InternalError(absl::StrCat("posix_spawn ", argv[0], ": ", rc));
  return std::unique_ptr<Subprocess>(new Subprocess(pid, log_template));
}

Subprocess::~Subprocess() {
  if (!exited_) {
    kill(pid_, SIGKILL);
    int code;
    while (!Reap(&code)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  unlink(log_path_.c_str());
}

std::string Subprocess::Output() const {
  std::ifstream in(log_path_);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool Subprocess::Reap(int* code) {
  if (exited_) {
    *code = exit_code_;
    return true;
  }
  int status = 0;
  pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r != pid_) return false;
  exited_ = true;
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  *code = exit_code_;
  return true;
}

absl::StatusOr<std::string> Subprocess::WaitForOutput(const std::string& pattern,
                                                      absl::Duration timeout) {
  const std::regex re(pattern);
  const absl::Time deadline = absl::Now() + timeout;
  while (absl::Now() < deadline) {
    std::smatch m;
    const std::string out = Output();
    if (std::regex_search(out, m, re)) return m.size() > 1 ? m[1].str() : m[0].str();
    int code;
    if (Reap(&code)) {
      return absl::FailedPreconditionError(
          absl::StrCat("process exited with ", code, " before printing /", pattern, "/:\n", out));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return absl::DeadlineExceededError(
      absl::StrCat("no /", pattern, "/ within ", absl::FormatDuration(timeout), ":\n", Output()));
}

void Subprocess::Signal(int signo) {
  if (!exited_) kill(pid_, signo);
}

absl::StatusOr<int> Subprocess::WaitForExit(absl::Duration timeout) {
  const absl::Time deadline = absl::Now() + timeout;
  int code;
  while (absl::Now() < deadline) {
    if (Reap(&code)) return code;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return absl::DeadlineExceededError("process did not exit in time");
}

absl::StatusOr<StartedServer> StartServer(const std::string& binary,
                                          const std::vector<std::string>& extra_args,
                                          const std::vector<std::string>& env) {
  std::vector<std::string> argv = {BinaryPath(binary), "--address=127.0.0.1:0"};
  argv.insert(argv.end(), extra_args.begin(), extra_args.end());
  // Models built at setup live in <build>/models; point the servers there (through
  // the environment, which servers without those flags ignore) unless told otherwise.
  std::vector<std::string> full_env;
  if (const char* build = std::getenv("TTR_BUILD_DIR"); build != nullptr) {
    full_env.push_back(absl::StrCat("TTR_LANGUAGE_MODELS_DIR=", build, "/models"));
    full_env.push_back(absl::StrCat("TTR_CAPTIONING_MODELS_DIR=", build, "/models"));
  }
  full_env.insert(full_env.end(), env.begin(), env.end());
  auto process = Subprocess::Spawn(argv, full_env);
  if (!process.ok()) return process.status();
  auto port = (*process)->WaitForOutput(R"(listening on 127\.0\.0\.1:(\d+))", absl::Seconds(60));
  if (!port.ok()) return port.status();
  StartedServer server;
  server.process = std::move(*process);
  if (!absl::SimpleAtoi(*port, &server.port)) return absl::InternalError("bad port");
  return server;
}

}  // namespace testing_util
