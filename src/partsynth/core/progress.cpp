#include "partsynth/core/progress.h"

#include "partsynth/core/error.h"

#include <unistd.h>

#include <cstdio>
#include <mutex>

namespace partsynth {
namespace {
std::atomic<bool> g_enabled{true};
std::mutex g_draw_mutex;
}  // namespace

void set_progress_enabled(bool enabled) { g_enabled = enabled; }

Progress::Progress(std::string label, long total, bool visible)
    : label_(std::move(label)),
      total_(total),
      active_(visible && g_enabled && total > 0 && isatty(STDERR_FILENO)),
      last_draw_(std::chrono::steady_clock::now()),
      start_(last_draw_) {
  if (active_) draw(true);
}

Progress::~Progress() { done(); }

void Progress::tick(long n) {
  if (stop_requested()) throw Cancelled(label_ + ": stopped on request");
  count_ += n;
  if (active_) draw(false);
}

double Progress::fraction() const {
  if (total_ <= 0) return 0.0;
  const double f = static_cast<double>(count()) / static_cast<double>(total_);
  return f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f);
}

void Progress::done() {
  if (!active_ || finished_) return;
  finished_ = true;
  draw(true);
  std::lock_guard<std::mutex> lock(g_draw_mutex);
  std::fputc('\n', stderr);
}

void Progress::draw(bool force) {
  std::lock_guard<std::mutex> lock(g_draw_mutex);
  auto now = std::chrono::steady_clock::now();
  if (!force && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  long c = count_.load();
  if (c > total_) c = total_;
  const int width = 30;
  int filled = static_cast<int>(width * c / total_);
  double secs = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "\r%-10s [%.*s%*s] %ld/%ld %.1fs", label_.c_str(), filled,
               "##############################", width - filled, "", c, total_, secs);
  std::fflush(stderr);
}

}  // namespace partsynth
