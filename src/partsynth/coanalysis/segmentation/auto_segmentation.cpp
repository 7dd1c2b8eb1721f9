#include "partsynth/coanalysis/segmentation/auto_segmentation.h"

#include <algorithm>
#include <vector>

#include "partsynth/coanalysis/segmentation/group_pieces.h"
#include "partsynth/coanalysis/segmentation/segment_postprocess.h"
#include "partsynth/geometry/mesh_measures.h"
#include "partsynth/geometry/point_kd_tree.h"

namespace partsynth {
namespace {

class AutoSegmentation : public SegmentationAlgorithm {
 public:
  explicit AutoSegmentation(const AutoSegmentationOptions& o)
      : options_(o), ncuts_(make_ncuts_segmentation(o.ncuts)) {}
  std::string name() const override { return "auto"; }
  bool reads_geometry_only() const override { return true; }

  std::vector<int> segment(const Shape& shape, int n_segments) const override {
    check_segment_request(name(), shape, n_segments);
    const PreparedShape p = prepare_shape(shape.mesh, options_.preparation);
    const Pieces pieces = group_pieces(p, std::max(1, options_.max_pieces));
    const std::vector<int> k = allocate_segments(pieces.area, pieces.faces, n_segments);
    const int nw = p.mesh.num_faces();
    const Eigen::VectorXd area = face_areas(p.mesh.V, p.mesh.F);
    std::vector<std::vector<int>> members(static_cast<size_t>(pieces.count));
    for (int f = 0; f < nw; ++f) members[static_cast<size_t>(pieces.piece[static_cast<size_t>(f)])].push_back(f);
    std::vector<int> working(static_cast<size_t>(nw), 0);
    int next = 0;
    for (int i = 0; i < pieces.count; ++i) {
      const std::vector<int>& faces = members[static_cast<size_t>(i)];
      if (k[static_cast<size_t>(i)] <= 1) {
        for (int f : faces) working[static_cast<size_t>(f)] = next;
        ++next;
        continue;
      }
      next += cut_piece(p, area, faces, k[static_cast<size_t>(i)], next, working);
    }
    std::vector<int> out(static_cast<size_t>(shape.num_faces()));
    for (int f = 0; f < shape.num_faces(); ++f) out[static_cast<size_t>(f)] = working[static_cast<size_t>(p.working_face[f])];
    compact_labels(out);
    return out;
  }

 private:
  /// Cut one piece (working faces `faces`) into about k segments with ids from `first`; returns
  /// how many ids it used.
  int cut_piece(const PreparedShape& p, const Eigen::VectorXd& area, const std::vector<int>& faces,
                int k, int first, std::vector<int>& working) const {
    // The piece's largest component (over shared vertices) is cut; the rest follow it.
    std::vector<std::pair<int, double>> comp_area;  // (component, area), sorted by component
    for (int f : faces) {
      const int c = p.component[f];
      auto it = std::lower_bound(comp_area.begin(), comp_area.end(), std::pair{c, -1.0});
      if (it == comp_area.end() || it->first != c) it = comp_area.insert(it, {c, 0.0});
      it->second += area[f];
    }
    int host = comp_area.front().first;
    double best = -1;
    for (const auto& [c, a] : comp_area)
      if (a > best) best = a, host = c;
    std::vector<int> host_faces;
    for (int f : faces)
      if (p.component[f] == host) host_faces.push_back(f);
    Shape sub;
    sub.name = "piece";
    sub.mesh = sub_mesh(p.mesh, host_faces);
    const int kk = std::min<int>(k, static_cast<int>(host_faces.size()));
    std::vector<int> ids = ncuts_->segment(sub, kk);
    const int used = compact_labels(ids);
    for (size_t i = 0; i < host_faces.size(); ++i) working[static_cast<size_t>(host_faces[i])] = first + ids[i];
    if (host_faces.size() < faces.size()) {
      const PointKdTree tree(face_centroids(sub.mesh.V, sub.mesh.F));
      for (int f : faces) {
        if (p.component[f] == host) continue;
        const Eigen::Vector3d c = (p.mesh.V.row(p.mesh.F(f, 0)) + p.mesh.V.row(p.mesh.F(f, 1)) +
                                   p.mesh.V.row(p.mesh.F(f, 2))) / 3.0;
        working[static_cast<size_t>(f)] = first + ids[static_cast<size_t>(tree.nearest(c))];
      }
    }
    return used;
  }

  /// The faces `faces` of `m` as a mesh of their own (vertices renumbered in order of use).
  static Mesh sub_mesh(const Mesh& m, const std::vector<int>& faces) {
    std::vector<int> id(static_cast<size_t>(m.num_vertices()), -1);
    Mesh out;
    out.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
    int nv = 0;
    for (size_t i = 0; i < faces.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        int& v = id[static_cast<size_t>(m.F(faces[i], c))];
        if (v < 0) v = nv++;
        out.F(static_cast<Eigen::Index>(i), c) = v;
      }
    out.V.resize(nv, 3);
    for (int v = 0; v < m.num_vertices(); ++v)
      if (id[static_cast<size_t>(v)] >= 0) out.V.row(id[static_cast<size_t>(v)]) = m.V.row(v);
    return out;
  }

  AutoSegmentationOptions options_;
  std::unique_ptr<SegmentationAlgorithm> ncuts_;
};

}  // namespace

std::unique_ptr<SegmentationAlgorithm> make_auto_segmentation(const AutoSegmentationOptions& options) {
  return std::make_unique<AutoSegmentation>(options);
}

}  // namespace partsynth
