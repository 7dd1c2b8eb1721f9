#pragma once
/// Running a long engine call from Python: the GIL released, the work on a worker thread, and
/// progress forwarded to a Python callback — at the start and end of every stage from the worker
/// (which takes the GIL for the call), in between every 100 ms from the calling thread, which also
/// watches for Ctrl-C.
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "partsynth/core/progress.h"

namespace partsynth::python {

/// What the worker and the calling thread share: the counter being ticked now, and whether the
/// caller asked to stop (the callback returned False or raised, or Ctrl-C).
class ProgressRelay {
 public:
  /// Called (from the worker) when a stage starts and ends: (stage, count, total).
  using StageHook = std::function<void(const std::string&, long, long)>;
  explicit ProgressRelay(StageHook hook) : hook_(std::move(hook)) {}

  /// Watch `counter` under the name `stage` until unwatch() (both from the worker; the counter
  /// must outlive the watch). `stoppable`: the loop ticking it may be stopped at its next tick
  /// (Progress::request_stop; not for loops whose bodies nest TBB algorithms).
  void watch(const Progress& counter, const std::string& stage, bool stoppable);
  void unwatch();
  /// @throws Cancelled when the caller asked to stop (call between steps).
  void check_stop() const;
  bool stop_requested() const { return stop_.load(); }

  /// Calling thread: the current stage, count and total; false when nothing is watched.
  bool read(std::string& stage, long& count, long& total) const;
  /// Ask to stop (forwarded at once to a stoppable counter).
  void request_stop();

 private:
  StageHook hook_;
  mutable std::mutex mutex_;
  const Progress* counter_ = nullptr;
  bool stoppable_ = false;
  std::string stage_;
  std::atomic<bool> stop_{false};
};

/// Watches a counter for the lifetime of the object (ProgressRelay::watch / unwatch).
class Watched {
 public:
  Watched(ProgressRelay& relay, const Progress& counter, const std::string& stage, bool stoppable)
      : relay_(relay) {
    relay_.watch(counter, stage, stoppable);
  }
  ~Watched() { relay_.unwatch(); }
  Watched(const Watched&) = delete;
  Watched& operator=(const Watched&) = delete;

 private:
  ProgressRelay& relay_;
};

/// Run `work` on a worker thread with the GIL released, calling `callback(stage, done, total)`
/// (when not None) as described above, only when the count changed. A callback that returns
/// False asks the work to stop at its next safe point (it then raises Cancelled; work that
/// finishes anyway returns normally); a callback that raises, or Ctrl-C, asks the same and its
/// exception is raised once the work has ended. `work` must not touch Python objects.
void run_long_call(const pybind11::object& callback,
                   const std::function<void(ProgressRelay&)>& work);

}  // namespace partsynth::python
