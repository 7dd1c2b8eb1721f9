#pragma once
/// A progress counter for loops over shapes, drawn as a bar on stderr only when stderr is a TTY
/// and not quiet. Its count is readable from any thread (the server's job status polls it), and
/// an observer can ask the loop that ticks it to stop (the server's job cancel).
#include <atomic>
#include <chrono>
#include <string>

namespace partsynth {

/// Global switch set by the CLI's --quiet.
void set_progress_enabled(bool enabled);

class Progress {
 public:
  /// @param label  what is being done ("import"); @param total  number of steps;
  /// @param visible  false: count only, never draw (a counter read through count()).
  Progress(std::string label, long total, bool visible = true);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /// Advance by n steps (thread-safe). @throws Cancelled once request_stop() was called, so the
  /// loop that ticks stops at its next step (its transactions roll back as on any error).
  void tick(long n = 1);
  /// Ask the loop ticking this counter to stop at its next tick() (thread-safe, const: a watcher
  /// may ask). Not for loops whose bodies nest TBB algorithms (TBB cancels those silently).
  void request_stop() const { stop_.store(true, std::memory_order_relaxed); }
  /// True once request_stop() was called.
  bool stop_requested() const { return stop_.load(std::memory_order_relaxed); }
  /// Finish the bar (also done by the destructor).
  void done();
  /// Steps counted so far (thread-safe; may exceed total() when a caller over-ticks).
  long count() const { return count_.load(std::memory_order_relaxed); }
  /// The number of steps given at construction.
  long total() const { return total_; }
  /// count() / total() clamped to [0, 1] (0 when total() <= 0).
  double fraction() const;

 private:
  void draw(bool force);
  std::string label_;
  long total_;
  std::atomic<long> count_{0};
  mutable std::atomic<bool> stop_{false};
  bool active_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point last_draw_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace partsynth
