#pragma once

// ChildProcess: a test's child process (fork + exec) with stdout and stderr captured
// to a file, for fault tests that must kill, signal and restart a real binary.
// Waiting polls a condition (the log, waitpid) against a deadline; nothing sleeps
// as a stand-in for synchronization. The child gets PR_SET_PDEATHSIG(SIGKILL), so
// a crashed test never leaves a server running, and the destructor kills and reaps.

#include <sys/resource.h>
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace psoloc::testing {

struct ChildOptions {
  std::vector<std::string> argv;      // argv[0] is the executable's path
  std::filesystem::path output_file;  // stdout and stderr (truncated at spawn)
  // RLIMIT_FSIZE in bytes for the child, with SIGXFSZ ignored, so a write past it
  // fails with EFBIG: a "full disk" that works as root too.
  std::optional<rlim_t> max_file_bytes;
  // Drop to this uid/gid before exec (needs root), so file permissions bind.
  std::optional<uid_t> run_as_uid;
  std::optional<gid_t> run_as_gid;
};

// Exit code the child uses when its pre-exec set-up (rlimit, setuid, exec) failed.
inline constexpr int kChildSetupFailed = 126;

struct ExitStatus {
  bool exited = false;  // exited normally (code) rather than by a signal
  int code = 0;         // exit code, when exited
  int signal = 0;       // the terminating signal, when not exited
  std::string to_string() const;
};

class ChildProcess {
 public:
  static Result<std::unique_ptr<ChildProcess>> spawn(const ChildOptions& options);
  ~ChildProcess();  // SIGKILL and reap when still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  const std::filesystem::path& output_file() const { return output_file_; }

  // False when the process already ended (and was reaped).
  bool send_signal(int signal);
  // Reaps the child if it has exited; true while it runs.
  bool running();
  // The exit status, or nullopt if the child still runs after `timeout`.
  std::optional<ExitStatus> wait_for_exit(std::chrono::milliseconds timeout);
  // SIGKILL, then reap.
  ExitStatus kill_and_wait();

  // Everything the child wrote so far.
  std::string output() const;
  // The first output line containing `needle`; nullopt at the timeout or when the
  // child exits without writing it.
  std::optional<std::string> wait_for_line(const std::string& needle,
                                           std::chrono::milliseconds timeout);
  // VmRSS from /proc/<pid>/status, KiB; nullopt once the process is gone.
  std::optional<uint64_t> rss_kib() const;

 private:
  ChildProcess(pid_t pid, std::filesystem::path output_file)
      : pid_(pid), output_file_(std::move(output_file)) {}
  bool reap(bool block);

  pid_t pid_;
  std::filesystem::path output_file_;
  std::optional<ExitStatus> exit_;
};

// The first line of `text` containing `needle`, without its newline.
std::optional<std::string> find_line(const std::string& text, const std::string& needle);

// A program run to its end: how it exited and what it wrote.
struct Ran {
  ExitStatus exit;
  std::string output;  // stdout and stderr
};

// Runs argv to its end (at most `timeout`), writing its output to `output_file`.
Ran run_to_exit(const std::vector<std::string>& argv, const std::filesystem::path& output_file,
                std::chrono::milliseconds timeout = std::chrono::seconds(120));

inline bool succeeded(const Ran& ran) { return ran.exit.exited && ran.exit.code == 0; }

}  // namespace psoloc::testing
