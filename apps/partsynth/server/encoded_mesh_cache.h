#pragma once
/// Encoded (PSM1) collection meshes kept in memory for `partsynth serve`: a slider answer that
/// ships the new best fit's mesh, and the page's prefetch of the k best fits, read them here
/// instead of loading and encoding the shape from SQLite again (5–35 ms each; docs/BENCHMARKS.md
/// "Browser viewer"). Entries belong to one collection generation (CollectionState::generation:
/// an upload, removal, label change or analysis starts a new one and drops them all) and are
/// evicted least recently used beyond a byte budget. Thread-safe.
#include <cstddef>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

namespace partsynth::server {

class EncodedMeshCache {
 public:
  /// One encoded shape: its name and PSM1 bytes.
  struct Entry {
    std::string name;
    std::shared_ptr<const std::string> psm1;
  };

  /// Keeps at most `max_bytes` of encodings (one larger entry is still returned, not kept).
  explicit EncodedMeshCache(size_t max_bytes = size_t{256} << 20) : max_bytes_(max_bytes) {}

  /// The entry of shape `index` in collection generation `generation`; on a miss `make()` builds
  /// it (outside the lock: other shapes are served meanwhile) and it is kept when the generation
  /// is still the newest seen. Exceptions of `make` propagate and nothing is kept.
  Entry get(long generation, int index, const std::function<Entry()>& make);

  /// Bytes kept and entries kept (tests).
  size_t bytes() const;
  size_t size() const;

 private:
  using Lru = std::list<int>;  ///< shape indices, most recently used first
  struct Slot {
    Entry entry;
    Lru::iterator pos;
  };
  void drop_older_than(long generation);  ///< with the lock held

  size_t max_bytes_;
  mutable std::mutex mutex_;
  long generation_ = -1;
  std::unordered_map<int, Slot> slots_;
  Lru lru_;
  size_t bytes_ = 0;
};

}  // namespace partsynth::server
