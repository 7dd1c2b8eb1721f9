#pragma once
/// The unchanging originals an exploration session searches (thesis §5.3): the collection's
/// shapes, their analysis (graphs, features, relations) and the best-fit index.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "partsynth/core/collection.h"
#include "partsynth/explore/best_fit.h"
#include "partsynth/graph/spatial_features.h"
#include "partsynth/param/collection_analysis.h"
#include "partsynth/store/database.h"

namespace partsynth {

/// Read-only data shared by every session on one collection. Shapes, graphs and relations are
/// indexed alike (shape i of `shapes` has graph analysis.graphs[i]).
struct CollectionContext {
  LabelSet labels;
  std::vector<Shape> shapes;
  CollectionAnalysis analysis;
  SpatialFeatureOptions features;             ///< the feature settings the analysis was made with
  std::vector<Eigen::VectorXi> part_of_face;  ///< per shape: #F part index (−1: in no part)
  BestFitIndex index;

  int num_shapes() const { return static_cast<int>(shapes.size()); }
  /// Index of the shape called `name`. @throws UsageError naming the shape when it is unknown.
  int shape_index(const std::string& name) const;
  /// Index of the label called `name`. @throws UsageError when unknown.
  int label_index(const std::string& name) const;
  /// The first shape (lowest index) whose graph has every label of `with` and none of
  /// `without` (label indices), or nullopt when no shape has.
  std::optional<int> first_shape_with_labels(const std::vector<int>& with,
                                             const std::vector<int>& without = {}) const;
  /// "back-seat" for relation r.
  std::string relation_name(int relation) const;
};

/// Assemble the context from a collection and its analysis (same shapes, same order) and build
/// the best-fit index. @throws PreconditionError when the two do not match (count or names).
CollectionContext make_collection_context(Collection collection, CollectionAnalysis analysis,
                                          const SpatialFeatureOptions& features = {});

/// Load shapes and analysis of an analyzed database (load_analysis + load_collection).
/// @throws UsageError when the database is not analyzed or stale; StoreError when unreadable.
CollectionContext load_collection_context(const Database& db,
                                          const SpatialFeatureOptions& features = {});

}  // namespace partsynth
