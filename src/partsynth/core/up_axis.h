#pragma once
/// The up axis of a collection as users name it ("y", "-z"): the --up option of the CLI and the
/// `up` argument of the Python module. The co-analysis's "normal" and "base" features and the
/// spatial features of the parameterization (thesis §4.3.2, d_y) are measured along it.
#include <string>

#include <Eigen/Core>

namespace partsynth {

/// "x", "y", "z" with an optional sign ("-y", "+z") as a unit vector.
/// @throws UsageError naming --up for anything else.
Eigen::Vector3d parse_up_axis(const std::string& s);

}  // namespace partsynth
