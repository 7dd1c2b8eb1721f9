#pragma once
/// An exploration session (thesis §4.4, §5.3): a working copy of one shape that the user edits,
/// over a collection whose originals never change and stay searchable, with undo and redo.
/// Every call is what a viewer would send; results are plain structs (see explore_json.h).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "partsynth/explore/best_fit.h"
#include "partsynth/explore/collection_context.h"
#include "partsynth/explore/edit_parameters.h"
#include "partsynth/explore/session_parts.h"
#include "partsynth/explore/session_shape.h"

namespace partsynth {

/// Settings of a session.
struct SessionOptions {
  int max_history = 256;  ///< states kept for undo (the oldest are dropped)
};

/// One state of the history: the shape and the selected edge.
struct SessionState {
  SessionShape shape;
  std::optional<EdgeSelection> selection;
  std::string action;  ///< what produced this state ("select shape chairs_0003", "set 0.5,-0.2", …)
};

class Session {
 public:
  /// A session on `collection`; select_shape must come first.
  explicit Session(std::shared_ptr<const CollectionContext> collection,
                   SessionOptions options = {});

  const CollectionContext& collection() const { return *ctx_; }
  std::shared_ptr<const CollectionContext> collection_ptr() const { return ctx_; }
  /// True once a shape has been selected.
  bool has_shape() const { return !states_.empty(); }
  /// The current state. @throws UsageError before a shape was selected.
  const SessionState& state() const;
  const SessionShape& shape() const { return state().shape; }
  const std::optional<EdgeSelection>& selection() const { return state().selection; }

  /// Start over from collection shape `index` (or the shape called `name`): a fresh working copy
  /// (thesis §5.3). Recorded in the history (undo returns to the previous shape).
  /// @throws UsageError for an unknown shape.
  void select_shape(int index);
  void select_shape(const std::string& name);

  /// Select the edge between parts p and q in that order (thesis §4.4); p is the part that moves
  /// and that an exchange replaces. @throws UsageError when not adjacent.
  EdgeSelection select_edge(int p, int q);
  /// Same with part references (indices or label names, see select_edge in session_shape.h).
  EdgeSelection select_edge(const std::string& p, const std::string& q);

  /// Slider edit of the selected edge (eq. 4.7–4.9; see set_edge_parameters).
  ParameterEdit set_parameters(const Eigen::VectorXd& y);
  /// Gizmo edit: the moving part's OBB was transformed to `moved` (see parameters_from_obb).
  ParameterEdit apply_gizmo(const Obb& moved);
  /// Gizmo edit given as a transform of the moving part's currently drawn OBB.
  ParameterEdit apply_gizmo(const Similarity& transform_of_drawn_obb);

  /// Best-fitting shapes (eq. 4.11–4.13) or, without options.all_relations, the shapes of the
  /// best-fitting edges of the selected relation (eq. 4.10), for the current parameters.
  std::vector<ShapeFit> best_fit_shapes(const BestFitOptions& options) const;
  /// Best-fitting edges of the selected edge's relation (eq. 4.10).
  std::vector<EdgeFit> best_fit_edges(const BestFitOptions& options) const;

  /// Part edits (thesis §4.4.2); see delete_edge, delete_part, copy_part, relabel_part.
  PartEdit delete_selected_edge();
  PartEdit delete_part(int part);
  PartEdit copy_part(int p, int q, const Similarity& transform,
                     std::optional<int> label = std::nullopt);
  PartEdit relabel_part(int part, int label);

  /// Make `shape` the current state (used by the synthesis stage, e.g. after an exchange), with
  /// an optional selection, recorded in the history as `action`.
  void commit(SessionShape shape, std::optional<EdgeSelection> selection, std::string action);

  bool can_undo() const { return cursor_ > 0; }
  bool can_redo() const { return cursor_ + 1 < static_cast<int>(states_.size()); }
  /// Step back / forward in the history; false when there is nothing to undo / redo.
  bool undo();
  bool redo();
  /// Number of states in the history.
  int history_size() const { return static_cast<int>(states_.size()); }
  /// Position of the current state in the history (−1 before a shape was selected).
  int cursor() const { return cursor_; }
  /// Number of states ever added to the history (dropped ones included): what a caller compares
  /// to count the states a call added.
  long states_added() const { return states_added_; }
  /// The current state replaces the `n` states before it in the history (at most all of them),
  /// so undo goes back past all of them at once: one continuous gesture — one slider drag, sent
  /// as many set_parameters steps — is one undo step.
  void merge_last(int n);

 private:
  SessionState& push(std::string action);
  const EdgeSelection& require_selection() const;

  std::shared_ptr<const CollectionContext> ctx_;
  SessionOptions options_;
  std::vector<SessionState> states_;
  int cursor_ = -1;
  long states_added_ = 0;
};

}  // namespace partsynth
