#pragma once
/// Server-side exploration sessions (thesis §4.4, §5.3), kept in memory under random 128-bit ids
/// so a page reload with the same id resumes. Each session has its own mutex: requests on one
/// session run one at a time, different sessions run in parallel.
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "partsynth/explore/session.h"
#include "partsynth/synth/synth_script.h"

namespace partsynth::server {

/// One viewer session: the engine session and the script runner that applies the page's steps
/// to it (the same code as `partsynth synth --script`, docs/SCRIPT.md).
class ViewerSession {
 public:
  explicit ViewerSession(std::string id, std::shared_ptr<const CollectionContext> ctx);

  const std::string& id() const { return id_; }
  /// Held while a request reads or changes the session.
  std::mutex& mutex() { return mutex_; }
  Session& session() { return *session_; }
  ScriptRunner& runner() { return *runner_; }

  /// Run one validated step. A select_shape step while the session still uses an older
  /// collection context than `current` (an analyze job finished since) runs on a fresh session
  /// over `current`, which replaces this one only when the step succeeds (the history restarts).
  /// @throws UsageError as ScriptRunner::run_step.
  StepReport run_step(const ScriptStep& step,
                      const std::shared_ptr<const CollectionContext>& current);

  /// Around the steps of one request: `gesture` is its X-Gesture header ("" without). When a
  /// request continues the gesture of the request before it on this session (same id, and
  /// nothing changed the history in between), end_request merges the states it added with that
  /// gesture's state into one history entry: a slider drag is one undo step (docs/API.md).
  void begin_request(const std::string& gesture);
  void end_request();

  /// The state of docs/API.md (GET /api/sessions/{id}): has_shape, can_undo, can_redo, history,
  /// cursor, actions (of every state in the history), shape (session_shape_to_json) and
  /// last_fits.
  nlohmann::json state_json();

 private:
  std::string id_;
  std::mutex mutex_;
  std::unique_ptr<Session> session_;
  std::unique_ptr<ScriptRunner> runner_;
  /// The gesture of the last request, and the session's history as that request left it.
  struct Gesture {
    std::string id;
    const Session* session = nullptr;
    long states_added = 0;
    int cursor = -1;
    int history = 0;
  };
  Gesture last_gesture_;
  std::string request_gesture_;
  const Session* request_session_ = nullptr;
  bool continues_gesture_ = false;
  long added_before_ = 0;
};

class SessionStore {
 public:
  /// At most `capacity` sessions are kept; creating one more drops the least recently used.
  explicit SessionStore(size_t capacity = 256) : capacity_(capacity) {}

  /// A new session over `ctx` with a fresh random id (32 hex digits).
  std::shared_ptr<ViewerSession> create(std::shared_ptr<const CollectionContext> ctx);
  /// The session with `id`, or null.
  std::shared_ptr<ViewerSession> find(const std::string& id);
  size_t size() const;

 private:
  struct Entry {
    std::shared_ptr<ViewerSession> session;
    std::chrono::steady_clock::time_point last_used;
  };
  size_t capacity_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> sessions_;
};

}  // namespace partsynth::server
