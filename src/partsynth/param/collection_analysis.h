#pragma once
/// The parameterization stage over a whole collection (thesis §4.3): graphs, spatial features per
/// adjacency edge, and the relations with their exploration parameters.
#include <string>
#include <vector>

#include "partsynth/graph/graph_options.h"
#include "partsynth/graph/shape_graph.h"
#include "partsynth/graph/spatial_features.h"
#include "partsynth/param/relation.h"

namespace partsynth {

/// All settings of the parameterization stage.
struct AnalysisOptions {
  GraphOptions graph;
  SpatialFeatureOptions features;
  RelationOptions relations;
  /// `graph` with the up direction of `features` (GraphOptions::up): what the graphs are built
  /// with, so one --up serves both.
  GraphOptions graph_options() const;
  /// Identifies the per-shape settings (graph + features) for the result cache.
  std::string shape_cache_key() const;
};

/// Feature vector x = (d_y, d_xz, θ, s) of every adjacency edge of `graph`, in edge order
/// (thesis §4.3.2; p is the part with the smaller label).
std::vector<Eigen::Vector4d> edge_features(const ShapeGraph& graph,
                                           const SpatialFeatureOptions& options = {});

/// A parameterized collection: per shape its graph and edge features, and the relations.
struct CollectionAnalysis {
  std::vector<std::string> shape_names;
  std::vector<ShapeGraph> graphs;
  std::vector<std::vector<Eigen::Vector4d>> features;  ///< [shape][edge]
  std::vector<Relation> relations;                     ///< sorted by (label_a, label_b)
  bool standardized = true;

  /// Index of the relation between labels a and b (either order), or −1.
  int find_relation(int a, int b) const;
  /// For every relation, its index and the position of (shape, edge) in its edge list, or −1.
  int relation_edge_index(int relation, int shape, int edge) const;
};

/// Fit one relation per label pair that is adjacent somewhere (thesis §4.3.3). Every
/// bottom-level edge counts (THESIS-NOTES 2); |A^i_lk| counts include the shapes without
/// such an edge (zeros), for eq. 4.12.
std::vector<Relation> fit_relations(const std::vector<ShapeGraph>& graphs,
                                    const std::vector<std::vector<Eigen::Vector4d>>& features,
                                    const RelationOptions& options = {});

}  // namespace partsynth
