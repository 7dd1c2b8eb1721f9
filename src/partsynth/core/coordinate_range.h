#pragma once
/// The finite range every stored vertex coordinate lies in. Beyond ±1e12, squared distances,
/// areas and volumes computed from a mesh stop being meaningful in double precision, and near
/// 1e303 they overflow (the bounding-box diagonal of a vertex at −5e303 is infinite). The mesh
/// readers refuse such a coordinate (io/mesh_file.h finish_mesh_file), the database refuses to
/// store it (store/database.h put_shape), and the analysis refuses a shape that an older version
/// stored with one before computing anything from it (param/analyze_database.h).
#include <charconv>
#include <cmath>
#include <string>

#include <Eigen/Core>

namespace partsynth {

/// Largest absolute vertex coordinate accepted anywhere a shape enters.
inline constexpr double k_max_abs_coordinate = 1e12;

/// Row of the first vertex with a coordinate that is not finite or lies outside
/// ±k_max_abs_coordinate (NaN and the infinities included), or -1 when every coordinate is in
/// range.
inline int first_vertex_out_of_range(const Eigen::MatrixXd& V) {
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    for (Eigen::Index k = 0; k < V.cols(); ++k)
      // isfinite first: an ordered comparison with NaN raises FE_INVALID (a trap in debug tests).
      if (!std::isfinite(V(v, k)) || std::fabs(V(v, k)) > k_max_abs_coordinate)
        return static_cast<int>(v);
  return -1;
}

/// What is wrong with row `v` of `V` (its first coordinate out of range), for the InputError of
/// a vertex: "coordinate -5e+303 is outside the accepted range [-1e12, 1e12]", or
/// "non-finite coordinate (nan)" / "(inf)" / "(-inf)".
inline std::string coordinate_range_problem(const Eigen::MatrixXd& V, int v) {
  for (Eigen::Index k = 0; k < V.cols(); ++k) {
    const double x = V(v, k);
    char buf[32];
    const std::string text(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);  // shortest form
    if (!std::isfinite(x)) return "non-finite coordinate (" + text + ")";
    if (std::fabs(x) > k_max_abs_coordinate)
      return "coordinate " + text + " is outside the accepted range [-1e12, 1e12]";
  }
  return "coordinate out of range";
}

}  // namespace partsynth
