#include "partsynth/graph/build_shape_graph.h"

#include "partsynth/core/mesh_check.h"
#include "partsynth/geometry/mesh_measures.h"
#include "partsynth/geometry/obb.h"
#include "partsynth/graph/find_adjacency.h"
#include "partsynth/graph/find_symmetry.h"
#include "partsynth/graph/merge_parts.h"
#include "partsynth/graph/parts.h"

namespace partsynth {

std::vector<PartNode> shape_graph_parts(const Shape& shape, const GraphOptions& options,
                                        Eigen::VectorXi* part_of_face_out,
                                        std::vector<std::string>* notes,
                                        const Eigen::MatrixXi* adjacency) {
  std::vector<PartNode> parts;
  Eigen::VectorXi part_of_face;
  if (shape.num_faces() > 0) {
    const MeshCheck check = check_mesh(shape.mesh);
    if (notes && !check.degenerate_faces.empty())
      notes->push_back(std::to_string(check.degenerate_faces.size()) +
                       " degenerate face(s) left out of the parts");
    if (notes && !check.duplicate_faces.empty())
      notes->push_back(std::to_string(check.duplicate_faces.size()) +
                       " duplicate face(s) left out of the parts");
    for (const Part& p : find_parts(shape, &check.usable, &part_of_face, adjacency)) {
      PartNode node;
      node.label = p.label;
      node.component = p.component;
      node.faces = p.faces;
      node.obb = obb_from_faces(shape.mesh.V, shape.mesh.F, node.faces);
      parts.push_back(std::move(node));
    }
    if (options.merge_intersecting_parts) {
      const int merges = merge_intersecting_parts(shape.mesh, parts, part_of_face);
      if (notes && merges > 0)
        notes->push_back("merged " + std::to_string(merges) +
                         " intersecting same-label part pair(s)");
    }
  }
  if (part_of_face_out) *part_of_face_out = std::move(part_of_face);
  return parts;
}

ShapeGraph build_shape_graph(const Shape& shape, const GraphOptions& options,
                             Eigen::VectorXi* part_of_face_out) {
  ShapeGraph g;
  if (shape.num_faces() == 0) {
    g.notes.push_back("shape has no faces");
    if (part_of_face_out) part_of_face_out->resize(0);
    return g;
  }
  Eigen::VectorXi part_of_face;
  const Eigen::MatrixXi adjacency = face_adjacency(shape.mesh.F);
  g.shape_diagonal = shape.mesh.num_vertices() > 0 ? bounding_box_diagonal(shape.mesh.V) : 0.0;
  g.parts = shape_graph_parts(shape, options, &part_of_face, &g.notes, &adjacency);
  g.adjacency =
      find_adjacency(shape, g.parts, part_of_face, adjacency, g.shape_diagonal, options, g.notes);
  g.symmetry = find_symmetry(shape.mesh, g.parts, g.shape_diagonal, options);
  if (g.labels_present().size() < 2)
    g.notes.push_back("fewer than two labels: no adjacency");
  else if (g.adjacency.empty())
    g.notes.push_back("no adjacent parts found");
  if (part_of_face_out) *part_of_face_out = std::move(part_of_face);
  return g;
}

}  // namespace partsynth
