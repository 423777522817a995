#pragma once

// Progress: done/total, rate and ETA for long runs. On a TTY it redraws one line;
// otherwise (CI logs, pipes) it prints a plain line about every 10 % and at the end.

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace psoloc {

class Progress {
 public:
  // `out` may be null (silent). enabled = false is silent too.
  Progress(std::string label, size_t total, std::FILE* out = stdout, bool enabled = true);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void tick(size_t count = 1);
  // On a TTY, erases the bar so a line printed to the same terminal (stdout) does
  // not land in its middle; the next tick redraws it.
  void clear_line();
  // Prints the final line once (the destructor calls it too).
  void finish();

  size_t done() const { return done_; }
  size_t total() const { return total_; }

  // "3.2/s  ETA 00:07" style text for the current state (exposed for tests).
  static std::string format_line(const std::string& label, size_t done, size_t total,
                                 double elapsed_s, bool bar);

 private:
  void print(bool final_line);

  std::string label_;
  size_t total_ = 0;
  size_t done_ = 0;
  std::FILE* out_ = nullptr;
  bool tty_ = false;
  bool finished_ = false;
  size_t next_plain_report_ = 0;
  std::chrono::steady_clock::time_point start_;
  // A TTY redraw at most every kRedrawInterval: an offline run does thousands of
  // scans a second, and redrawing for each would cost more than the run.
  static constexpr std::chrono::milliseconds kRedrawInterval{100};
  std::chrono::steady_clock::time_point last_draw_{};
  bool drawn_ = false;  // the bar is on the terminal's current line
};

}  // namespace psoloc
