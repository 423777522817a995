#pragma once

// PreparedMapCache: one immutable PreparedMap (core map, distance field, search
// space) per (stored map, distance settings), shared by every session and
// LocalizeOnce call on it. Before it, every session converted the map and built its
// own field: ~42 MB and 1 s per building-preset session on Intel (issue 11).
//  - Built once: the first caller builds it outside the lock; concurrent callers for
//    the same key wait for that build and share its result (or its error).
//  - Keyed by the identity of the store's copy of the map (MapStore::get's
//    shared_ptr), so a replaced map gets new prepared maps and old sessions keep theirs.
//  - Lifetime: sessions hold the prepared map (shared_ptr). The cache itself keeps
//    the most recently built one per stored map alive while that map is in the store,
//    so a session created after all others closed does not rebuild it; other distance
//    settings are held weakly (freed with their last session), which bounds what
//    clients choosing odd settings can pin. Once the map is replaced or deleted and
//    the last session on it closes, its prepared maps are freed.
// Thread-safe.

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/localize/prepared_map.h"
#include "psoloc/v1/map_service.pb.h"

namespace psoloc {

class PreparedMapCache {
 public:
  // The prepared form of `source` (non-null, from MapStore::get) for `distance`.
  // Fails when the map does not convert or the distance structure cannot be built.
  Result<std::shared_ptr<const PreparedMap>> get(const std::shared_ptr<const v1::Map>& source,
                                                 const DistanceConfig& distance);

  // Drops entries whose map is gone from the store and from every handler (get()
  // does this too); the handlers call it after a map is replaced or deleted.
  void purge();

  // Prepared maps alive now (held by a session or pinned), for tests and logs.
  size_t live_count() const;

 private:
  struct Entry {
    std::weak_ptr<const v1::Map> source;  // compared by owner: no address reuse
    DistanceConfig distance;
    std::weak_ptr<const PreparedMap> prepared;
    std::shared_ptr<const PreparedMap> pinned;  // the newest entry of its map only
    bool building = false;
    std::string error;  // the build failed (waiters report it; the entry is dropped)
  };

  void purge_locked();

  mutable std::mutex mutex_;
  std::condition_variable built_;
  std::vector<std::shared_ptr<Entry>> entries_;
};

}  // namespace psoloc
