// Tested by tests/server/job_cancel_test.cpp (jobs run, report progress and cancel).
#include "server/job_runner.h"

#include <algorithm>
#include <exception>

#include "server/http_json.h"
#include "server/random_id.h"

namespace partsynth::server {

nlohmann::json JobStatus::to_json() const {
  return {{"job", id},
          {"kind", kind},
          {"state", state},
          {"progress", progress},
          {"message", message},
          {"error", error},
          {"cancel_requested", cancel_requested}};
}

void JobProgress::check_cancelled() const {
  if (cancel_requested()) throw JobCancelled();
}

/// Forwards a job's reports into its status.
class JobRunner::Reporter : public JobProgress {
 public:
  Reporter(JobRunner& runner, std::string id) : runner_(runner), id_(std::move(id)) {}
  void report(double fraction, const std::string& message) override {
    std::lock_guard<std::mutex> lock(runner_.mutex_);
    JobStatus& s = runner_.jobs_[id_];
    s.progress = std::clamp(fraction, 0.0, 1.0);
    s.message = message;
  }
  bool cancel_requested() const override {
    std::lock_guard<std::mutex> lock(runner_.mutex_);
    return runner_.jobs_[id_].cancel_requested;
  }

 protected:
  void forward(const Progress& counter) override {
    std::lock_guard<std::mutex> lock(runner_.mutex_);
    runner_.counters_.push_back(&counter);
    if (runner_.jobs_[id_].cancel_requested) counter.request_stop();
  }
  void forget(const Progress& counter) override {
    std::lock_guard<std::mutex> lock(runner_.mutex_);
    std::erase(runner_.counters_, &counter);
  }

 private:
  JobRunner& runner_;
  std::string id_;
};

JobRunner::~JobRunner() {
  if (thread_.joinable()) thread_.join();
}

std::string JobRunner::start(const std::string& kind, Work work) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!running_.empty())
    throw HttpError(409, "job " + running_ + " (" + jobs_[running_].kind + ") is still running");
  if (writes_ > 0) throw HttpError(409, "a shape is being written; try again");
  if (thread_.joinable()) thread_.join();  // the previous job has finished
  std::string id = random_hex_id();
  JobStatus& s = jobs_[id];
  s.id = id;
  s.kind = kind;
  s.message = "starting";
  running_ = id;
  thread_ = std::thread([this, id, work = std::move(work)] {
    Reporter reporter(*this, id);
    std::string error;
    bool cancelled = false;
    try {
      work(reporter);
    } catch (const Cancelled&) {
      cancelled = true;
      error = "cancelled before anything was written";
    } catch (const std::exception& e) {
      error = e.what();
      if (error.empty()) error = "the job failed";
    } catch (...) {
      error = "the job failed";
    }
    finish(id, error, cancelled);
  });
  return id;
}

void JobRunner::finish(const std::string& id, const std::string& error, bool cancelled) {
  std::lock_guard<std::mutex> lock(mutex_);
  JobStatus& s = jobs_[id];
  s.state = cancelled ? "cancelled" : error.empty() ? "done" : "failed";
  s.error = error;
  if (error.empty()) {
    // A job whose last report was its own summary at 1.0 keeps it; else "done".
    if (s.progress < 1.0) s.message = "done";
    s.progress = 1.0;
  }
  running_.clear();
}

std::optional<JobStatus> JobRunner::status(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = jobs_.find(id);
  if (it == jobs_.end()) return std::nullopt;
  return it->second;
}

std::optional<JobStatus> JobRunner::cancel(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = jobs_.find(id);
  if (it == jobs_.end()) return std::nullopt;
  if (it->second.state == "running") {
    it->second.cancel_requested = true;
    if (id == running_)
      for (const Progress* counter : counters_) counter->request_stop();
  }
  return it->second;
}

JobRunner::Write::Write(JobRunner& runner) : runner_(runner) {
  std::lock_guard<std::mutex> lock(runner_.mutex_);
  if (!runner_.running_.empty())
    throw HttpError(409, "a job is running; try again when it is done");
  ++runner_.writes_;
}

JobRunner::Write::~Write() {
  std::lock_guard<std::mutex> lock(runner_.mutex_);
  --runner_.writes_;
}

bool JobRunner::running() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !running_.empty();
}

}  // namespace partsynth::server
