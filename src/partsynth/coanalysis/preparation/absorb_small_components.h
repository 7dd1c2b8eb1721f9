#pragma once
/// Tiny pieces attached to their nearest part (preparation step 6): bolts, caps, glides and
/// stray triangles of repository models would otherwise become segments — and labels — of their
/// own. Absorbing gives them the part id of the larger component they sit on.
#include <Eigen/Core>

namespace partsynth {

struct AbsorbResult {
  Eigen::VectorXi part;  ///< #F part id after absorption, numbered 0.. in order of first face
  int parts = 0;         ///< number of part ids
  int absorbed = 0;      ///< components merged into a host
};

/// Components (`component`, #F ids 0..count−1) whose area is below `max_area_share` of the
/// mesh's total area are small; each small component takes the id of the large component
/// holding the vertex nearest to any of its vertices (nanoflann). When no component is large
/// (a soup of equal crumbs) nothing is absorbed.
/// Preconditions: V #V by 3, F #F by 3 indices in range, component #F with ids in [0, count).
AbsorbResult absorb_small_components(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                     const Eigen::VectorXi& component, int count,
                                     double max_area_share);

}  // namespace partsynth
