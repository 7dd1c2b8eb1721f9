// Tested by tests/explore/edit_parameters_test.cpp (the JSON of edits and shapes).
#include "partsynth/explore/explore_json.h"

#include "partsynth/graph/graph_json.h"

namespace partsynth {
namespace {

nlohmann::json vec(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}
nlohmann::json vec4(const Eigen::Vector4d& v) { return {v[0], v[1], v[2], v[3]}; }
nlohmann::json vec3(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

std::string label_name(const CollectionContext& ctx, int l) {
  return l >= 0 && l < ctx.labels.size() ? ctx.labels.names[l] : "";
}

}  // namespace

nlohmann::json similarity_to_json(const Similarity& T) {
  const Eigen::Matrix4d M = T.matrix();
  return {{"scale", T.scale},
          {"rotation", std::vector<double>(T.rotation.data(), T.rotation.data() + 9)},
          {"translation", vec3(T.translation)},
          {"matrix", std::vector<double>(M.data(), M.data() + 16)}};
}

nlohmann::json parameter_edit_to_json(const ParameterEdit& e) {
  nlohmann::json moves = nlohmann::json::array();
  for (const ObbMove& m : e.moves)
    moves.push_back({{"part", m.part},
                     {"edge", m.edge},
                     {"anchor", m.anchor},
                     {"obb", obb_to_json(m.obb)},
                     {"transform", similarity_to_json(m.transform)},
                     {"features", vec4(m.features)},
                     {"rotation_skipped", m.rotation_skipped}});
  return {{"edge", e.edge},
          {"requested", vec(e.requested)},
          {"parameters", vec(e.parameters)},
          {"delta", vec(e.delta)},
          {"clamped", e.clamped},
          {"edges", e.edges},
          {"notices", e.notices},
          {"moves", moves}};
}

nlohmann::json part_edit_to_json(const PartEdit& e) {
  return {{"removed_parts", e.removed_parts},
          {"added_parts", e.added_parts},
          {"added_edges", e.added_edges},
          {"removed_edges", e.removed_edges},
          {"notices", e.notices}};
}

nlohmann::json shape_fits_to_json(const std::vector<ShapeFit>& fits, const CollectionContext& ctx) {
  nlohmann::json out = nlohmann::json::array();
  for (size_t i = 0; i < fits.size(); ++i)
    out.push_back({{"rank", i + 1},
                   {"shape", fits[i].shape},
                   {"name", ctx.shapes[static_cast<size_t>(fits[i].shape)].name},
                   {"distance", fits[i].distance}});
  return out;
}

nlohmann::json edge_fits_to_json(const std::vector<EdgeFit>& fits, const CollectionContext& ctx) {
  nlohmann::json out = nlohmann::json::array();
  for (size_t i = 0; i < fits.size(); ++i) {
    const EdgeFit& f = fits[i];
    const AdjacencyEdge& a =
        ctx.analysis.graphs[static_cast<size_t>(f.shape)].adjacency[static_cast<size_t>(f.edge)];
    const int r = ctx.analysis.find_relation(
        ctx.analysis.graphs[static_cast<size_t>(f.shape)].parts[static_cast<size_t>(a.p)].label,
        ctx.analysis.graphs[static_cast<size_t>(f.shape)].parts[static_cast<size_t>(a.q)].label);
    nlohmann::json y = nlohmann::json::array();
    if (r >= 0 && f.relation_edge >= 0)
      y = vec(
          ctx.analysis.relations[static_cast<size_t>(r)].scores.row(f.relation_edge).transpose());
    out.push_back({{"rank", i + 1},
                   {"shape", f.shape},
                   {"name", ctx.shapes[static_cast<size_t>(f.shape)].name},
                   {"edge", f.edge},
                   {"parts", {a.p, a.q}},
                   {"parameters", y},
                   {"distance", f.distance}});
  }
  return out;
}

nlohmann::json session_shape_to_json(const SessionShape& s, const CollectionContext& ctx,
                                     const EdgeSelection* sel) {
  nlohmann::json parts = nlohmann::json::array();
  for (int p = 0; p < s.num_parts(); ++p) {
    const PartNode& n = s.graph.parts[static_cast<size_t>(p)];
    const PartOrigin& o = s.part_origin[static_cast<size_t>(p)];
    parts.push_back(
        {{"index", p},
         {"label", n.label},
         {"label_name", label_name(ctx, n.label)},
         {"faces", n.faces.size()},
         {"origin",
          {{"shape", o.shape >= 0 ? nlohmann::json(ctx.shapes[static_cast<size_t>(o.shape)].name)
                                  : nlohmann::json(nullptr)},
           {"part", o.part},
           {"copy", o.copy},
           {"exchanged", o.exchanged}}},
         {"obb", obb_to_json(n.obb)},
         {"display_obb", obb_to_json(s.display_obbs[static_cast<size_t>(p)])}});
  }
  nlohmann::json edges = nlohmann::json::array();
  for (int e = 0; e < s.num_edges(); ++e) {
    const AdjacencyEdge& a = s.graph.adjacency[static_cast<size_t>(e)];
    const int r = s.edge_relation[static_cast<size_t>(e)];
    nlohmann::json j = {
        {"index", e},
        {"p", a.p},
        {"q", a.q},
        {"kind", adjacency_kind_name(a.kind)},
        {"relation", r >= 0 ? nlohmann::json(ctx.relation_name(r)) : nlohmann::json(nullptr)},
        {"parameters", vec(s.parameters[static_cast<size_t>(e)])},
        {"base_parameters", vec(s.base_parameters[static_cast<size_t>(e)])},
        {"features", vec4(s.features[static_cast<size_t>(e)])},
        {"base_features", vec4(s.base_features[static_cast<size_t>(e)])},
        {"contact",
         {{"center", vec3(a.contact.center)},
          {"normal", vec3(a.contact.normal())},
          {"first_vector", vec3(a.contact.vectors.col(0))},
          {"diameter", a.contact.diameter}}}};
    if (r >= 0) {
      const Relation& rel = ctx.analysis.relations[static_cast<size_t>(r)];
      j["mode"] = parameter_mode_name(rel.mode);
      j["score_min"] = vec(rel.score_min);
      j["score_max"] = vec(rel.score_max);
    }
    edges.push_back(j);
  }
  nlohmann::json groups = nlohmann::json::array();
  std::vector<bool> seen(static_cast<size_t>(s.num_parts()), false);
  for (int p = 0; p < s.num_parts(); ++p) {
    if (seen[static_cast<size_t>(p)]) continue;
    const std::vector<int> g = s.graph.symmetric_group(p);
    for (int x : g) seen[static_cast<size_t>(x)] = true;
    if (g.size() > 1) groups.push_back(g);
  }
  nlohmann::json out = {
      {"name", s.name},
      {"origin_shape", s.origin_shape >= 0
                           ? nlohmann::json(ctx.shapes[static_cast<size_t>(s.origin_shape)].name)
                           : nlohmann::json(nullptr)},
      {"faces", s.mesh().num_faces()},
      {"vertices", s.mesh().num_vertices()},
      {"diagonal", s.graph.shape_diagonal},
      {"parts", parts},
      {"edges", edges},
      {"symmetry_groups", groups}};
  if (sel)
    out["selection"] = {{"edge", sel->edge},
                        {"moving", moving_part(s.graph, *sel)},
                        {"anchor", anchor_part(s.graph, *sel)}};
  return out;
}

}  // namespace partsynth
