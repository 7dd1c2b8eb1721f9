// Tested by tests/explore/part_edits_test.cpp (copy, relabel and delete edits).
#include "partsynth/explore/copy_part.h"

#include "partsynth/core/error.h"
#include "partsynth/explore/contact_from_obbs.h"
#include "partsynth/geometry/sub_mesh.h"

namespace partsynth {

Similarity transform_about_part(const SessionShape& shape, int p, const Eigen::Vector3d& t,
                                const Eigen::Matrix3d& R, double scale) {
  return Similarity::about(shape.graph.parts.at(static_cast<size_t>(p)).obb.center, scale, R, t);
}

PartEdit copy_part(SessionShape& shape, const CollectionContext& ctx, int p, int q,
                   const Similarity& T, std::optional<int> label) {
  const int np = shape.num_parts();
  if (p < 0 || p >= np || q < 0 || q >= np || p == q)
    throw UsageError("copy part: parts " + std::to_string(p) + " and " + std::to_string(q) +
                     " must be two different parts of the shape (it has " + std::to_string(np) +
                     ")");
  if (!is_rigid_plus_scale(T))
    throw UsageError(
        "copy part: the transform must be a rotation, a positive uniform scale and a "
        "translation");
  const PartNode& src = shape.graph.parts[static_cast<size_t>(p)];
  const int new_label = label.value_or(src.label);
  if (new_label < 0 || new_label >= ctx.labels.size())
    throw PreconditionError("copy part: label " + std::to_string(new_label) + " out of range");
  const int lq = shape.graph.parts[static_cast<size_t>(q)].label;
  const std::string what = "copying part " + part_description(shape, ctx, p) + " onto part " +
                           part_description(shape, ctx, q);
  if (new_label == lq)
    throw UsageError(what + ": the copy has the label of part " + std::to_string(q) +
                     " (adjacency edges join different labels)");
  const Obb obb = transform_obb(src.obb, T);
  Contact contact;
  int points = 0;
  if (!contact_from_obbs(obb, shape.graph.parts[static_cast<size_t>(q)].obb, contact, &points))
    throw UsageError(what + ": the moved OBB meets the OBB of part " + std::to_string(q) + " in " +
                     std::to_string(points) +
                     " point(s), at least 3 are needed for a contact; move it onto the part");
  PartEdit out;
  check_edge_count(shape, ctx, new_label, lq, +1, what, &out.notices);

  // The copy's geometry: p's faces with their own vertices, transformed.
  const SessionGeometry& geo = *shape.geometry;
  Mesh m = sub_mesh(geo.mesh, src.faces);
  std::vector<FaceSource> prov;
  prov.reserve(src.faces.size());
  for (const int f : src.faces) prov.push_back(geo.provenance[static_cast<size_t>(f)]);
  transform_points(m.V, T);

  PartOrigin origin = shape.part_origin[static_cast<size_t>(p)];
  origin.copy = true;
  const int np2 = append_part(shape, m, new_label, origin, prov, obb);
  const int e = add_edge(shape, ctx, np2, q, contact, AdjacencyKind::user);
  out.added_parts = {np2};
  out.added_edges = {e};
  return out;
}

}  // namespace partsynth
