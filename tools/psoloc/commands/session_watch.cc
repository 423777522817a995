// `psoloc session watch ID | --all`: a live terminal view of sessions on a server
// (status, pose, scan rate, compute time, dropped, localized share), refreshed in
// place on a terminal and printed as one block per refresh otherwise. It polls
// GetSession / ListSessions: rates and compute times are over the last refresh
// interval, from the counters' differences. (The end-to-end latency percentiles are
// on the HTTP port: the page and /api/v1/sessions.)

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <algorithm>
#include <cctype>

#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/server_options.h"
#include "wire/estimate_convert.h"

namespace psoloc {
namespace {

struct WatchOptions {
  ConnectionOptions server;
  std::string id;
  bool all = false;
  double interval_s = 1.0;
  unsigned count = 0;  // refreshes, 0 = until interrupted
};

// One session at one refresh, and what it did since the previous one.
struct Sample {
  std::chrono::steady_clock::time_point at;
  client::SessionInfo info;
};

std::string state_text(client::ServerSessionState state) {
  if (state == client::ServerSessionState::kUnspecified) return "-";
  return std::string(client::to_string(state));
}

// "LOCALIZED", as the server's logs and `psoloc localize` write it.
std::string status_text(client::LocalizationStatus status) {
  if (status == client::LocalizationStatus::kUnspecified) return "-";
  std::string text(client::to_string(status));
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

std::string row(const Sample& now, const Sample* before) {
  const client::SessionInfo& s = now.info;
  const client::SessionCounters& c = s.counters;
  const std::string status = status_text(s.last_status);
  char pose[64] = "        -        -       -";
  if (s.last_pose) {
    std::snprintf(pose, sizeof(pose), "%8.3f %8.3f %7.1f", s.last_pose->x, s.last_pose->y,
                  s.last_pose->theta * 180.0 / M_PI);
  }
  double rate = 0.0;
  double compute_ms = 0.0;
  if (before != nullptr) {
    const double dt = std::chrono::duration<double>(now.at - before->at).count();
    const client::SessionCounters& b = before->info.counters;
    if (dt > 0.0) rate = static_cast<double>(c.scans - b.scans) / dt;
    const uint64_t answered = c.answered - b.answered;
    if (answered > 0) compute_ms = (c.compute_ms - b.compute_ms) / static_cast<double>(answered);
  } else if (c.answered > 0) {
    compute_ms = c.compute_ms / static_cast<double>(c.answered);
  }
  // Of the estimates the robot received.
  const double localized_pct =
      c.answered > 0 ? 100.0 * static_cast<double>(c.localized) / static_cast<double>(c.answered)
                     : 0.0;
  char line[256];
  std::snprintf(line, sizeof(line), "%-8.8s %-14.14s %-9s %-14s %s %8.1f %9.2f %8llu %7.1f %%",
                s.id.c_str(), s.map_name.c_str(), state_text(s.state).c_str(), status.c_str(), pose,
                rate, compute_ms, static_cast<unsigned long long>(c.dropped), localized_pct);
  return line;
}

void run_watch(const WatchOptions& options) {
  if (options.all == !options.id.empty()) {
    throw CommandError("session watch: give a session ID or --all (not both)");
  }
  if (!(options.interval_s > 0.0) || !std::isfinite(options.interval_s)) {
    throw CommandError("--interval must be > 0 s");
  }
  std::unique_ptr<client::Client> client = connect_client(options.server);
  const bool in_place = ::isatty(STDOUT_FILENO) != 0;
  std::map<std::string, Sample> previous;
  bool seen = false;
  for (unsigned refresh = 0; options.count == 0 || refresh < options.count; ++refresh) {
    if (refresh > 0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(options.interval_s));
    }
    std::vector<client::SessionInfo> sessions;
    if (options.all) {
      client::StatusOr<std::vector<client::SessionInfo>> listed = client->list_sessions();
      if (!listed.ok()) throw_status("list sessions", listed.status());
      sessions = std::move(listed).value();
    } else {
      client::StatusOr<client::SessionInfo> info = client->get_session(options.id);
      if (!info.ok()) {
        // A session that was watched and then closed ends the watch normally.
        if (seen && info.status().code == client::StatusCode::kNotFound) {
          std::printf("session %s is gone (closed or expired)\n", options.id.c_str());
          return;
        }
        throw_status("get session " + options.id, info.status());
      }
      sessions.push_back(std::move(info).value());
      seen = true;
    }
    const auto now = std::chrono::steady_clock::now();
    const std::time_t wall = std::time(nullptr);
    char clock[16];
    std::strftime(clock, sizeof(clock), "%H:%M:%S", std::localtime(&wall));
    std::string screen = in_place ? "\033[H\033[J" : (refresh > 0 ? "\n" : "");
    screen += std::string("psoloc session watch  ") + options.server.address + "  every " +
              std::to_string(options.interval_s).substr(0, 4) + " s  " + clock + "\n";
    screen +=
        "ID       MAP            STATE     STATUS                X        Y   THETA  SCANS/S "
        "COMPUTE_MS  DROPPED LOCALIZED\n";
    std::map<std::string, Sample> current;
    for (client::SessionInfo& info : sessions) {
      Sample sample{now, std::move(info)};
      auto before = previous.find(sample.info.id);
      screen += row(sample, before == previous.end() ? nullptr : &before->second) + "\n";
      current.emplace(sample.info.id, std::move(sample));
    }
    if (sessions.empty()) screen += "no sessions\n";
    std::fputs(screen.c_str(), stdout);
    std::fflush(stdout);
    previous = std::move(current);
  }
}

}  // namespace

void add_session_watch_command(CLI::App& app) {
  CLI::App* session = app.get_subcommand("session");
  auto options = std::make_shared<WatchOptions>();
  CLI::App* watch = session->add_subcommand(
      "watch", "A live view of a session (or --all): status, pose, scan rate, compute time");
  add_server_options(*watch, options->server);
  watch->add_option("ID", options->id, "Session id");
  watch->add_flag("--all", options->all, "Every open session");
  watch->add_option("--interval", options->interval_s, "s between refreshes")
      ->capture_default_str();
  watch->add_option("--count", options->count, "Stop after N refreshes (0 = until Ctrl-C)")
      ->capture_default_str();
  watch->callback([options] { run_watch(*options); });
}

}  // namespace psoloc
