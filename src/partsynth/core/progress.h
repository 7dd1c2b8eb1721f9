#pragma once
/// A progress counter for loops over shapes, drawn as a bar on stderr only when stderr is a TTY
/// and not quiet. Its count is readable from any thread (the server's job status polls it).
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
  /// Advance by n steps (thread-safe).
  void tick(long n = 1);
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
  bool active_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point last_draw_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace partsynth
