// Tested by tests/server/session_api_test.cpp (sessions created, resumed and forgotten).
#include "server/session_store.h"

#include <algorithm>

#include "partsynth/explore/explore_json.h"
#include "server/random_id.h"

namespace partsynth::server {

ViewerSession::ViewerSession(std::string id, std::shared_ptr<const CollectionContext> ctx)
    : id_(std::move(id)),
      session_(std::make_unique<Session>(std::move(ctx))),
      runner_(std::make_unique<ScriptRunner>(*session_, "request")) {}

StepReport ViewerSession::run_step(const ScriptStep& step,
                                   const std::shared_ptr<const CollectionContext>& current) {
  if (step.op == "select_shape" && current && current != session_->collection_ptr()) {
    auto fresh = std::make_unique<Session>(current);
    auto fresh_runner = std::make_unique<ScriptRunner>(*fresh, "request");
    StepReport rep = fresh_runner->run_step(step);
    session_ = std::move(fresh);
    runner_ = std::move(fresh_runner);
    return rep;
  }
  return runner_->run_step(step);
}

void ViewerSession::begin_request(const std::string& gesture) {
  const Session& s = *session_;
  continues_gesture_ =
      !gesture.empty() && gesture == last_gesture_.id && last_gesture_.session == &s &&
      last_gesture_.states_added == s.states_added() && last_gesture_.cursor == s.cursor() &&
      last_gesture_.history == s.history_size();
  request_gesture_ = gesture;
  request_session_ = &s;
  added_before_ = s.states_added();
}

void ViewerSession::end_request() {
  Session& s = *session_;
  if (&s != request_session_) {  // a select_shape onto a newer analysis: a new history
    last_gesture_ = {};
    return;
  }
  const int added = static_cast<int>(s.states_added() - added_before_);
  if (!request_gesture_.empty() && added > 0) s.merge_last(continues_gesture_ ? added : added - 1);
  last_gesture_ = request_gesture_.empty() ? Gesture{}
                                           : Gesture{request_gesture_, &s, s.states_added(),
                                                     s.cursor(), s.history_size()};
}

nlohmann::json ViewerSession::state_json() {
  Session& s = *session_;
  nlohmann::json j = {{"session", id_},
                      {"has_shape", s.has_shape()},
                      {"can_undo", s.can_undo()},
                      {"can_redo", s.can_redo()},
                      {"history", s.history_size()}};
  // The actions of every state: walk to the first state and back (undo/redo only move the
  // history cursor; the mutex is held, so no request sees the walk).
  int cursor = 0;
  while (s.undo()) ++cursor;
  std::vector<std::string> actions;
  if (s.has_shape()) {
    actions.push_back(s.state().action);
    while (s.redo()) actions.push_back(s.state().action);
    for (int i = static_cast<int>(actions.size()) - 1; i > cursor; --i) s.undo();
  }
  j["cursor"] = s.has_shape() ? cursor : -1;
  j["actions"] = actions;
  j["shape"] = s.has_shape() ? session_shape_to_json(s.shape(), s.collection(),
                                                     s.selection() ? &*s.selection() : nullptr)
                             : nlohmann::json(nullptr);
  j["last_fits"] = shape_fits_to_json(runner_->last_fits(), s.collection());
  return j;
}

std::shared_ptr<ViewerSession> SessionStore::create(std::shared_ptr<const CollectionContext> ctx) {
  auto session = std::make_shared<ViewerSession>(random_hex_id(), std::move(ctx));
  std::lock_guard<std::mutex> lock(mutex_);
  if (sessions_.size() >= capacity_) {
    const auto oldest = std::min_element(
        sessions_.begin(), sessions_.end(),
        [](const auto& a, const auto& b) { return a.second.last_used < b.second.last_used; });
    sessions_.erase(oldest);
  }
  sessions_[session->id()] = {session, std::chrono::steady_clock::now()};
  return session;
}

std::shared_ptr<ViewerSession> SessionStore::find(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = sessions_.find(id);
  if (it == sessions_.end()) return nullptr;
  it->second.last_used = std::chrono::steady_clock::now();
  return it->second.session;
}

size_t SessionStore::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sessions_.size();
}

}  // namespace partsynth::server
