// Tested by tests/explore/scenarios_test.cpp (every exploration scenario starts from one).
#include "partsynth/explore/collection_context.h"

#include <algorithm>
#include <cmath>

#include "partsynth/core/error.h"
#include "partsynth/core/log.h"
#include "partsynth/param/analyze_database.h"

namespace partsynth {

int CollectionContext::shape_index(const std::string& name) const {
  for (size_t i = 0; i < shapes.size(); ++i)
    if (shapes[i].name == name) return static_cast<int>(i);
  throw UsageError("no shape named '" + name + "' in the collection");
}

int CollectionContext::label_index(const std::string& name) const {
  if (auto i = labels.find(name)) return *i;
  std::string known;
  for (const auto& n : labels.names) known += (known.empty() ? "" : ", ") + n;
  throw UsageError("unknown label '" + name + "' (labels: " + known + ")");
}

std::optional<int> CollectionContext::first_shape_with_labels(
    const std::vector<int>& with, const std::vector<int>& without) const {
  for (size_t i = 0; i < analysis.graphs.size(); ++i) {
    const std::vector<int> present = analysis.graphs[i].labels_present();  // sorted
    auto has = [&](int l) { return std::binary_search(present.begin(), present.end(), l); };
    if (std::all_of(with.begin(), with.end(), has) &&
        std::none_of(without.begin(), without.end(), has))
      return static_cast<int>(i);
  }
  return std::nullopt;
}

std::string CollectionContext::relation_name(int r) const {
  const Relation& rel = analysis.relations.at(static_cast<size_t>(r));
  auto name = [&](int l) {
    return l >= 0 && l < labels.size() ? labels.names[l] : "label" + std::to_string(l);
  };
  return name(rel.label_a) + "-" + name(rel.label_b);
}

CollectionContext make_collection_context(Collection collection, CollectionAnalysis analysis,
                                          const SpatialFeatureOptions& features) {
  if (collection.shapes.size() != analysis.graphs.size())
    throw PreconditionError("collection has " + std::to_string(collection.shapes.size()) +
                            " shapes but the analysis " + std::to_string(analysis.graphs.size()));
  if (analysis.shape_names.empty())
    for (const Shape& s : collection.shapes) analysis.shape_names.push_back(s.name);
  for (size_t i = 0; i < collection.shapes.size(); ++i)
    if (analysis.shape_names[i] != collection.shapes[i].name)
      throw PreconditionError("analysis shape " + std::to_string(i) + " is '" +
                              analysis.shape_names[i] + "', collection shape is '" +
                              collection.shapes[i].name + "'");
  CollectionContext c;
  c.labels = std::move(collection.labels);
  c.shapes = std::move(collection.shapes);
  c.analysis = std::move(analysis);
  c.features = features;
  c.part_of_face.resize(c.shapes.size());
  for (size_t i = 0; i < c.shapes.size(); ++i) {
    Eigen::VectorXi pf = Eigen::VectorXi::Constant(c.shapes[i].num_faces(), -1);
    const ShapeGraph& g = c.analysis.graphs[i];
    for (size_t p = 0; p < g.parts.size(); ++p)
      for (int f : g.parts[p].faces)
        if (f >= 0 && f < pf.size()) pf[f] = static_cast<int>(p);
    c.part_of_face[i] = std::move(pf);
  }
  // The stored features must be those of these settings (e.g. the same up axis).
  for (size_t i = 0; i < c.shapes.size(); ++i) {
    const ShapeGraph& g = c.analysis.graphs[i];
    if (g.adjacency.empty() || c.analysis.features[i].size() != g.adjacency.size()) continue;
    const AdjacencyEdge& e = g.adjacency[0];
    const Eigen::Vector4d x =
        spatial_features(g.parts[e.p].obb, g.parts[e.q].obb, e.contact.normal(), features);
    if ((x - c.analysis.features[i][0]).cwiseAbs().maxCoeff() > 1e-6)
      warn("the stored features of shape " + c.shapes[i].name +
           " differ from features recomputed with these settings (another --up?)");
    break;
  }
  c.index = BestFitIndex(c.analysis);
  return c;
}

CollectionContext load_collection_context(const Database& db,
                                          const SpatialFeatureOptions& features) {
  CollectionAnalysis analysis = load_analysis(db);
  Collection collection = db.load_collection();
  return make_collection_context(std::move(collection), std::move(analysis), features);
}

}  // namespace partsynth
