// Tested by tests/explore/edit_parameters_test.cpp (the in-memory analysis the edits run on).
#include "partsynth/param/analyze_collection.h"

#include <tbb/parallel_for.h>

#include "partsynth/graph/build_shape_graph.h"

namespace partsynth {

CollectionAnalysis analyze_collection(const Collection& collection,
                                      const AnalysisOptions& options) {
  CollectionAnalysis a;
  const GraphOptions graph_options = options.graph_options();
  const size_t n = collection.shapes.size();
  a.graphs.resize(n);
  a.features.resize(n);
  for (const Shape& s : collection.shapes) a.shape_names.push_back(s.name);
  tbb::parallel_for(size_t(0), n, [&](size_t i) {
    a.graphs[i] = build_shape_graph(collection.shapes[i], graph_options);
    a.features[i] = edge_features(a.graphs[i], options.features);
  });
  a.relations = fit_relations(a.graphs, a.features, options.relations);
  a.standardized = options.relations.standardized;
  return a;
}

}  // namespace partsynth
