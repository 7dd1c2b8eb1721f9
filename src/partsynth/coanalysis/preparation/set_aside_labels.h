#pragma once
/// Labels of the faces preparation set aside (degenerate and duplicate faces): after the
/// co-analysis they take the label of the face whose features they were given — the face they
/// duplicate, or a neighbour — so that a double-sided face never differs from its front.
#include <vector>

#include "partsynth/coanalysis/preparation/prepare_shape.h"

namespace partsynth {

/// For every stored face f set aside by `prepared` (working_face[f] is not f's own working
/// face), labels[f] = labels[original_face[working_face[f]]]. Returns how many faces changed.
/// Precondition: labels has one entry per stored face.
int copy_labels_to_set_aside_faces(const PreparedShape& prepared, std::vector<int>& labels);

}  // namespace partsynth
