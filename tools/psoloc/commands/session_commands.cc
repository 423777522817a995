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

std::string status_name(client::LocalizationStatus status) {
  if (status == client::LocalizationStatus::kUnspecified) return "-";
  return std::string(client::to_string(status));
}

std::string state_name(client::ServerSessionState state) {
  return std::string(client::to_string(state));
}

void run_create(const SessionCommandOptions& options) {
  const client::SessionConfig config = to_client(resolve_config(options.config));
  std::unique_ptr<client::Client> client = connect_client(options.server);
  client::StatusOr<client::SessionInfo> info = client->create_session(options.map, config);
  if (!info.ok()) throw_status("create session on map '" + options.map + "'", info.status());
  std::printf("%s\n", info->id.c_str());
}

void run_ls(const SessionCommandOptions& options) {
  std::unique_ptr<client::Client> client = connect_client(options.server);
  client::StatusOr<std::vector<client::SessionInfo>> sessions = client->list_sessions();
  if (!sessions.ok()) throw_status("list sessions", sessions.status());
  if (sessions->empty()) {
    std::printf("no sessions\n");
    return;
  }
  std::printf("%-36s %-20s %-10s %8s %8s %-15s %8s\n", "ID", "MAP", "STATE", "SCANS", "ANSWERED",
              "LAST", "IDLE_S");
  for (const client::SessionInfo& s : *sessions) {
    std::printf("%-36s %-20s %-10s %8llu %8llu %-15s %8.1f\n", s.id.c_str(), s.map_name.c_str(),
                state_name(s.state).c_str(), static_cast<unsigned long long>(s.counters.scans),
                static_cast<unsigned long long>(s.counters.answered),
                status_name(s.last_status).c_str(), s.idle_seconds);
  }
}

void print_info(const client::SessionInfo& s) {
  const client::SessionCounters& c = s.counters;
  const client::Pose2 pose = s.last_pose.value_or(client::Pose2{});
  std::printf("id:          %s\n", s.id.c_str());
  std::printf("map:         %s\n", s.map_name.c_str());
  std::printf("state:       %s\n", state_name(s.state).c_str());
  std::printf("idle:        %.1f s\n", s.idle_seconds);
  std::printf("last status: %s\n", status_name(s.last_status).c_str());
  std::printf("last pose:   %.4f %.4f %.4f\n", pose.x, pose.y, pose.theta);
  std::printf("scans:       %llu\n", static_cast<unsigned long long>(c.scans));
  std::printf("answered:    %llu\n", static_cast<unsigned long long>(c.answered));
  std::printf("dropped:     %llu\n", static_cast<unsigned long long>(c.dropped));
  std::printf("rejected:    %llu\n", static_cast<unsigned long long>(c.rejected));
  std::printf("localized:   %llu\n", static_cast<unsigned long long>(c.localized));
  std::printf("unverified:  %llu\n", static_cast<unsigned long long>(c.unverified));
  std::printf("repeats:     %llu\n", static_cast<unsigned long long>(c.repeats));
  std::printf("compute:     %.1f ms\n", c.compute_ms);
}

void run_show(const SessionCommandOptions& options) {
  std::unique_ptr<client::Client> client = connect_client(options.server);
  client::StatusOr<client::SessionInfo> info = client->get_session(options.id);
  if (!info.ok()) throw_status("get session " + options.id, info.status());
  print_info(*info);
}

void run_close(const SessionCommandOptions& options) {
  std::unique_ptr<client::Client> client = connect_client(options.server);
  client::StatusOr<client::SessionInfo> info = client->close_session(options.id);
  if (!info.ok()) throw_status("close session " + options.id, info.status());
  std::printf("closed session %s after %llu scans\n", info->id.c_str(),
              static_cast<unsigned long long>(info->counters.scans));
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
