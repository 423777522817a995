// `psoloc session create|ls|show|close`: localization sessions on a server.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "remote/client_config.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/config_options.h"
#include "tools/psoloc/run/server_options.h"

namespace psoloc {
namespace {

struct SessionCommandOptions {
  ConnectionOptions server;
  std::string id;
  std::string map;
  ConfigOptions config;
};

const char* state_name(v1::SessionState state) {
  switch (state) {
    case v1::SESSION_OPEN:
      return "open";
    case v1::SESSION_STREAMING:
      return "streaming";
    default:
      return "unspecified";
  }
}

const char* status_name(v1::LocalizationStatus status) {
  switch (status) {
    case v1::STATUS_NEED_MORE_DATA:
      return "need_more_data";
    case v1::STATUS_LOCALIZED:
      return "localized";
    case v1::STATUS_UNVERIFIED:
      return "unverified";
    case v1::STATUS_LOST:
      return "lost";
    case v1::STATUS_AMBIGUOUS:
      return "ambiguous";
    default:
      return "-";
  }
}

void run_create(const SessionCommandOptions& options) {
  const client::SessionConfig config = to_client(resolve_config(options.config));
  std::unique_ptr<client::Client> client = connect_client(options.server);
  client::StatusOr<v1::SessionInfo> info = client->create_session(options.map, config);
  if (!info.ok()) throw_status("create session on map '" + options.map + "'", info.status());
  std::printf("%s\n", info->id().c_str());
}

void run_ls(const SessionCommandOptions& options) {
  std::unique_ptr<client::Client> client = connect_client(options.server);
  client::StatusOr<std::vector<v1::SessionInfo>> sessions = client->list_sessions();
  if (!sessions.ok()) throw_status("list sessions", sessions.status());
  if (sessions->empty()) {
    std::printf("no sessions\n");
    return;
  }
  std::printf("%-36s %-20s %-10s %8s %8s %-15s %8s\n", "ID", "MAP", "STATE", "SCANS", "ANSWERED",
              "LAST", "IDLE_S");
  for (const v1::SessionInfo& s : *sessions) {
    std::printf("%-36s %-20s %-10s %8llu %8llu %-15s %8.1f\n", s.id().c_str(), s.map_name().c_str(),
                state_name(s.state()), static_cast<unsigned long long>(s.counters().scans()),
                static_cast<unsigned long long>(s.counters().answered()),
                status_name(s.last_status()), s.idle_seconds());
  }
}

void print_info(const v1::SessionInfo& s) {
  const v1::SessionCounters& c = s.counters();
  std::printf("id:          %s\n", s.id().c_str());
  std::printf("map:         %s\n", s.map_name().c_str());
  std::printf("state:       %s\n", state_name(s.state()));
  std::printf("idle:        %.1f s\n", s.idle_seconds());
  std::printf("last status: %s\n", status_name(s.last_status()));
  std::printf("last pose:   %.4f %.4f %.4f\n", s.last_pose().x(), s.last_pose().y(),
              s.last_pose().theta());
  std::printf("scans:       %llu\n", static_cast<unsigned long long>(c.scans()));
  std::printf("answered:    %llu\n", static_cast<unsigned long long>(c.answered()));
  std::printf("dropped:     %llu\n", static_cast<unsigned long long>(c.dropped()));
  std::printf("rejected:    %llu\n", static_cast<unsigned long long>(c.rejected()));
  std::printf("localized:   %llu\n", static_cast<unsigned long long>(c.localized()));
  std::printf("unverified:  %llu\n", static_cast<unsigned long long>(c.unverified()));
  std::printf("repeats:     %llu\n", static_cast<unsigned long long>(c.repeats()));
  std::printf("compute:     %.1f ms\n", c.compute_ms());
}

void run_show(const SessionCommandOptions& options) {
  std::unique_ptr<client::Client> client = connect_client(options.server);
  client::StatusOr<v1::SessionInfo> info = client->get_session(options.id);
  if (!info.ok()) throw_status("get session " + options.id, info.status());
  print_info(*info);
}

void run_close(const SessionCommandOptions& options) {
  std::unique_ptr<client::Client> client = connect_client(options.server);
  client::StatusOr<v1::SessionInfo> info = client->close_session(options.id);
  if (!info.ok()) throw_status("close session " + options.id, info.status());
  std::printf("closed session %s after %llu scans\n", info->id().c_str(),
              static_cast<unsigned long long>(info->counters().scans()));
}

}  // namespace

void add_session_command(CLI::App& app) {
  CLI::App* session = app.add_subcommand("session", "Manage localization sessions on a server");
  session->require_subcommand(1);

  auto create = std::make_shared<SessionCommandOptions>();
  CLI::App* create_cmd = session->add_subcommand("create", "Open a session; prints its id");
  add_server_options(*create_cmd, create->server);
  create_cmd->add_option("--map", create->map, "Map name on the server")->required();
  add_config_options(*create_cmd, create->config);
  create_cmd->callback([create] { run_create(*create); });

  auto ls = std::make_shared<SessionCommandOptions>();
  CLI::App* ls_cmd = session->add_subcommand("ls", "List the open sessions");
  add_server_options(*ls_cmd, ls->server);
  ls_cmd->callback([ls] { run_ls(*ls); });

  auto show = std::make_shared<SessionCommandOptions>();
  CLI::App* show_cmd = session->add_subcommand("show", "A session's state and counters");
  add_server_options(*show_cmd, show->server);
  show_cmd->add_option("ID", show->id, "Session id")->required();
  show_cmd->callback([show] { run_show(*show); });

  auto close = std::make_shared<SessionCommandOptions>();
  CLI::App* close_cmd = session->add_subcommand("close", "End a session");
  add_server_options(*close_cmd, close->server);
  close_cmd->add_option("ID", close->id, "Session id")->required();
  close_cmd->callback([close] { run_close(*close); });
}

}  // namespace psoloc
