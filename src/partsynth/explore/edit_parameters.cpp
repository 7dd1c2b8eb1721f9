#include "partsynth/explore/edit_parameters.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

std::string values_text(const Eigen::VectorXd& v) {
  std::string s;
  char buf[32];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.6g", i ? ", " : "", v[i]);
    s += buf;
  }
  return s;
}

}  // namespace

void check_selection(const SessionShape& shape, const EdgeSelection& s) {
  if (s.edge < 0 || s.edge >= shape.num_edges())
    throw UsageError("no edge selected (or edge " + std::to_string(s.edge) + " out of range)");
}

ParameterEdit set_edge_parameters(SessionShape& shape, const CollectionContext& ctx,
                                  const EdgeSelection& sel, const Eigen::VectorXd& y) {
  check_selection(shape, sel);
  const size_t se = static_cast<size_t>(sel.edge);
  const int r = shape.edge_relation[se];
  const AdjacencyEdge& edge = shape.graph.adjacency[se];
  const std::string edge_name =
      part_description(shape, ctx, edge.p) + " - " + part_description(shape, ctx, edge.q);
  if (r < 0)
    throw UsageError("edge " + edge_name + ": its label pair does not occur in the collection");
  const Relation& rel = ctx.analysis.relations[static_cast<size_t>(r)];
  if (rel.num_params == 0)
    throw UsageError("relation " + ctx.relation_name(r) + " has no exploration parameters (" +
                     rel.note + ")");
  if (y.size() != rel.num_params)
    throw UsageError("relation " + ctx.relation_name(r) + " has " + std::to_string(rel.num_params) +
                     " parameter(s), got " + std::to_string(y.size()) + " value(s)");
  if (!y.array().isFinite().all()) throw UsageError("parameter values must be finite numbers");

  ParameterEdit out;
  out.edge = sel.edge;
  out.requested = y;
  out.parameters = rel.clamp_scores(y);
  out.clamped = (out.parameters - y).cwiseAbs().maxCoeff() > 0.0;
  if (out.clamped)
    out.notices.push_back("parameters (" + values_text(y) + ") of " + ctx.relation_name(r) +
                          " clamped to the score range: (" + values_text(out.parameters) + ")");
  out.delta = out.parameters - shape.parameters[se];

  // Symmetric propagation: every edge between P = sym(p) and Q = sym(q).
  const std::vector<int> P = shape.graph.symmetric_group(edge.p);
  const std::vector<int> Q = shape.graph.symmetric_group(edge.q);
  out.edges.push_back(sel.edge);
  for (int e = 0; e < shape.num_edges(); ++e) {
    const AdjacencyEdge& a = shape.graph.adjacency[static_cast<size_t>(e)];
    if (e != sel.edge && std::binary_search(P.begin(), P.end(), a.p) &&
        std::binary_search(Q.begin(), Q.end(), a.q) &&
        shape.edge_relation[static_cast<size_t>(e)] == r)
      out.edges.push_back(e);
  }
  std::vector<bool> moved(shape.graph.parts.size(), false);
  for (int e : out.edges) {
    const size_t k = static_cast<size_t>(e);
    const AdjacencyEdge& a = shape.graph.adjacency[k];
    if (e == sel.edge) {
      shape.parameters[k] = out.parameters;
    } else {
      const Eigen::VectorXd want = shape.parameters[k] + out.delta;
      shape.parameters[k] = rel.clamp_scores(want);
      if ((shape.parameters[k] - want).cwiseAbs().maxCoeff() > 0.0)
        out.notices.push_back("propagated parameters of edge " + std::to_string(a.p) + ":" +
                              std::to_string(a.q) + " clamped to the score range");
    }
    // eq. 4.7, clamped to the relation's feature range (thesis §4.4.1).
    const Eigen::Vector4d target =
        rel.clamp_features(shape.base_features[k] +
                           rel.feature_change(shape.parameters[k] - shape.base_parameters[k]));
    shape.features[k] = target;
    const int m = sel.reversed ? a.q : a.p;
    const int anchor = sel.reversed ? a.p : a.q;
    if (moved[static_cast<size_t>(m)]) continue;
    moved[static_cast<size_t>(m)] = true;
    const FeatureMove fm =
        obb_for_features(shape.graph.parts[static_cast<size_t>(m)].obb,
                         shape.graph.parts[static_cast<size_t>(anchor)].obb, !sel.reversed,
                         a.contact.normal(), a.contact.center, target, ctx.features);
    ObbMove mv;
    mv.part = m;
    mv.edge = e;
    mv.anchor = anchor;
    mv.obb = fm.obb;
    mv.transform = fm.transform;
    mv.features = fm.features;
    mv.rotation_skipped = fm.rotation_skipped;
    if (fm.rotation_skipped)
      out.notices.push_back("edge " + std::to_string(a.p) + ":" + std::to_string(a.q) +
                            ": angle change not shown (the aligned OBB axes are parallel, no "
                            "rotation axis)");
    shape.display_obbs[static_cast<size_t>(m)] = fm.obb;
    out.moves.push_back(mv);
  }
  return out;
}

ParameterEdit parameters_from_obb(SessionShape& shape, const CollectionContext& ctx,
                                  const EdgeSelection& sel, const Obb& moved) {
  check_selection(shape, sel);
  const size_t se = static_cast<size_t>(sel.edge);
  const int r = shape.edge_relation[se];
  if (r < 0) throw UsageError("the selected edge's label pair does not occur in the collection");
  const Relation& rel = ctx.analysis.relations[static_cast<size_t>(r)];
  if (rel.num_params == 0)
    throw UsageError("relation " + ctx.relation_name(r) + " has no exploration parameters");
  if (!moved.center.array().isFinite().all() || !moved.axes.array().isFinite().all() ||
      !moved.half_extents.array().isFinite().all() || !(moved.diameter() > 0.0))
    throw UsageError("gizmo: the transformed OBB must be finite with a non-zero size");
  const AdjacencyEdge& a = shape.graph.adjacency[se];
  const int anchor = sel.reversed ? a.p : a.q;
  const Eigen::Vector4d x = pair_features(moved, shape.graph.parts[static_cast<size_t>(anchor)].obb,
                                          !sel.reversed, a.contact.normal(), ctx.features);
  const Eigen::VectorXd y = rel.project(x);  // eq. 4.6
  return set_edge_parameters(shape, ctx, sel, y);
}

}  // namespace partsynth
