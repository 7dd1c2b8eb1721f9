#pragma once
/// Connected components of a triangle mesh over shared vertices, for formats without groups.
#include <Eigen/Core>

namespace partsynth {

/// Component id of every face: faces sharing a vertex (directly or through a chain of faces) get
/// the same id. Ids are 0-based and numbered in order of each component's first face.
/// @param F  #F by 3 vertex indices, all in [0, num_vertices)
/// @return   #F component ids
Eigen::VectorXi face_components(const Eigen::MatrixXi& F, int num_vertices);

}  // namespace partsynth
