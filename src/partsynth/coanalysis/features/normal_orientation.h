#pragma once
/// Normal orientation relative to the up axis (thesis §3.1.1 after Sidi et al. 2011 [SvKK+11]):
/// per face n · up, the cosine of the angle between the unit face normal and the up vector, in
/// [-1, 1] (1 = facing up, like a seat's top; −1 = facing down; 0 = vertical, like a back's
/// front). Zero-area faces (no normal) get 0. Assumes upright shapes.
#include <Eigen/Core>

#include "partsynth/core/mesh.h"

namespace partsynth {

/// #F values n·up. @param up  any non-zero vector (normalized here; zero gives all 0).
Eigen::VectorXd normal_orientation_feature(const Mesh& mesh, const Eigen::Vector3d& up);

}  // namespace partsynth
