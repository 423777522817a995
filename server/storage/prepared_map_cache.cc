#include "server/storage/prepared_map_cache.h"

#include <algorithm>
#include <utility>

#include "wire/map_convert.h"

namespace psoloc {
namespace {

bool same_owner(const std::weak_ptr<const v1::Map>& a, const std::shared_ptr<const v1::Map>& b) {
  return !a.owner_before(b) && !b.owner_before(a);
}

Result<std::shared_ptr<const PreparedMap>> build(const v1::Map& source,
                                                 const DistanceConfig& distance) {
  Result<Map> map = from_proto(source);
  if (!map.ok()) return make_error("map: " + map.error());
  return prepare_map(std::move(map).value(), distance);
}

}  // namespace

Result<std::shared_ptr<const PreparedMap>> PreparedMapCache::get(
    const std::shared_ptr<const v1::Map>& source, const DistanceConfig& distance) {
  std::shared_ptr<Entry> entry;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    purge_locked();
    for (;;) {
      auto found = std::find_if(entries_.begin(), entries_.end(), [&](const auto& e) {
        return same_owner(e->source, source) && same_distance_structure(e->distance, distance);
      });
      if (found == entries_.end()) break;
      entry = *found;
      if (!entry->building) {
        if (std::shared_ptr<const PreparedMap> prepared = entry->prepared.lock()) return prepared;
        entries_.erase(found);  // freed since the purge above: build it again
        entry.reset();
        break;
      }
      built_.wait(lock, [&] { return !entry->building; });
      if (!entry->error.empty()) return make_error(entry->error);
      // Built (or freed again meanwhile): look it up once more.
      entry.reset();
    }
    entry = std::make_shared<Entry>();
    entry->source = source;
    entry->distance = distance;
    entry->building = true;
    entries_.push_back(entry);
  }

  Result<std::shared_ptr<const PreparedMap>> made = build(*source, distance);

  std::lock_guard<std::mutex> lock(mutex_);
  entry->building = false;
  if (made.ok()) {
    entry->prepared = *made;
    // Pin this one and unpin the older entries of the same map.
    for (const std::shared_ptr<Entry>& e : entries_) {
      if (e != entry && same_owner(e->source, source)) e->pinned.reset();
    }
    entry->pinned = *made;
  } else {
    entry->error = made.error();
    std::erase(entries_, entry);
  }
  built_.notify_all();
  return made;
}

void PreparedMapCache::purge() {
  std::lock_guard<std::mutex> lock(mutex_);
  purge_locked();
}

void PreparedMapCache::purge_locked() {
  std::erase_if(entries_, [](const std::shared_ptr<Entry>& e) {
    return !e->building && (e->source.expired() || e->prepared.expired());
  });
}

size_t PreparedMapCache::live_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<size_t>(std::count_if(entries_.begin(), entries_.end(), [](const auto& e) {
    return !e->building && !e->prepared.expired();
  }));
}

}  // namespace psoloc
