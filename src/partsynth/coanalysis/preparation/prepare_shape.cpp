#include "partsynth/coanalysis/preparation/prepare_shape.h"

#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

#include "partsynth/geometry/point_kd_tree.h"

#include "partsynth/coanalysis/preparation/absorb_small_components.h"
#include "partsynth/coanalysis/preparation/bridge_components.h"
#include "partsynth/coanalysis/preparation/degenerate_faces.h"
#include "partsynth/coanalysis/preparation/orient_faces.h"
#include "partsynth/coanalysis/preparation/weld_vertices.h"
#include "partsynth/core/error.h"
#include "partsynth/geometry/mesh_measures.h"

namespace partsynth {
namespace {

/// Working faces and vertices = the stored ones (used when preparation is off or would leave
/// no face).
void identity_copy(const Mesh& stored, PreparedShape& p) {
  p.mesh = stored;
  const int nf = stored.num_faces();
  p.original_face.resize(nf);
  p.working_face.resize(nf);
  for (int f = 0; f < nf; ++f) p.original_face[f] = p.working_face[f] = f;
  p.vertex_map.resize(stored.num_vertices());
  for (int v = 0; v < stored.num_vertices(); ++v) p.vertex_map[v] = v;
}

}  // namespace

std::string PreparationOptions::key() const {
  if (!enabled) return "preparation-v1;off";
  std::ostringstream s;
  s << std::setprecision(17) << "preparation-v1;weld=" << weld_relative
    << ";degenerate=" << degenerate_relative_area << ";small=" << small_component_share
    << ";orient=" << (orient ? 1 : 0);
  return s.str();
}

void PreparationOptions::validate() const {
  if (!(weld_relative >= 0 && weld_relative <= 0.1))
    throw PreconditionError("preparation: weld_relative must be in [0, 0.1]");
  if (!(degenerate_relative_area >= 0 && degenerate_relative_area <= 1e-3))
    throw PreconditionError("preparation: degenerate_relative_area must be in [0, 1e-3]");
  if (!(small_component_share >= 0 && small_component_share < 0.5))
    throw PreconditionError("preparation: small_component_share must be in [0, 0.5)");
}

PreparedShape prepare_shape(const Mesh& stored, const PreparationOptions& options) {
  options.validate();
  PreparedShape p;
  PreparationReport& r = p.report;
  const int nf = stored.num_faces();
  r.faces = nf;
  if (nf > 0) r.components_before = face_components(stored.F).count;
  bool prepared = false;
  if (options.enabled && nf > 0) {
    r.weld_tolerance = weld_tolerance(stored.V, stored.F, options.weld_relative);
    const WeldResult weld = weld_vertices(stored.V, stored.F, r.weld_tolerance);
    Eigen::MatrixXi WF(nf, 3);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) WF(f, k) = weld.vertex_map[stored.F(f, k)];
    const SetAsideFaces aside = find_set_aside_faces(weld.V, WF, options.degenerate_relative_area);
    if (!aside.kept.empty()) {
      prepared = true;
      r.vertices_welded = weld.welded;
      r.degenerate_faces = static_cast<int>(aside.degenerate.size());
      r.duplicate_faces = static_cast<int>(aside.duplicate.size());
      // Kept faces, with the vertices only set-aside faces used dropped (order preserved).
      const int nk = static_cast<int>(aside.kept.size());
      std::vector<int> compact(static_cast<size_t>(weld.V.rows()), -1);
      for (int f : aside.kept)
        for (int k = 0; k < 3; ++k) compact[static_cast<size_t>(WF(f, k))] = 0;
      int nv = 0;
      for (int& c : compact)
        if (c == 0) c = nv++;
      p.mesh.V.resize(nv, 3);
      for (int v = 0; v < weld.V.rows(); ++v)
        if (compact[static_cast<size_t>(v)] >= 0)
          p.mesh.V.row(compact[static_cast<size_t>(v)]) = weld.V.row(v);
      p.mesh.F.resize(nk, 3);
      p.original_face.resize(nk);
      p.working_face = Eigen::VectorXi::Constant(nf, -1);
      for (int i = 0; i < nk; ++i) {
        const int f = aside.kept[static_cast<size_t>(i)];
        for (int k = 0; k < 3; ++k) p.mesh.F(i, k) = compact[static_cast<size_t>(WF(f, k))];
        p.original_face[i] = f;
        p.working_face[f] = i;
      }
      p.vertex_map = Eigen::VectorXi::Constant(stored.num_vertices(), -1);
      for (int v = 0; v < stored.num_vertices(); ++v)
        if (weld.vertex_map[v] >= 0)
          p.vertex_map[v] = compact[static_cast<size_t>(weld.vertex_map[v])];
      for (int f : aside.duplicate)
        p.working_face[f] = p.working_face[aside.twin[static_cast<size_t>(f)]];
      // Degenerate faces: a kept face sharing a working vertex, else the nearest centroid.
      std::vector<int> first_face(static_cast<size_t>(nv), -1);
      for (int i = nk - 1; i >= 0; --i)
        for (int k = 0; k < 3; ++k) first_face[static_cast<size_t>(p.mesh.F(i, k))] = i;
      std::vector<int> orphans;
      for (int f : aside.degenerate) {
        for (int k = 0; k < 3 && p.working_face[f] < 0; ++k) {
          const int w = p.vertex_map[stored.F(f, k)];
          if (w >= 0) p.working_face[f] = first_face[static_cast<size_t>(w)];
        }
        if (p.working_face[f] < 0) orphans.push_back(f);
      }
      if (!orphans.empty()) {
        const Eigen::MatrixXd C = face_centroids(p.mesh.V, p.mesh.F);
        const PointKdTree tree(C);
        for (int f : orphans) {
          const Eigen::Vector3d q = (stored.V.row(stored.F(f, 0)) + stored.V.row(stored.F(f, 1)) +
                                     stored.V.row(stored.F(f, 2))) /
                                    3.0;
          p.working_face[f] = tree.nearest(q);
        }
      }
      if (options.orient) {
        const OrientResult o = orient_faces(p.mesh.V, p.mesh.F);
        r.faces_reoriented = o.faces_flipped;
        r.orientation_conflicts = o.conflicts;
      }
    }
  }
  if (!prepared) identity_copy(stored, p);
  {
    std::vector<char> used(static_cast<size_t>(stored.num_vertices()), 0);
    for (Eigen::Index i = 0; i < stored.F.size(); ++i)
      used[static_cast<size_t>(stored.F.data()[i])] = 1;
    for (char u : used) r.vertices += u;
  }
  if (p.mesh.num_faces() > 0) {
    const FaceComponents fc = face_components(p.mesh.F);
    p.component = fc.component;
    p.num_components = fc.count;
    const AbsorbResult a = absorb_small_components(p.mesh.V, p.mesh.F, p.component, fc.count,
                                                   options.small_component_share);
    p.part = a.part;
    p.num_parts = a.parts;
    r.small_components_absorbed = a.absorbed;
  }
  r.components_welded = p.num_components;
  r.components_after = p.num_parts;
  BridgeStats bs;
  p.bridges = bridge_components(p.mesh, &bs);
  r.gaps_bridged = bs.bridges;
  const double diag = bounding_box_diagonal(p.mesh.V);
  r.largest_gap = diag > 0 ? bs.largest / diag : 0.0;
  return p;
}

}  // namespace partsynth
