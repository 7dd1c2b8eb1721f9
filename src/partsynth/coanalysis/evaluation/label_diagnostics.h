#pragma once
/// What a co-analysis result looks like from outside (issue-level requirement: a degenerate
/// result must say so, not print a confident label count): per label the share of the shapes
/// that have it and its share of the collection's area, and warnings when the labeling is
/// degenerate — one label over most of the area, a label that only one or two shapes have,
/// shapes left with a single label. The CLI (`coanalyze`), its JSON report and the viewer's
/// co-analysis panel show these.
#include <string>
#include <vector>

#include "partsynth/core/shape.h"

namespace partsynth {

struct LabelDiagnosticsOptions {
  /// A shape has a label when the label covers at least this share of the shape's area.
  double presence_share = 0.01;
  /// Warn when one label covers more than this share of the collection's area (with >= 2 labels).
  double dominant_area_share = 0.8;
  /// Warn when a label is present in this many shapes or fewer (and in under half of them).
  int rare_shapes = 2;
};

struct LabelStatistics {
  std::string name;
  int shapes = 0;          ///< shapes that have the label (see presence_share)
  double shape_share = 0;  ///< shapes / collection's shapes
  double area_share = 0;   ///< the label's area / the collection's area
};

struct LabelDiagnostics {
  std::vector<LabelStatistics> labels;
  int single_label_shapes = 0;                     ///< shapes whose faces all carry one label
  std::vector<std::string> single_label_examples;  ///< up to 5 of their names
  std::vector<std::string> warnings;               ///< one sentence each; empty when not degenerate
  int dominant_labels = 0;                         ///< labels over dominant_area_share of the area
  int rare_labels = 0;                             ///< labels in rare_shapes shapes or fewer
  bool degenerate() const { return !warnings.empty(); }
};

/// The diagnostics of per-face `labels` (0..names.size()-1, per shape) on `shapes`.
/// @throws PreconditionError when the counts disagree or a label is out of range.
LabelDiagnostics diagnose_labels(const std::vector<Shape>& shapes,
                                 const std::vector<std::vector<int>>& labels,
                                 const std::vector<std::string>& names,
                                 const LabelDiagnosticsOptions& options = {});

/// One line for people: "NAME in S% of the shapes, A% of the area; …", then, when degenerate,
/// " — degenerate result: WARNING; WARNING" (the viewer's co-analysis panel shows it).
std::string describe_label_diagnostics(const LabelDiagnostics& d);

/// True when `after` is degenerate in a way `before` was not: a dominant label or more rare
/// labels appeared, or the shapes with a single label grew by more than 5 % of the collection.
/// (The refinement undoes a round for which this holds.)
bool became_degenerate(const LabelDiagnostics& before, const LabelDiagnostics& after,
                       int num_shapes);

}  // namespace partsynth
