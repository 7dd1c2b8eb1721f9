// Tested by tests/coanalysis/preparation/prepare_shape_test.cpp (labels of the set-aside faces).
#include "partsynth/coanalysis/preparation/set_aside_labels.h"

namespace partsynth {

int copy_labels_to_set_aside_faces(const PreparedShape& prepared, std::vector<int>& labels) {
  int changed = 0;
  for (Eigen::Index f = 0; f < prepared.working_face.size(); ++f) {
    const int donor = prepared.original_face[prepared.working_face[f]];
    if (donor == f || static_cast<size_t>(f) >= labels.size()) continue;
    if (labels[static_cast<size_t>(f)] != labels[static_cast<size_t>(donor)]) ++changed;
    labels[static_cast<size_t>(f)] = labels[static_cast<size_t>(donor)];
  }
  return changed;
}

}  // namespace partsynth
