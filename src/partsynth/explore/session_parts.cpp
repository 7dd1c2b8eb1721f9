// Tested by tests/explore/part_edits_test.cpp (the part and edge bookkeeping of every edit).
#include "partsynth/explore/session_parts.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "partsynth/core/error.h"
#include "partsynth/geometry/sub_mesh.h"

namespace partsynth {

double mesh_diagonal(const Mesh& mesh) {
  if (mesh.num_faces() == 0) return 0.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d v = mesh.V.row(mesh.F(f, k)).transpose();
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  return (hi - lo).norm();
}

std::vector<int> remove_parts(SessionShape& shape, std::vector<int> parts) {
  std::sort(parts.begin(), parts.end());
  parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
  const int np = shape.num_parts();
  std::vector<int> map(static_cast<size_t>(np), 0);
  for (int p : parts)
    if (p >= 0 && p < np) map[static_cast<size_t>(p)] = -1;
  int next = 0;
  for (int p = 0; p < np; ++p)
    if (map[static_cast<size_t>(p)] >= 0) map[static_cast<size_t>(p)] = next++;

  // Geometry: keep the faces of kept parts (and faces in no part), drop unused vertices.
  const SessionGeometry& old = *shape.geometry;
  std::vector<int> kept, face_map(static_cast<size_t>(old.mesh.num_faces()), -1);
  for (int f = 0; f < old.mesh.num_faces(); ++f) {
    const int p = old.part_of_face[f];
    if (p >= 0 && map[static_cast<size_t>(p)] < 0) continue;
    face_map[static_cast<size_t>(f)] = static_cast<int>(kept.size());
    kept.push_back(f);
  }
  const int kf = static_cast<int>(kept.size());
  auto geo = std::make_shared<SessionGeometry>();
  geo->mesh = sub_mesh(old.mesh, kept);
  geo->labels.resize(kf);
  geo->part_of_face.resize(kf);
  geo->provenance.resize(static_cast<size_t>(kf));
  for (int g = 0; g < kf; ++g) {
    const int f = kept[static_cast<size_t>(g)];
    geo->labels[g] = old.labels[f];
    const int p = old.part_of_face[f];
    geo->part_of_face[g] = p < 0 ? -1 : map[static_cast<size_t>(p)];
    geo->provenance[static_cast<size_t>(g)] = old.provenance[static_cast<size_t>(f)];
  }

  // Graph and per-part data.
  ShapeGraph& g = shape.graph;
  std::vector<PartNode> new_parts;
  std::vector<PartOrigin> new_origin;
  std::vector<Obb> new_display;
  for (int p = 0; p < np; ++p) {
    if (map[static_cast<size_t>(p)] < 0) continue;
    PartNode node = std::move(g.parts[static_cast<size_t>(p)]);
    for (int& f : node.faces) f = face_map[static_cast<size_t>(f)];
    new_parts.push_back(std::move(node));
    new_origin.push_back(shape.part_origin[static_cast<size_t>(p)]);
    new_display.push_back(shape.display_obbs[static_cast<size_t>(p)]);
  }
  g.parts = std::move(new_parts);
  shape.part_origin = std::move(new_origin);
  shape.display_obbs = std::move(new_display);

  // Edges and their data.
  const std::vector<AdjacencyEdge> old_edges = std::move(g.adjacency);
  const std::vector<int> old_relation = std::move(shape.edge_relation);
  const std::vector<Eigen::Vector4d> old_base_x = std::move(shape.base_features),
                                     old_x = std::move(shape.features);
  const std::vector<Eigen::VectorXd> old_base_y = std::move(shape.base_parameters),
                                     old_y = std::move(shape.parameters);
  g.adjacency.clear();
  shape.edge_relation.clear();
  shape.base_features.clear();
  shape.base_parameters.clear();
  shape.parameters.clear();
  shape.features.clear();
  for (size_t e = 0; e < old_edges.size(); ++e) {
    AdjacencyEdge a = old_edges[e];
    if (map[static_cast<size_t>(a.p)] < 0 || map[static_cast<size_t>(a.q)] < 0) continue;
    a.p = map[static_cast<size_t>(a.p)];
    a.q = map[static_cast<size_t>(a.q)];
    g.adjacency.push_back(a);
    shape.edge_relation.push_back(old_relation[e]);
    shape.base_features.push_back(old_base_x[e]);
    shape.base_parameters.push_back(old_base_y[e]);
    shape.parameters.push_back(old_y[e]);
    shape.features.push_back(old_x[e]);
  }
  std::vector<SymmetryEdge> sym;
  for (SymmetryEdge s : g.symmetry) {
    if (map[static_cast<size_t>(s.a)] < 0 || map[static_cast<size_t>(s.b)] < 0) continue;
    s.a = map[static_cast<size_t>(s.a)];
    s.b = map[static_cast<size_t>(s.b)];
    sym.push_back(s);
  }
  g.symmetry = std::move(sym);
  g.shape_diagonal = mesh_diagonal(geo->mesh);
  shape.geometry = std::move(geo);
  return map;
}

int append_part(SessionShape& shape, const Mesh& mesh, int label, const PartOrigin& origin,
                const std::vector<FaceSource>& provenance, const Obb& obb) {
  const SessionGeometry& old = *shape.geometry;
  auto geo = std::make_shared<SessionGeometry>();
  const int nv = old.mesh.num_vertices(), nf = old.mesh.num_faces();
  const int index = shape.num_parts();
  geo->mesh.V.resize(nv + mesh.num_vertices(), 3);
  geo->mesh.V.topRows(nv) = old.mesh.V;
  geo->mesh.V.bottomRows(mesh.num_vertices()) = mesh.V;
  geo->mesh.F.resize(nf + mesh.num_faces(), 3);
  geo->mesh.F.topRows(nf) = old.mesh.F;
  geo->mesh.F.bottomRows(mesh.num_faces()) = mesh.F.array() + nv;
  geo->labels.resize(nf + mesh.num_faces());
  geo->labels.head(nf) = old.labels;
  geo->labels.tail(mesh.num_faces()).setConstant(label);
  geo->part_of_face.resize(nf + mesh.num_faces());
  geo->part_of_face.head(nf) = old.part_of_face;
  geo->part_of_face.tail(mesh.num_faces()).setConstant(index);
  geo->provenance = old.provenance;
  geo->provenance.insert(geo->provenance.end(), provenance.begin(), provenance.end());
  geo->provenance.resize(static_cast<size_t>(nf) + static_cast<size_t>(mesh.num_faces()));

  PartNode node;
  node.label = label;
  int comp = 0;
  for (const PartNode& p : shape.graph.parts) comp = std::max(comp, p.component + 1);
  node.component = comp;
  node.obb = obb;
  node.faces.resize(static_cast<size_t>(mesh.num_faces()));
  for (int f = 0; f < mesh.num_faces(); ++f) node.faces[static_cast<size_t>(f)] = nf + f;
  shape.graph.parts.push_back(std::move(node));
  shape.part_origin.push_back(origin);
  shape.display_obbs.push_back(obb);
  shape.graph.shape_diagonal = mesh_diagonal(geo->mesh);
  shape.geometry = std::move(geo);
  return index;
}

void flip_edge(SessionShape& shape, int e) {
  AdjacencyEdge& a = shape.graph.adjacency[static_cast<size_t>(e)];
  std::swap(a.p, a.q);
  a.contact.vectors.col(2) = -a.contact.vectors.col(2);
  a.contact.vectors.col(1) = -a.contact.vectors.col(1);  // keep (v0, v1, n) right-handed
}

int add_edge(SessionShape& shape, const CollectionContext& ctx, int a, int b, Contact contact,
             AdjacencyKind kind) {
  const PartNode& A = shape.graph.parts.at(static_cast<size_t>(a));
  const PartNode& B = shape.graph.parts.at(static_cast<size_t>(b));
  if (A.label == B.label) throw PreconditionError("adjacency edges join parts of different labels");
  AdjacencyEdge edge;
  edge.p = A.label < B.label ? a : b;
  edge.q = A.label < B.label ? b : a;
  edge.kind = kind;
  edge.contact = std::move(contact);
  const Eigen::Vector3d pq = shape.graph.parts[static_cast<size_t>(edge.p)].obb.center -
                             shape.graph.parts[static_cast<size_t>(edge.q)].obb.center;
  if (edge.contact.normal().dot(pq) < 0) {
    edge.contact.vectors.col(2) = -edge.contact.vectors.col(2);
    edge.contact.vectors.col(1) = -edge.contact.vectors.col(1);
  }
  shape.graph.adjacency.push_back(edge);
  const int e = shape.num_edges() - 1;
  reset_edge(shape, ctx, e);
  return e;
}

void check_edge_count(const SessionShape& shape, const CollectionContext& ctx, int la, int lb,
                      int delta, const std::string& what, std::vector<std::string>* notices) {
  const int r = ctx.analysis.find_relation(la, lb);
  auto name = [&](int l) { return l >= 0 && l < ctx.labels.size() ? ctx.labels.names[l] : "?"; };
  const std::string rel = name(std::min(la, lb)) + "-" + name(std::max(la, lb));
  if (r < 0) {
    if (notices)
      notices->push_back("relation " + rel +
                         " does not occur in the collection: its edges have no parameters");
    return;
  }
  const Relation& R = ctx.analysis.relations[static_cast<size_t>(r)];
  const int now = count_edges(shape, la, lb), after = now + delta;
  if (after < R.edges_per_shape_min || after > R.edges_per_shape_max)
    throw UsageError(what + ": relation " + rel + " would have " + std::to_string(after) +
                     " edge(s); shapes of the collection have between " +
                     std::to_string(R.edges_per_shape_min) + " and " +
                     std::to_string(R.edges_per_shape_max) + " (thesis §4.4.2)");
}

}  // namespace partsynth
