#include "partsynth/coanalysis/segmentation/auto_segmentation.h"

#include <algorithm>
#include <map>
#include <vector>

#include "partsynth/coanalysis/segmentation/group_pieces.h"
#include "partsynth/coanalysis/segmentation/segment_postprocess.h"
#include "partsynth/geometry/mesh_measures.h"
#include "partsynth/geometry/point_kd_tree.h"
#include "partsynth/geometry/sub_mesh.h"

namespace partsynth {
namespace {

class AutoSegmentation : public SegmentationAlgorithm {
 public:
  explicit AutoSegmentation(const AutoSegmentationOptions& o)
      : options_(o), ncuts_(make_ncuts_segmentation(o.ncuts)) {}
  std::string name() const override { return "auto"; }
  bool reads_geometry_only() const override { return true; }
  std::string settings() const override {
    return "auto-v2;" + options_.preparation.key() +
           ";max_pieces=" + std::to_string(options_.max_pieces);
  }

  std::vector<int> segment(const Shape& shape, int n_segments) const override {
    check_segment_request(name(), shape, n_segments);
    const PreparedShape p = prepare_shape(shape.mesh, options_.preparation);
    const Pieces pieces = group_pieces(p, std::max(1, options_.max_pieces));
    const int nw = p.mesh.num_faces();
    const Eigen::VectorXd area = face_areas(p.mesh.V, p.mesh.F);
    // Each piece's host: its largest component (over shared vertices).
    std::vector<int> host(static_cast<size_t>(pieces.count), -1);
    {
      std::vector<std::map<int, double>> comp_area(static_cast<size_t>(pieces.count));
      for (int f = 0; f < nw; ++f)
        comp_area[static_cast<size_t>(pieces.piece[static_cast<size_t>(f)])][p.component[f]] +=
            area[f];
      for (int i = 0; i < pieces.count; ++i) {
        double best = -1;
        for (const auto& [c, a] : comp_area[static_cast<size_t>(i)])
          if (a > best) best = a, host[static_cast<size_t>(i)] = c;
      }
    }
    std::vector<int> host_faces;
    for (int f = 0; f < nw; ++f)
      if (p.component[f] == host[static_cast<size_t>(pieces.piece[static_cast<size_t>(f)])])
        host_faces.push_back(f);
    // ncuts over the hosts together, one component per piece: on a clean mesh (nothing absorbed
    // or grouped) this is ncuts on the stored mesh itself.
    Shape sub;
    sub.name = shape.name;
    sub.mesh = sub_mesh(p.mesh, host_faces);
    sub.components.resize(static_cast<Eigen::Index>(host_faces.size()));
    for (size_t i = 0; i < host_faces.size(); ++i)
      sub.components[static_cast<Eigen::Index>(i)] =
          pieces.piece[static_cast<size_t>(host_faces[i])];
    sub.labels = Eigen::VectorXi::Constant(sub.components.size(), -1);
    const std::vector<int> ids =
        ncuts_->segment(sub, std::min<int>(n_segments, static_cast<int>(host_faces.size())));
    std::vector<int> working(static_cast<size_t>(nw), -1);
    for (size_t i = 0; i < host_faces.size(); ++i)
      working[static_cast<size_t>(host_faces[i])] = ids[i];
    // The other faces of a piece take the segment of the nearest face of its host.
    std::vector<std::vector<int>> host_of(static_cast<size_t>(pieces.count)),
        rest_of(static_cast<size_t>(pieces.count));
    for (int f = 0; f < nw; ++f)
      (working[static_cast<size_t>(f)] >= 0
           ? host_of
           : rest_of)[static_cast<size_t>(pieces.piece[static_cast<size_t>(f)])]
          .push_back(f);
    const Eigen::MatrixXd centroid = face_centroids(p.mesh.V, p.mesh.F);
    for (int i = 0; i < pieces.count; ++i) {
      const auto& rest = rest_of[static_cast<size_t>(i)];
      if (rest.empty()) continue;
      const auto& hosts = host_of[static_cast<size_t>(i)];
      Eigen::MatrixXd pts(static_cast<Eigen::Index>(hosts.size()), 3);
      for (size_t j = 0; j < hosts.size(); ++j)
        pts.row(static_cast<Eigen::Index>(j)) = centroid.row(hosts[j]);
      const PointKdTree tree(std::move(pts));
      for (int f : rest)
        working[static_cast<size_t>(f)] = working[static_cast<size_t>(
            hosts[static_cast<size_t>(tree.nearest(centroid.row(f).transpose()))])];
    }
    std::vector<int> out(static_cast<size_t>(shape.num_faces()));
    for (int f = 0; f < shape.num_faces(); ++f)
      out[static_cast<size_t>(f)] = working[static_cast<size_t>(p.working_face[f])];
    compact_labels(out);
    return out;
  }

 private:
  AutoSegmentationOptions options_;
  std::unique_ptr<SegmentationAlgorithm> ncuts_;
};

}  // namespace

std::unique_ptr<SegmentationAlgorithm> make_auto_segmentation(
    const AutoSegmentationOptions& options) {
  return std::make_unique<AutoSegmentation>(options);
}

}  // namespace partsynth
