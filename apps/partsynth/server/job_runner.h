#pragma once
/// Long work of `partsynth serve` (the parameterization, later the co-analysis) on a background
/// thread, one job at a time, so the server keeps answering while it runs (docs/API.md "Jobs").
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "partsynth/core/error.h"
#include "partsynth/core/progress.h"

namespace partsynth::server {

/// What a job reports while it runs.
class JobProgress {
 public:
  virtual ~JobProgress() = default;
  /// Progress in [0, 1] and a readable message ("analyzing 400 shapes").
  virtual void report(double fraction, const std::string& message) = 0;
  /// True once the job was asked to stop (DELETE /api/jobs/{id}); a job checks it between its
  /// steps and throws JobCancelled, and inside a step whose loop allows it the cancel reaches the
  /// engine's Progress counter (ForwardCancel), whose next tick throws Cancelled. A job's writes
  /// are one transaction, so a cancelled job leaves the database as it was.
  virtual bool cancel_requested() const = 0;
  /// Throw JobCancelled when cancel_requested().
  void check_cancelled() const;

 protected:
  friend class ForwardCancel;
  /// Forward a cancel to `counter` (at once when one was already asked for) until forget().
  virtual void forward(const Progress& counter) = 0;
  virtual void forget(const Progress& counter) = 0;
};

/// While alive, a cancel of the job is forwarded to `counter` the moment it is asked for
/// (Progress::request_stop): the engine loop that ticks the counter stops at its next tick. Only
/// for loops that allow it (see Progress::request_stop: no nested TBB algorithms in the body).
class ForwardCancel {
 public:
  ForwardCancel(JobProgress& job, const Progress& counter) : job_(job), counter_(counter) {
    job_.forward(counter_);
  }
  ~ForwardCancel() { job_.forget(counter_); }
  ForwardCancel(const ForwardCancel&) = delete;
  ForwardCancel& operator=(const ForwardCancel&) = delete;

 private:
  JobProgress& job_;
  const Progress& counter_;
};

/// Thrown by a job that stops because it was cancelled: its state becomes "cancelled" (as for
/// any partsynth::Cancelled, e.g. from an engine loop's Progress::tick).
class JobCancelled : public Cancelled {
 public:
  JobCancelled() : Cancelled("cancelled") {}
};

/// A job's status as GET /api/jobs/{id} answers it.
struct JobStatus {
  std::string id;
  std::string kind;
  std::string state = "running";  ///< "running", "done", "failed" or "cancelled"
  double progress = 0.0;
  std::string message;
  std::string error;
  bool cancel_requested = false;  ///< a cancel was asked for (the job stops at its next check)

  nlohmann::json to_json() const;
};

class JobRunner {
 public:
  using Work = std::function<void(JobProgress&)>;

  JobRunner() = default;
  /// Waits for a running job to finish.
  ~JobRunner();
  JobRunner(const JobRunner&) = delete;
  JobRunner& operator=(const JobRunner&) = delete;

  /// Start `work` as a job of `kind` on its own thread; returns the job id. An exception thrown
  /// by `work` fails the job with its message (Cancelled: state "cancelled"). A job that
  /// ends normally is "done" at progress 1 with message "done", or with its last message when
  /// it reported progress 1 itself (a summary). @throws HttpError 409 while another job runs
  /// or a request writes shapes (Write).
  std::string start(const std::string& kind, Work work);
  /// The status of job `id`, or nullopt.
  std::optional<JobStatus> status(const std::string& id) const;
  /// True while a job runs.
  bool running() const;
  /// Ask running job `id` to stop at its next check; returns its status (nullopt for no such
  /// job). A finished job is left as it is.
  std::optional<JobStatus> cancel(const std::string& id);

  /// A shape or label write of a request (upload, delete, painting, a new label), counted while
  /// the object lives: no job starts meanwhile (start() answers 409), so a write and a job never
  /// overlap — a job's view of the shapes is the one it writes its results for.
  class Write {
   public:
    explicit Write(JobRunner& runner);  ///< @throws HttpError 409 while a job runs
    ~Write();
    Write(const Write&) = delete;
    Write& operator=(const Write&) = delete;

   private:
    JobRunner& runner_;
  };

 private:
  class Reporter;
  void finish(const std::string& id, const std::string& error, bool cancelled);

  mutable std::mutex mutex_;
  std::map<std::string, JobStatus> jobs_;  ///< every job of this server (a few per session)
  std::string running_;                    ///< id of the running job, "" when idle
  std::vector<const Progress*> counters_;  ///< the running job's counters a cancel reaches
  int writes_ = 0;                         ///< Write objects alive
  std::thread thread_;
};

}  // namespace partsynth::server
