#include "server/progress_watch.h"

namespace partsynth::server {

ProgressWatch::ProgressWatch(const Progress& counter, Report report,
                             std::chrono::milliseconds interval)
    : counter_(counter), report_(std::move(report)), interval_(interval) {
  thread_ = std::thread([this] { loop(); });
}

ProgressWatch::~ProgressWatch() { stop(); }

void ProgressWatch::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    const long c = counter_.count();
    if (c != last_) {
      last_ = c;
      lock.unlock();
      report_(c, counter_.total());
      lock.lock();
    }
    wake_.wait_for(lock, interval_, [this] { return stopping_; });
  }
}

void ProgressWatch::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  report_(counter_.count(), counter_.total());
}

}  // namespace partsynth::server
