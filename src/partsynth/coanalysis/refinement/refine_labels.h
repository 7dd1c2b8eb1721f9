#pragma once
/// Refinement of an initial co-segmentation (beyond the thesis, which leaves it out of §4.2.3;
/// after Sidi et al. 2011 and, iterated, Meng et al. 2013): fit a statistical model of the face
/// features per label over the whole collection (label_feature_model.h), then per shape minimize
///   E(l) = Σ_f (a_f / ā) · (−log P(l_f | x_f)) + Σ_{(f,g) adjacent} w_fg [l_f ≠ l_g]
/// (data term area-weighted relative to the shape's mean face area; w_fg from face_smoothness.h)
/// by alpha expansion (alpha_expansion.h), re-estimate the model from the new labels, repeat.
#include <vector>

#include "partsynth/coanalysis/features/face_features.h"
#include "partsynth/coanalysis/refinement/alpha_expansion.h"
#include "partsynth/coanalysis/refinement/face_smoothness.h"
#include "partsynth/coanalysis/refinement/label_feature_model.h"
#include "partsynth/core/progress.h"
#include "partsynth/core/shape.h"

namespace partsynth {

struct RefinementOptions {
  /// Model fit + graph cut rounds; stops early when no label changes. 2 on the COSEG chairs:
  /// later rounds can let one label drift into another (the model is refitted on its own
  /// output), e.g. 0.96 → 0.86 at 5 rounds with pseudo-count 0.06 (docs/BENCHMARKS.md).
  int iterations = 2;
  LabelModelOptions model;
  SmoothnessOptions smoothness;
  AlphaExpansionOptions expansion;
};

/// Refined labels per shape (same label count; a label may vanish from a shape, never from the
/// whole collection: a round after which a label carried before is on no face is undone and the
/// refinement stops there — the number of labels is the user's choice, and a label model fitted
/// to its own output can otherwise let one label absorb another, e.g. all of them on the
/// built-in sample chairs with the label model's kernel at σ = 3 bins). Likewise a round after
/// which the labeling became degenerate (became_degenerate, evaluation/label_diagnostics.h) is
/// undone: on polygon soups the label model can otherwise spread one label over 89 % of the area.
/// Shapes run in parallel (TBB). One-face shapes and shapes without adjacency are labeled by the
/// data term alone. `progress` ticks once per shape and iteration.
/// @param initial  per shape a label in [0, num_labels) per face (e.g. the clustering output)
/// @throws UsageError for iterations < 0 (a user option), PreconditionError on mismatched sizes,
///         labels out of range, shapes without feature columns or other bad options.
std::vector<std::vector<int>> refine_labels(const std::vector<Shape>& shapes,
                                            const std::vector<FaceFeatures>& features,
                                            const std::vector<std::vector<int>>& initial,
                                            int num_labels, const RefinementOptions& options = {},
                                            Progress* progress = nullptr);

}  // namespace partsynth
