#pragma once
/// The --up option shared by `analyze`, `explore` and `synth`.
#include <string>

#include <Eigen/Core>

namespace partsynth::cli {

/// "x", "y", "z" with an optional sign ("-y", "+z") as a unit vector.
/// @throws UsageError naming --up for anything else.
Eigen::Vector3d parse_up_axis(const std::string& s);

}  // namespace partsynth::cli
