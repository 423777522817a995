#include "tests/support/child_process.h"

#include <fcntl.h>
#include <grp.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

namespace psoloc::testing {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kPollInterval{5};

ExitStatus decode(int wait_status) {
  ExitStatus status;
  if (WIFEXITED(wait_status)) {
    status.exited = true;
    status.code = WEXITSTATUS(wait_status);
  } else if (WIFSIGNALED(wait_status)) {
    status.signal = WTERMSIG(wait_status);
  }
  return status;
}

// Only async-signal-safe calls between fork and exec: the parent has threads.
[[noreturn]] void exec_child(const ChildOptions& options, int output_fd, char* const* argv) {
  sigset_t all;
  sigemptyset(&all);
  ::sigprocmask(SIG_SETMASK, &all, nullptr);
  for (int sig : {SIGINT, SIGTERM, SIGPIPE, SIGXFSZ}) ::signal(sig, SIG_DFL);
  if (::dup2(output_fd, STDOUT_FILENO) < 0 || ::dup2(output_fd, STDERR_FILENO) < 0) {
    ::_exit(kChildSetupFailed);
  }
  const int null_fd = ::open("/dev/null", O_RDONLY);
  if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
  if (options.max_file_bytes.has_value()) {
    ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG instead
    const rlimit limit{*options.max_file_bytes, *options.max_file_bytes};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(kChildSetupFailed);
  }
  if (options.run_as_gid.has_value() &&
      (::setgroups(0, nullptr) != 0 || ::setgid(*options.run_as_gid) != 0)) {
    ::_exit(kChildSetupFailed);
  }
  if (options.run_as_uid.has_value() && ::setuid(*options.run_as_uid) != 0) {
    ::_exit(kChildSetupFailed);
  }
  // After setuid, which clears the parent-death signal.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  ::execv(argv[0], argv);
  ::_exit(kChildSetupFailed);
}

}  // namespace

std::string ExitStatus::to_string() const {
  if (exited) return "exit code " + std::to_string(code);
  return "signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
}

std::optional<std::string> find_line(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  if (at == std::string::npos) return std::nullopt;
  const size_t begin = text.rfind('\n', at);
  const size_t start = begin == std::string::npos ? 0 : begin + 1;
  const size_t end = text.find('\n', at);
  if (end == std::string::npos) return std::nullopt;  // the line is not complete yet
  return text.substr(start, end - start);
}

Result<std::unique_ptr<ChildProcess>> ChildProcess::spawn(const ChildOptions& options) {
  if (options.argv.empty()) return make_error("ChildOptions.argv is empty");
  if (::access(options.argv[0].c_str(), X_OK) != 0) {
    return make_error("cannot execute " + options.argv[0] + ": " + std::strerror(errno));
  }
  const int fd =
      ::open(options.output_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    return make_error("cannot create " + options.output_file.string() + ": " +
                      std::strerror(errno));
  }
  std::vector<std::string> args = options.argv;  // stable storage for argv
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    const std::string error = std::strerror(errno);
    ::close(fd);
    return make_error("fork failed: " + error);
  }
  if (pid == 0) exec_child(options, fd, argv.data());
  ::close(fd);
  return std::unique_ptr<ChildProcess>(new ChildProcess(pid, options.output_file));
}

ChildProcess::~ChildProcess() {
  if (!exit_.has_value()) kill_and_wait();
}

bool ChildProcess::reap(bool block) {
  if (exit_.has_value()) return true;
  int wait_status = 0;
  pid_t r = 0;
  do {
    r = ::waitpid(pid_, &wait_status, block ? 0 : WNOHANG);
  } while (r < 0 && errno == EINTR);
  if (r == pid_) {
    exit_ = decode(wait_status);
    return true;
  }
  if (r < 0) {  // not our child any more: nothing to wait for
    exit_ = ExitStatus{};
    return true;
  }
  return false;
}

bool ChildProcess::send_signal(int signal) {
  if (reap(false)) return false;
  return ::kill(pid_, signal) == 0;
}

bool ChildProcess::running() { return !reap(false); }

std::optional<ExitStatus> ChildProcess::wait_for_exit(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (!reap(false)) {
    if (Clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(kPollInterval);
  }
  return exit_;
}

ExitStatus ChildProcess::kill_and_wait() {
  if (!reap(false)) {
    ::kill(pid_, SIGKILL);
    reap(true);
  }
  return *exit_;
}

std::string ChildProcess::output() const {
  std::ifstream in(output_file_, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::optional<std::string> ChildProcess::wait_for_line(const std::string& needle,
                                                       std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    if (std::optional<std::string> line = find_line(output(), needle)) return line;
    if (!running() || Clock::now() >= deadline) return find_line(output(), needle);
    std::this_thread::sleep_for(kPollInterval);
  }
}

std::optional<uint64_t> ChildProcess::rss_kib() const {
  std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) {
      std::istringstream fields(line.substr(6));
      uint64_t kib = 0;
      if (fields >> kib) return kib;
    }
  }
  return std::nullopt;
}

Ran run_to_exit(const std::vector<std::string>& argv, const std::filesystem::path& output_file,
                std::chrono::milliseconds timeout) {
  ChildOptions child;
  child.argv = argv;
  child.output_file = output_file;
  Result<std::unique_ptr<ChildProcess>> process = ChildProcess::spawn(child);
  if (!process.ok()) return {{}, process.error()};
  std::optional<ExitStatus> exit = (*process)->wait_for_exit(timeout);
  Ran ran{exit.value_or(ExitStatus{}), (*process)->output()};
  if (!exit) ran.output += "\n[still running at the timeout]";
  return ran;
}

}  // namespace psoloc::testing
