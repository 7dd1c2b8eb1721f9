// Tested by tests/coanalysis/clustering/histogram_clustering_test.cpp (through the clustering
// algorithms).
#include "partsynth/coanalysis/clustering/collection_segments.h"

#include <map>
#include <string>

#include "partsynth/core/error.h"
#include "partsynth/geometry/mesh_measures.h"

namespace partsynth {

std::vector<CollectionSegment> collect_segments(const std::vector<Shape>& shapes,
                                                const std::vector<std::vector<int>>& segments,
                                                const std::vector<Eigen::VectorXd>& areas) {
  if (segments.size() != shapes.size() || areas.size() != shapes.size())
    throw PreconditionError("segment clustering: " + std::to_string(shapes.size()) +
                            " shapes but " + std::to_string(segments.size()) +
                            " segmentations and " + std::to_string(areas.size()) + " area vectors");
  std::vector<CollectionSegment> out;
  for (size_t s = 0; s < shapes.size(); ++s) {
    const int nf = shapes[s].num_faces();
    if (static_cast<int>(segments[s].size()) != nf || areas[s].size() != nf)
      throw PreconditionError("segment clustering: shape " + shapes[s].name +
                              ": segmentation has " + std::to_string(segments[s].size()) +
                              " entries but the mesh has " + std::to_string(nf) + " faces");
    std::map<int, CollectionSegment> by_id;
    for (int f = 0; f < nf; ++f) {
      const int id = segments[s][static_cast<size_t>(f)];
      if (id < 0)
        throw PreconditionError("segment clustering: shape " + shapes[s].name + ": face " +
                                std::to_string(f) + " has no segment (id " + std::to_string(id) +
                                ")");
      CollectionSegment& seg = by_id[id];
      seg.faces.push_back(f);
      seg.area += areas[s][f];
    }
    for (auto& [id, seg] : by_id) {
      seg.shape = static_cast<int>(s);
      seg.segment = id;
      out.push_back(std::move(seg));
    }
  }
  return out;
}

std::vector<Eigen::VectorXd> collection_face_areas(const std::vector<Shape>& shapes) {
  std::vector<Eigen::VectorXd> areas;
  areas.reserve(shapes.size());
  for (const Shape& s : shapes) areas.push_back(face_areas(s.mesh.V, s.mesh.F));
  return areas;
}

std::vector<std::vector<int>> labels_from_segments(const std::vector<Shape>& shapes,
                                                   const std::vector<CollectionSegment>& segs,
                                                   const Eigen::VectorXi& segment_labels) {
  std::vector<std::vector<int>> labels(shapes.size());
  for (size_t s = 0; s < shapes.size(); ++s)
    labels[s].assign(static_cast<size_t>(shapes[s].num_faces()), 0);
  for (size_t i = 0; i < segs.size(); ++i)
    for (int f : segs[i].faces)
      labels[static_cast<size_t>(segs[i].shape)][static_cast<size_t>(f)] =
          segment_labels[static_cast<Eigen::Index>(i)];
  return labels;
}

}  // namespace partsynth
