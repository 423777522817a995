#include "server/storage/map_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "server/storage/map_file.h"
#include "server/storage/map_name.h"
#include "wire/map_convert.h"

namespace psoloc {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMapExtension = ".map";
constexpr const char* kTempExtension = ".tmp";

std::string errno_text() { return std::strerror(errno); }

Status write_all(int fd, const std::string& bytes) {
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return make_error("write failed: " + errno_text());
    }
    written += static_cast<size_t>(n);
  }
  return Status::Ok();
}

Status fsync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return make_error("cannot open " + dir.string() + ": " + errno_text());
  const int rc = ::fsync(fd);
  const std::string error = rc != 0 ? errno_text() : std::string();
  ::close(fd);
  if (rc != 0) return make_error("fsync " + dir.string() + " failed: " + error);
  return Status::Ok();
}

// Temp file in the same directory (so rename is atomic), write, fsync, rename,
// fsync the directory.
Status write_atomically(const fs::path& target, const std::string& bytes) {
  std::random_device device;
  const fs::path temp =
      target.parent_path() /
      fmt::format(".{}.{:08x}{}", target.filename().string(), device(), kTempExtension);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return make_error("cannot create " + temp.string() + ": " + errno_text());
  // Every error names the file, so a full or read-only --data-dir is obvious.
  Status status = write_all(fd, bytes);
  if (!status.ok()) status = make_error(temp.string() + ": " + status.error());
  if (status.ok() && ::fsync(fd) != 0) {
    status = make_error("fsync " + temp.string() + " failed: " + errno_text());
  }
  if (::close(fd) != 0 && status.ok()) {
    status = make_error("close " + temp.string() + " failed: " + errno_text());
  }
  if (status.ok() && ::rename(temp.c_str(), target.c_str()) != 0) {
    status = make_error("rename to " + target.string() + " failed: " + errno_text());
  }
  if (!status.ok()) {
    ::unlink(temp.c_str());
    return status;
  }
  return fsync_directory(target.parent_path());
}

Result<std::string> read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error("cannot open");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return make_error("read failed");
  return buffer.str();
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

Result<std::unique_ptr<MapStore>> MapStore::open(const fs::path& data_dir) {
  std::unique_ptr<MapStore> store(new MapStore(data_dir));
  if (data_dir.empty()) {
    spdlog::warn("map store: no --data-dir, maps are kept in memory only");
    return store;
  }
  std::error_code ec;
  fs::create_directories(data_dir, ec);
  if (ec) return make_error("cannot create data dir " + data_dir.string() + ": " + ec.message());
  if (!fs::is_directory(data_dir, ec)) {
    return make_error("data dir " + data_dir.string() + " is not a directory");
  }
  store->load_all();
  return store;
}

fs::path MapStore::file_for(const std::string& name) const {
  return data_dir_ / (name + kMapExtension);
}

void MapStore::load_all() {
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(data_dir_, ec)) {
    const std::string file = entry.path().filename().string();
    if (ends_with(file, kTempExtension)) {
      // A write that crashed before its rename; never a committed map.
      spdlog::warn("map store: removing stale temp file {}", entry.path().string());
      fs::remove(entry.path(), ec);
      continue;
    }
    if (!ends_with(file, kMapExtension) || !entry.is_regular_file(ec)) continue;
    const std::string name = file.substr(0, file.size() - std::strlen(kMapExtension));
    auto skip = [&](const std::string& why) {
      spdlog::error("map store: skipping {}: {}", entry.path().string(), why);
      skipped_.push_back(file);
    };
    if (Status s = validate_map_name(name); !s.ok()) {
      skip(s.error());
      continue;
    }
    Result<std::string> bytes = read_file(entry.path());
    if (!bytes.ok()) {
      skip(bytes.error());
      continue;
    }
    Result<v1::Map> map = decode_map_file(*bytes);
    if (!map.ok()) {
      skip(map.error());
      continue;
    }
    if (map->name() != name) {
      skip("the file holds map '" + map->name() + "'");
      continue;
    }
    if (Result<Map> core_map = from_proto(*map); !core_map.ok()) {
      skip(core_map.error());
      continue;
    }
    spdlog::info("map store: loaded map={} bytes={}", name, bytes->size());
    maps_[name] = std::make_shared<const v1::Map>(std::move(map).value());
  }
  if (ec) spdlog::error("map store: listing {} failed: {}", data_dir_.string(), ec.message());
}

Result<bool> MapStore::put(const v1::Map& map) {
  if (Status s = validate_map_name(map.name()); !s.ok()) return make_error(s.error());
  auto stored = std::make_shared<const v1::Map>(map);
  std::lock_guard<std::mutex> io_lock(io_mutex_);
  if (!data_dir_.empty()) {
    if (Status s = write_atomically(file_for(map.name()), encode_map_file(map)); !s.ok()) {
      return make_error("storing map '" + map.name() + "': " + s.error());
    }
  }
  std::lock_guard<std::mutex> lock(maps_mutex_);
  auto [it, inserted] = maps_.insert_or_assign(map.name(), std::move(stored));
  (void)it;
  return !inserted;
}

std::shared_ptr<const v1::Map> MapStore::get(const std::string& name) const {
  std::lock_guard<std::mutex> lock(maps_mutex_);
  auto it = maps_.find(name);
  return it == maps_.end() ? nullptr : it->second;
}

std::vector<v1::MapInfo> MapStore::list() const {
  std::lock_guard<std::mutex> lock(maps_mutex_);
  std::vector<v1::MapInfo> out;
  out.reserve(maps_.size());
  for (const auto& [name, map] : maps_) out.push_back(map_info(*map));
  return out;
}

Result<bool> MapStore::remove(const std::string& name) {
  std::lock_guard<std::mutex> io_lock(io_mutex_);
  {
    std::lock_guard<std::mutex> lock(maps_mutex_);
    if (maps_.find(name) == maps_.end()) return false;
  }
  if (!data_dir_.empty()) {
    const fs::path file = file_for(name);
    if (::unlink(file.c_str()) != 0 && errno != ENOENT) {
      return make_error("deleting " + file.string() + ": " + errno_text());
    }
    if (Status s = fsync_directory(data_dir_); !s.ok()) return make_error(s.error());
  }
  std::lock_guard<std::mutex> lock(maps_mutex_);
  maps_.erase(name);
  return true;
}

size_t MapStore::size() const {
  std::lock_guard<std::mutex> lock(maps_mutex_);
  return maps_.size();
}

}  // namespace psoloc
