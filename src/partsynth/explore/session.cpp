#include "partsynth/explore/session.h"

#include <cstdio>

#include "partsynth/core/error.h"
#include "partsynth/explore/copy_part.h"
#include "partsynth/explore/delete_edge.h"
#include "partsynth/explore/relabel_part.h"

namespace partsynth {

Session::Session(std::shared_ptr<const CollectionContext> collection, SessionOptions options)
    : ctx_(std::move(collection)), options_(options) {
  if (!ctx_) throw PreconditionError("session: no collection");
}

const SessionState& Session::state() const {
  if (states_.empty()) throw UsageError("no shape selected (select a shape first)");
  return states_[static_cast<size_t>(cursor_)];
}

SessionState& Session::push(std::string action) {
  SessionState next = state();
  next.action = std::move(action);
  states_.resize(static_cast<size_t>(cursor_ + 1));  // drop the redo tail
  states_.push_back(std::move(next));
  if (static_cast<int>(states_.size()) > std::max(options_.max_history, 1))
    states_.erase(states_.begin());
  cursor_ = static_cast<int>(states_.size()) - 1;
  ++states_added_;
  return states_.back();
}

void Session::merge_last(int n) {
  n = std::min(n, cursor_);
  if (n <= 0) return;
  states_.erase(states_.begin() + (cursor_ - n), states_.begin() + cursor_);
  cursor_ -= n;
}

const EdgeSelection& Session::require_selection() const {
  const auto& s = state().selection;
  if (!s) throw UsageError("no edge selected (select an edge first)");
  return *s;
}

void Session::select_shape(int index) {
  SessionShape shape = session_shape_from_collection(*ctx_, index);
  commit(std::move(shape), std::nullopt,
         "select shape " + ctx_->shapes[static_cast<size_t>(index)].name);
}

void Session::select_shape(const std::string& name) { select_shape(ctx_->shape_index(name)); }

EdgeSelection Session::select_edge(int p, int q) {
  const EdgeSelection s = partsynth::select_edge(shape(), p, q);
  push("select edge " + std::to_string(p) + ":" + std::to_string(q)).selection = s;
  return s;
}

EdgeSelection Session::select_edge(const std::string& p, const std::string& q) {
  const EdgeSelection s = partsynth::select_edge(shape(), *ctx_, p, q);
  push("select edge " + p + ":" + q).selection = s;
  return s;
}

ParameterEdit Session::set_parameters(const Eigen::VectorXd& y) {
  const EdgeSelection sel = require_selection();
  SessionShape next = shape();
  ParameterEdit edit = set_edge_parameters(next, *ctx_, sel, y);
  std::string what = "set parameters";
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.6g", i ? "," : " ", y[i]);
    what += buf;
  }
  push(what).shape = std::move(next);
  return edit;
}

ParameterEdit Session::apply_gizmo(const Obb& moved) {
  const EdgeSelection sel = require_selection();
  SessionShape next = shape();
  ParameterEdit edit = parameters_from_obb(next, *ctx_, sel, moved);
  push("gizmo").shape = std::move(next);
  return edit;
}

ParameterEdit Session::apply_gizmo(const Similarity& T) {
  const EdgeSelection sel = require_selection();
  const int m = moving_part(shape().graph, sel);
  return apply_gizmo(transform_obb(shape().display_obbs[static_cast<size_t>(m)], T));
}

std::vector<EdgeFit> Session::best_fit_edges(const BestFitOptions& o) const {
  const EdgeSelection& sel = require_selection();
  const SessionShape& s = shape();
  const int r = s.edge_relation[static_cast<size_t>(sel.edge)];
  if (r < 0)
    throw UsageError("best fit: the selected edge's label pair does not occur in the collection");
  const Relation& rel = ctx_->analysis.relations[static_cast<size_t>(r)];
  if (rel.num_params == 0)
    throw UsageError("best fit: relation " + ctx_->relation_name(r) +
                     " has no exploration parameters");
  return nearest_edges(rel, s.parameters[static_cast<size_t>(sel.edge)], o.k, o.exclude_shape);
}

std::vector<ShapeFit> Session::best_fit_shapes(const BestFitOptions& o) const {
  if (!o.all_relations) {
    // Shapes of the best edges, each shape once (its best edge).
    BestFitOptions wide = o;
    wide.k = std::max(o.k, 1) * 8 + 16;
    std::vector<ShapeFit> out;
    for (;;) {
      const std::vector<EdgeFit> edges = best_fit_edges(wide);
      out.clear();
      std::vector<bool> seen(static_cast<size_t>(ctx_->num_shapes()), false);
      for (const EdgeFit& e : edges) {
        if (seen[static_cast<size_t>(e.shape)]) continue;
        seen[static_cast<size_t>(e.shape)] = true;
        out.push_back({e.shape, e.distance});
        if (static_cast<int>(out.size()) == o.k) return out;
      }
      if (static_cast<int>(edges.size()) < wide.k) return out;  // every edge seen
      wide.k *= 4;
    }
  }
  const std::vector<double> q = ctx_->index.encode(session_tallies(shape(), *ctx_));
  return ctx_->index.nearest(q.data(), o.omega, o.k, o.exclude_shape);
}

PartEdit Session::delete_selected_edge() {
  const EdgeSelection sel = require_selection();
  SessionShape next = shape();
  PartEdit edit = partsynth::delete_edge(next, *ctx_, sel);
  SessionState& st = push("delete edge");
  st.shape = std::move(next);
  st.selection.reset();
  return edit;
}

PartEdit Session::delete_part(int part) {
  SessionShape next = shape();
  PartEdit edit = partsynth::delete_part(next, *ctx_, part);
  SessionState& st = push("delete part " + std::to_string(part));
  st.shape = std::move(next);
  st.selection.reset();
  return edit;
}

PartEdit Session::copy_part(int p, int q, const Similarity& T, std::optional<int> label) {
  SessionShape next = shape();
  PartEdit edit = partsynth::copy_part(next, *ctx_, p, q, T, label);
  SessionState& st = push("copy part " + std::to_string(p) + " onto " + std::to_string(q));
  st.shape = std::move(next);
  st.selection = partsynth::select_edge(st.shape, edit.added_parts[0], q);
  return edit;
}

PartEdit Session::relabel_part(int part, int label) {
  SessionShape next = shape();
  PartEdit edit = partsynth::relabel_part(next, *ctx_, part, label);
  std::optional<EdgeSelection> sel = state().selection;
  if (sel) {  // keep the same parts selected (the stored orientation may have flipped)
    const int m = moving_part(shape().graph, *sel), a = anchor_part(shape().graph, *sel);
    sel = partsynth::select_edge(next, m, a);
  }
  SessionState& st = push("relabel part " + std::to_string(part));
  st.shape = std::move(next);
  st.selection = sel;
  return edit;
}

void Session::commit(SessionShape shape, std::optional<EdgeSelection> selection,
                     std::string action) {
  if (states_.empty()) {
    states_.push_back({std::move(shape), selection, std::move(action)});
    cursor_ = 0;
    ++states_added_;
    return;
  }
  SessionState& st = push(std::move(action));
  st.shape = std::move(shape);
  st.selection = selection;
}

bool Session::undo() {
  if (!can_undo()) return false;
  --cursor_;
  return true;
}

bool Session::redo() {
  if (!can_redo()) return false;
  ++cursor_;
  return true;
}

}  // namespace partsynth
