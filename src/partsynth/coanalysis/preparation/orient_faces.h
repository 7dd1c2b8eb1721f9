#pragma once
/// Consistent winding (preparation step 4): repository models often have single faces or whole
/// pieces wound the wrong way, which turns normals (SDF rays, the normal feature) inside out.
#include <Eigen/Core>

namespace partsynth {

struct OrientResult {
  int faces_flipped = 0;   ///< faces whose winding was reversed
  int patches = 0;         ///< patches: faces connected across manifold edges
  int closed_patches = 0;  ///< patches without boundary or non-manifold edge
  int conflicts = 0;       ///< patches that admit no consistent orientation (Möbius-like)
};

/// Make the winding of `F` consistent where possible, in place. Faces are grouped into patches by
/// a breadth-first search across manifold edges (edges of exactly two faces; boundary and
/// non-manifold edges are not crossed), each neighbour being wound opposite to its predecessor
/// along the shared edge. Within a patch the orientation that reverses the smaller area is
/// chosen (a single wrong face is the one flipped); a closed patch is then turned outward when
/// its signed volume is negative. A non-orientable patch keeps the first assignment found for
/// each face and counts as a conflict. A consistently wound, outward mesh is left unchanged.
/// Preconditions: F indices in [0, #V), no repeated vertex in a face.
OrientResult orient_faces(const Eigen::MatrixXd& V, Eigen::MatrixXi& F);

}  // namespace partsynth
