#pragma once
/// Per-point labels (ShapeNet-Part) transferred to the faces of a mesh by nearest labeled point
/// (nanoflann k-d tree, geometry/point_kd_tree.h).
#include <Eigen/Core>

#include "partsynth/core/mesh.h"

namespace partsynth {

struct LabelTransfer {
  Eigen::VectorXi labels;  ///< per face: the label of the nearest point, by vote (-1 if none)
  int ambiguous = 0;       ///< faces whose samples' nearest points carry different labels
  int far = 0;             ///< faces whose centroid is farther than far_distance from every point
};

/// Every face votes with four samples — its centroid and the points at barycentric coordinates
/// (2/3, 1/6, 1/6) and their permutations — for the label of each sample's nearest point; the
/// label with most votes wins (a 2–2 tie goes to the centroid's). A face is ambiguous when its
/// four votes are not unanimous: it straddles a label boundary of the point cloud. Points with
/// a negative label are ignored; when no point is labeled every face gets -1.
/// Precondition: points is #P×3, point_labels has #P entries, mesh indices are valid.
LabelTransfer transfer_point_labels(const Mesh& mesh, const Eigen::MatrixXd& points,
                                    const Eigen::VectorXi& point_labels, double far_distance);

/// Map `points` so that their axis-aligned bounding box becomes `mesh`'s (per-axis scale and
/// shift; an axis of zero extent is only shifted). For point clouds sampled from a normalized
/// copy of the mesh.
Eigen::MatrixXd align_to_bounding_box(const Eigen::MatrixXd& points, const Mesh& mesh);

}  // namespace partsynth
