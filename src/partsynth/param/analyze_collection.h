#pragma once
/// The parameterization stage (thesis §4.3) of an in-memory collection, without a database:
/// what tests, benchmarks and generated collections use.
#include "partsynth/core/collection.h"
#include "partsynth/param/analyze_database.h"
#include "partsynth/param/collection_analysis.h"

namespace partsynth {

/// Shape graphs (build_shape_graph, in parallel over shapes), edge features and relations of every
/// shape of `collection` — the same computation as analyze_database, in memory.
CollectionAnalysis analyze_collection(const Collection& collection,
                                      const AnalysisOptions& options = {});

}  // namespace partsynth
