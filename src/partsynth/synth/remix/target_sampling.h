#pragma once
/// Drawing exploration targets from a collection's own density (thesis §4.4 and §6.3: the density
/// strips behind the sliders show where the collection's edges lie in a relation's score range).
#include <Eigen/Core>

#include "partsynth/param/relation.h"
#include "partsynth/sample/rng.h"

namespace partsynth {

/// A target y for `relation` drawn from the histogram of its edges' scores, the density strips of
/// the viewer: a bin cell is chosen with probability proportional to the edges it holds (an edge
/// is drawn uniformly) and y is uniform inside that cell. Cells are `bins` equal intervals of
/// [score_min, score_max] per parameter (a grid of bins² cells for two parameters, the joint
/// density), so targets follow the collection and never leave its score range.
/// @throws PreconditionError when the relation has no parameters or no edges, or bins < 1.
Eigen::VectorXd draw_target(const Relation& relation, sample::Rng& rng, int bins = 20);

}  // namespace partsynth
