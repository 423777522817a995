#include "tools/psoloc/run/progress.h"

#include <unistd.h>

#include <algorithm>

namespace psoloc {

namespace {

std::string format_duration(double seconds) {
  if (!(seconds >= 0.0) || seconds > 359999.0) return "--:--";
  const long total = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (total >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60,
                  total % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%02ld:%02ld", total / 60, total % 60);
  }
  return buffer;
}

}  // namespace

Progress::Progress(std::string label, size_t total, std::FILE* out, bool enabled)
    : label_(std::move(label)),
      total_(total),
      out_(enabled ? out : nullptr),
      start_(std::chrono::steady_clock::now()) {
  tty_ = out_ != nullptr && isatty(fileno(out_)) == 1;
  next_plain_report_ = std::max<size_t>(1, total_ / 10);
}

Progress::~Progress() { finish(); }

std::string Progress::format_line(const std::string& label, size_t done, size_t total,
                                  double elapsed_s, bool bar) {
  const double rate = elapsed_s > 0.0 ? static_cast<double>(done) / elapsed_s : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total - std::min(done, total)) / rate : -1.0;
  std::string text = label + " ";
  if (bar) {
    constexpr int kWidth = 24;
    const int filled = total > 0
                           ? static_cast<int>(kWidth * static_cast<double>(std::min(done, total)) /
                                              static_cast<double>(total))
                           : kWidth;
    text.append("[")
        .append(static_cast<size_t>(filled), '#')
        .append(static_cast<size_t>(kWidth - filled), '-')
        .append("] ");
  }
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, "%zu/%zu  %.2f/s  elapsed %s  ETA %s", done, total, rate,
                format_duration(elapsed_s).c_str(), format_duration(eta).c_str());
  return text + buffer;
}

void Progress::tick(size_t count) {
  done_ += count;
  if (out_ == nullptr || finished_) return;
  if (tty_) {
    const auto now = std::chrono::steady_clock::now();
    if (!drawn_ || now - last_draw_ >= kRedrawInterval || done_ >= total_) print(false);
  } else if (done_ >= next_plain_report_ && done_ < total_) {
    print(false);
    next_plain_report_ = done_ + std::max<size_t>(1, total_ / 10);
  }
}

void Progress::clear_line() {
  if (out_ == nullptr || !tty_ || !drawn_ || finished_) return;
  std::fprintf(out_, "\r\033[K");
  std::fflush(out_);
  drawn_ = false;
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (out_ != nullptr) print(true);
}

void Progress::print(bool final_line) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string line = format_line(label_, done_, total_, elapsed, tty_);
  if (tty_) {
    std::fprintf(out_, "\r%s\033[K%s", line.c_str(), final_line ? "\n" : "");
    drawn_ = !final_line;
    last_draw_ = std::chrono::steady_clock::now();
  } else {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  std::fflush(out_);
}

}  // namespace psoloc
