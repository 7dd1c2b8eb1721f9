#pragma once
/// A progress bar on stderr for loops over shapes: drawn only when stderr is a TTY and not quiet.
#include <atomic>
#include <chrono>
#include <string>

namespace partsynth {

/// Global switch set by the CLI's --quiet.
void set_progress_enabled(bool enabled);

class Progress {
 public:
  /// @param label  what is being done ("import"); @param total  number of steps.
  Progress(std::string label, long total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /// Advance by n steps (thread-safe).
  void tick(long n = 1);
  /// Finish the bar (also done by the destructor).
  void done();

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
