#include "partsynth/graph/graph_json.h"

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

template <typename M>
nlohmann::json matrix_json(const M& m) {
  return std::vector<double>(m.data(), m.data() + m.size());
}

template <typename M>
void read_matrix(const nlohmann::json& j, M& m) {
  const auto v = j.get<std::vector<double>>();
  if (static_cast<Eigen::Index>(v.size()) != m.size())
    throw StoreError("graph: expected " + std::to_string(m.size()) + " numbers, got " +
                     std::to_string(v.size()));
  std::copy(v.begin(), v.end(), m.data());
}

AdjacencyKind adjacency_kind_from(const std::string& s) {
  for (auto k : {AdjacencyKind::shared_edges, AdjacencyKind::intersection, AdjacencyKind::near_gap,
                 AdjacencyKind::user})
    if (s == adjacency_kind_name(k)) return k;
  throw StoreError("graph: unknown adjacency kind '" + s + "'");
}

SymmetryKind symmetry_kind_from(const std::string& s) {
  for (auto k : {SymmetryKind::translational, SymmetryKind::reflective, SymmetryKind::rotational})
    if (s == symmetry_kind_name(k)) return k;
  throw StoreError("graph: unknown symmetry kind '" + s + "'");
}

}  // namespace

nlohmann::json obb_to_json(const Obb& obb) {
  return {{"center", matrix_json(obb.center)},
          {"axes", matrix_json(obb.axes)},
          {"half_extents", matrix_json(obb.half_extents)},
          {"variances", matrix_json(obb.variances)}};
}

Obb obb_from_json(const nlohmann::json& j) {
  Obb o;
  read_matrix(j.at("center"), o.center);
  read_matrix(j.at("axes"), o.axes);
  read_matrix(j.at("half_extents"), o.half_extents);
  read_matrix(j.at("variances"), o.variances);
  return o;
}

nlohmann::json graph_to_json(const ShapeGraph& g) {
  nlohmann::json parts = nlohmann::json::array();
  for (const PartNode& p : g.parts)
    parts.push_back({{"label", p.label},
                     {"component", p.component},
                     {"faces", p.faces},
                     {"obb", obb_to_json(p.obb)}});
  nlohmann::json adjacency = nlohmann::json::array();
  for (const AdjacencyEdge& e : g.adjacency)
    adjacency.push_back({{"p", e.p},
                         {"q", e.q},
                         {"kind", adjacency_kind_name(e.kind)},
                         {"contact",
                          {{"center", matrix_json(e.contact.center)},
                           {"vectors", matrix_json(e.contact.vectors)},
                           {"eigenvalues", matrix_json(e.contact.eigenvalues)},
                           {"diameter", e.contact.diameter},
                           {"num_points", e.contact.num_points},
                           {"degenerate", e.contact.degenerate}}}});
  nlohmann::json symmetry = nlohmann::json::array();
  for (const SymmetryEdge& s : g.symmetry)
    symmetry.push_back(
        {{"a", s.a}, {"b", s.b}, {"kind", symmetry_kind_name(s.kind)}, {"error", s.error}});
  return {{"parts", parts},
          {"adjacency", adjacency},
          {"symmetry", symmetry},
          {"shape_diagonal", g.shape_diagonal},
          {"notes", g.notes}};
}

ShapeGraph graph_from_json(const nlohmann::json& j) {
  try {
    ShapeGraph g;
    for (const auto& p : j.at("parts")) {
      PartNode n;
      n.label = p.at("label");
      n.component = p.at("component");
      n.faces = p.at("faces").get<std::vector<int>>();
      n.obb = obb_from_json(p.at("obb"));
      g.parts.push_back(std::move(n));
    }
    const int np = static_cast<int>(g.parts.size());
    for (const auto& a : j.at("adjacency")) {
      AdjacencyEdge e;
      e.p = a.at("p");
      e.q = a.at("q");
      if (e.p < 0 || e.q < 0 || e.p >= np || e.q >= np)
        throw StoreError("graph: adjacency edge refers to a missing part");
      e.kind = adjacency_kind_from(a.at("kind"));
      const auto& c = a.at("contact");
      read_matrix(c.at("center"), e.contact.center);
      read_matrix(c.at("vectors"), e.contact.vectors);
      read_matrix(c.at("eigenvalues"), e.contact.eigenvalues);
      e.contact.diameter = c.at("diameter");
      e.contact.num_points = c.at("num_points");
      e.contact.degenerate = c.at("degenerate");
      g.adjacency.push_back(e);
    }
    for (const auto& s : j.at("symmetry")) {
      SymmetryEdge e;
      e.a = s.at("a");
      e.b = s.at("b");
      if (e.a < 0 || e.b < 0 || e.a >= np || e.b >= np)
        throw StoreError("graph: symmetry edge refers to a missing part");
      e.kind = symmetry_kind_from(s.at("kind"));
      e.error = s.at("error");
      g.symmetry.push_back(e);
    }
    g.shape_diagonal = j.at("shape_diagonal");
    g.notes = j.at("notes").get<std::vector<std::string>>();
    return g;
  } catch (const nlohmann::json::exception& e) {
    throw StoreError(std::string("graph: malformed stored graph: ") + e.what());
  }
}

}  // namespace partsynth
