#include "partsynth/core/mesh_shape.h"

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

MeshShapeProblem columns_problem(const char* name, Eigen::Index rows, Eigen::Index cols) {
  if (rows == 0 || cols == 3) return {};
  return {name,
          std::string("must be #") + name + " by 3, got " + std::to_string(cols) + " columns"};
}

void throw_if(std::string_view where, const MeshShapeProblem& p) {
  if (p) throw PreconditionError(std::string(where) + ": " + p.text());
}

}  // namespace

MeshShapeProblem vertices_shape_problem(const Eigen::MatrixXd& V) {
  return columns_problem("V", V.rows(), V.cols());
}

MeshShapeProblem faces_shape_problem(const Eigen::MatrixXi& F, Eigen::Index num_vertices) {
  if (auto p = columns_problem("F", F.rows(), F.cols())) return p;
  if (F.size() == 0) return {};
  const bool bounded = num_vertices >= 0;
  if (F.minCoeff() >= 0 && (!bounded || F.maxCoeff() < num_vertices)) return {};
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (Eigen::Index k = 0; k < 3; ++k) {
      const int v = F(f, k);
      if (v >= 0 && (!bounded || v < num_vertices)) continue;
      const std::string range =
          bounded ? "out of range [0, " + std::to_string(num_vertices) + ")" : "is negative";
      return {"face " + std::to_string(f), "vertex index " + std::to_string(v) + " " + range};
    }
  return {};
}

MeshShapeProblem mesh_shape_problem(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  if (auto p = vertices_shape_problem(V)) return p;
  return faces_shape_problem(F, V.rows());
}

void require_vertices_shape(std::string_view where, const Eigen::MatrixXd& V) {
  throw_if(where, vertices_shape_problem(V));
}

void require_faces_shape(std::string_view where, const Eigen::MatrixXi& F,
                         Eigen::Index num_vertices) {
  throw_if(where, faces_shape_problem(F, num_vertices));
}

void require_mesh_shape(std::string_view where, const Eigen::MatrixXd& V,
                        const Eigen::MatrixXi& F) {
  throw_if(where, mesh_shape_problem(V, F));
}

}  // namespace partsynth
