#pragma once
/// The binary mesh the viewer draws (docs/API.md "Binary mesh", format PSM1): little-endian
/// header "PSM1", nv, nf, then f32 positions, u32 triangles, i32 label and i32 part per face.
/// Every array is 4-byte aligned, so a browser reads it with typed-array views, no copying.
#include <Eigen/Core>
#include <string>

#include "partsynth/core/mesh.h"

namespace partsynth::server {

/// Encode `mesh` with one label and one part per face (−1: none). A vector of the wrong length
/// (e.g. empty, when there are no parts) encodes −1 for every face.
std::string encode_psm1(const Mesh& mesh, const Eigen::VectorXi& labels,
                        const Eigen::VectorXi& parts);

}  // namespace partsynth::server
