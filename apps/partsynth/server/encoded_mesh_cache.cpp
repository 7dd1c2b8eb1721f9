#include "server/encoded_mesh_cache.h"

namespace partsynth::server {

void EncodedMeshCache::drop_older_than(long generation) {
  if (generation <= generation_) return;
  slots_.clear();
  lru_.clear();
  bytes_ = 0;
  generation_ = generation;
}

EncodedMeshCache::Entry EncodedMeshCache::get(long generation, int index,
                                              const std::function<Entry()>& make) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    drop_older_than(generation);
    if (generation == generation_) {
      const auto it = slots_.find(index);
      if (it != slots_.end()) {
        lru_.splice(lru_.begin(), lru_, it->second.pos);
        return it->second.entry;
      }
    }
  }
  Entry made = make();
  std::lock_guard<std::mutex> lock(mutex_);
  drop_older_than(generation);
  const size_t size = made.psm1 ? made.psm1->size() : 0;
  if (generation != generation_ || slots_.count(index) || size > max_bytes_) return made;
  while (bytes_ + size > max_bytes_ && !lru_.empty()) {
    const auto last = slots_.find(lru_.back());
    bytes_ -= last->second.entry.psm1 ? last->second.entry.psm1->size() : 0;
    slots_.erase(last);
    lru_.pop_back();
  }
  lru_.push_front(index);
  slots_.emplace(index, Slot{made, lru_.begin()});
  bytes_ += size;
  return made;
}

size_t EncodedMeshCache::bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

size_t EncodedMeshCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return slots_.size();
}

}  // namespace partsynth::server
