#pragma once
/// The one check that arrays form a triangle mesh: V is #V by 3, F is #F by 3 and every index of
/// F is a vertex of V (an empty matrix may have any column count). Readers report a violation in
/// a file as InputError; functions that take V and F call require_mesh_shape for their
/// precondition.
#include <Eigen/Core>
#include <string>
#include <string_view>

namespace partsynth {

/// What is wrong with a mesh's arrays; empty `problem` when nothing is.
struct MeshShapeProblem {
  std::string element;  ///< "V", "F" or "face N"
  std::string problem;  ///< e.g. "vertex index 7 out of range [0, 5)"
  explicit operator bool() const { return !problem.empty(); }
  /// "ELEMENT: PROBLEM".
  std::string text() const { return element + ": " + problem; }
};

/// V must be #V by 3.
MeshShapeProblem vertices_shape_problem(const Eigen::MatrixXd& V);

/// F must be #F by 3 with indices in [0, num_vertices) (num_vertices < 0: only >= 0 is checked).
/// The first offending face is named.
MeshShapeProblem faces_shape_problem(const Eigen::MatrixXi& F, Eigen::Index num_vertices = -1);

/// Both of the above, F against V's rows.
MeshShapeProblem mesh_shape_problem(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// @throws PreconditionError("WHERE: ELEMENT: PROBLEM") for any problem of the checks above.
void require_vertices_shape(std::string_view where, const Eigen::MatrixXd& V);
void require_faces_shape(std::string_view where, const Eigen::MatrixXi& F,
                         Eigen::Index num_vertices = -1);
void require_mesh_shape(std::string_view where, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

}  // namespace partsynth
