#pragma once

// MapStore: the maps a server hosts, kept in memory and (with a data directory)
// persisted one file per map as <name>.map (format: map_file.h). Writes are atomic:
// temp file in the same directory, write, fsync, rename, fsync the directory. At
// start every *.map file is reloaded; a corrupt, truncated or unknown file is logged
// and skipped. Thread-safe.

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "psoloc/v1/map_service.pb.h"

namespace psoloc {

class MapStore {
 public:
  // An empty data_dir keeps maps in memory only. The directory is created if missing.
  static Result<std::unique_ptr<MapStore>> open(const std::filesystem::path& data_dir);

  // Stores (durably, when persistent) or replaces the map; the name must already be
  // valid (validate_map_name) and the map valid. Returns whether it replaced one.
  Result<bool> put(const v1::Map& map);
  // nullptr when unknown. Holders keep their copy even if the map is replaced.
  std::shared_ptr<const v1::Map> get(const std::string& name) const;
  std::vector<v1::MapInfo> list() const;  // sorted by name
  // False when there was no such map.
  Result<bool> remove(const std::string& name);

  size_t size() const;
  const std::filesystem::path& data_dir() const { return data_dir_; }
  // Files skipped at load (corrupt etc.), for logs and tests.
  const std::vector<std::string>& skipped_files() const { return skipped_; }

 private:
  explicit MapStore(std::filesystem::path data_dir) : data_dir_(std::move(data_dir)) {}
  void load_all();
  std::filesystem::path file_for(const std::string& name) const;

  std::filesystem::path data_dir_;
  std::mutex io_mutex_;  // serializes file writes and deletes
  mutable std::mutex maps_mutex_;
  std::map<std::string, std::shared_ptr<const v1::Map>> maps_;
  std::vector<std::string> skipped_;
};

}  // namespace psoloc
