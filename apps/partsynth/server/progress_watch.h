#pragma once
/// Forwards a core Progress counter (ticked by engine loops such as analyze_database) to a job's
/// status while the job's thread is busy in the engine: a watcher thread reads the counter every
/// interval and reports the fraction, so GET /api/jobs/{id} shows real progress.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include "partsynth/core/progress.h"

namespace partsynth::server {

class ProgressWatch {
 public:
  /// Called with (count, total) from the watcher thread, and once more by stop().
  using Report = std::function<void(long count, long total)>;

  /// Start watching `counter` (it must outlive this object or stop()).
  ProgressWatch(const Progress& counter, Report report,
                std::chrono::milliseconds interval = std::chrono::milliseconds(100));
  /// Stops the watcher (see stop()).
  ~ProgressWatch();
  ProgressWatch(const ProgressWatch&) = delete;
  ProgressWatch& operator=(const ProgressWatch&) = delete;

  /// Stop the watcher thread and report the final count once. Idempotent.
  void stop();

 private:
  void loop();

  const Progress& counter_;
  Report report_;
  std::chrono::milliseconds interval_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  long last_ = -1;  ///< last count reported (the watcher reports only changes)
  std::thread thread_;
};

}  // namespace partsynth::server
