// `psoloc map put|get|ls|rm`: the maps a server hosts (MapService).

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "core/io/map_file.h"
#include "remote/client_map.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/server_options.h"
#include "wire/map_convert.h"

namespace psoloc {
namespace {

struct MapOptions {
  ConnectionOptions server;
  std::string name;
  std::string path;  // put: the map file; get: --out
};

// "walls, 13 walls" / "grid, 384 x 384 cells at 0.05 m".
std::string describe(const client::MapInfo& info) {
  if (info.kind == "grid") {
    return "grid, " + std::to_string(info.width) + " x " + std::to_string(info.height) +
           " cells at " + std::to_string(info.resolution_m) + " m";
  }
  return info.kind + ", " + std::to_string(info.walls) + " walls";
}

void run_put(const MapOptions& options) {
  // The server reads the file(s) with core/io's reader: the rules of every map upload.
  std::unique_ptr<client::Client> client = connect_client(options.server);
  client::StatusOr<client::PutMapResult> put = client->put_map_file(options.name, options.path);
  if (!put.ok()) {
    // A file that is not a map: the reader's one line names the file and what it expected.
    if (put.status().code == client::StatusCode::kInvalidArgument ||
        put.status().code == client::StatusCode::kNotFound) {
      throw CommandError(put.status().message);
    }
    throw_status("put map '" + options.name + "'", put.status());
  }
  std::printf("%s map '%s' (%s, %llu bytes)\n", put->replaced ? "replaced" : "created",
              options.name.c_str(), describe(put->info).c_str(),
              static_cast<unsigned long long>(put->info.size_bytes));
}

void run_get(const MapOptions& options) {
  std::unique_ptr<client::Client> client = connect_client(options.server);
  client::StatusOr<client::Map> fetched = client->get_map(options.name);
  if (!fetched.ok()) throw_status("get map '" + options.name + "'", fetched.status());
  if (options.path.empty()) {
    client::StatusOr<std::vector<client::MapInfo>> maps = client->list_maps();
    if (!maps.ok()) throw_status("list maps", maps.status());
    for (const client::MapInfo& info : *maps) {
      if (info.name != options.name) continue;
      std::printf("map '%s': %s, %llu bytes\n", options.name.c_str(), describe(info).c_str(),
                  static_cast<unsigned long long>(info.size_bytes));
      return;
    }
    throw CommandError("map '" + options.name + "' was deleted meanwhile");
  }
  Result<Map> map = from_client(*fetched);
  if (!map.ok()) throw CommandError("map '" + options.name + "' from the server: " + map.error());
  if (Status s = save_map(options.path, *map); !s.ok()) throw CommandError(s.error());
  std::printf("wrote map '%s' to %s\n", options.name.c_str(), options.path.c_str());
}

void run_ls(const MapOptions& options) {
  std::unique_ptr<client::Client> client = connect_client(options.server);
  client::StatusOr<std::vector<client::MapInfo>> maps = client->list_maps();
  if (!maps.ok()) throw_status("list maps", maps.status());
  if (maps->empty()) {
    std::printf("no maps\n");
    return;
  }
  std::printf("%-32s %12s  %s\n", "NAME", "BYTES", "KIND");
  for (const client::MapInfo& info : *maps) {
    std::printf("%-32s %12llu  %s\n", info.name.c_str(),
                static_cast<unsigned long long>(info.size_bytes), describe(info).c_str());
  }
}

void run_rm(const MapOptions& options) {
  std::unique_ptr<client::Client> client = connect_client(options.server);
  if (client::Status s = client->delete_map(options.name); !s.ok()) {
    throw_status("delete map '" + options.name + "'", s);
  }
  std::printf("deleted map '%s'\n", options.name.c_str());
}

}  // namespace

void add_map_command(CLI::App& app) {
  CLI::App* map =
      app.add_subcommand("map", "Maps: manage a server's (put, get, ls, rm) or build one (build)");
  map->require_subcommand(1);

  auto put = std::make_shared<MapOptions>();
  CLI::App* put_cmd = map->add_subcommand("put", "Upload a map file (creates or replaces NAME)");
  add_server_options(*put_cmd, put->server);
  put_cmd->add_option("NAME", put->name, "Map name on the server")->required();
  put_cmd->add_option("MAP", put->path, "Map YAML (wall map or map_server grid)")
      ->required()
      ->check(CLI::ExistingFile);
  put_cmd->callback([put] { run_put(*put); });

  auto get = std::make_shared<MapOptions>();
  CLI::App* get_cmd = map->add_subcommand("get", "Download a map (summary, or YAML with --out)");
  add_server_options(*get_cmd, get->server);
  get_cmd->add_option("NAME", get->name, "Map name on the server")->required();
  get_cmd->add_option("--out", get->path, "Write the map YAML here");
  get_cmd->callback([get] { run_get(*get); });

  auto ls = std::make_shared<MapOptions>();
  CLI::App* ls_cmd = map->add_subcommand("ls", "List the maps");
  add_server_options(*ls_cmd, ls->server);
  ls_cmd->callback([ls] { run_ls(*ls); });

  auto rm = std::make_shared<MapOptions>();
  CLI::App* rm_cmd = map->add_subcommand("rm", "Delete a map (fails while a session uses it)");
  add_server_options(*rm_cmd, rm->server);
  rm_cmd->add_option("NAME", rm->name, "Map name on the server")->required();
  rm_cmd->callback([rm] { run_rm(*rm); });
}

}  // namespace psoloc
