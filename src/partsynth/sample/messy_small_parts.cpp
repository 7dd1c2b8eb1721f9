// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include <algorithm>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "partsynth/sample/messy_defects.h"
#include "partsynth/sample/primitives.h"

namespace partsynth::sample {
namespace {

/// Append `shell` (a closed mesh) moved by `t` as a new component labelled `label`.
void add_shell(MessyMesh& m, const Mesh& shell, const Eigen::Affine3d& t, int label,
               const std::string& name) {
  const int c = m.add_component(name);
  const int base = static_cast<int>(m.V.size());
  for (int v = 0; v < shell.num_vertices(); ++v) m.add_vertex(t * Eigen::Vector3d(shell.V.row(v)));
  for (int f = 0; f < shell.num_faces(); ++f)
    m.add_face(base + shell.F(f, 0), base + shell.F(f, 1), base + shell.F(f, 2), label, c);
}

}  // namespace

void add_small_parts(MessyMesh& m, Rng& rng, const MessyIntensity& in, MessyReport& r) {
  const double diag = m.diagonal();
  const int nf = m.num_faces();
  if (nf == 0 || !(diag > 0)) return;
  // Area-weighted face choice over the live faces.
  std::vector<double> cumulative(static_cast<size_t>(nf), 0.0);
  double total = 0;
  for (int f = 0; f < nf; ++f) {
    if (!m.removed[static_cast<size_t>(m.component[static_cast<size_t>(f)])]) total += m.area(f);
    cumulative[static_cast<size_t>(f)] = total;
  }
  if (!(total > 0)) return;
  const int bolts =
      in.small_parts_max > 0 ? rng.integer(in.small_parts_min, in.small_parts_max) : 0;
  for (int i = 0; i < bolts; ++i) {
    const double pick = rng.uniform(0, total);
    const int f = static_cast<int>(std::upper_bound(cumulative.begin(), cumulative.end(), pick) -
                                   cumulative.begin());
    const int face = std::min(f, nf - 1);
    const Eigen::Vector3d n = m.normal(face);
    if (n.isZero()) continue;
    const double radius = diag * rng.uniform(0.006, 0.015);
    const double height = radius * rng.uniform(0.6, 1.6);
    const Mesh bolt = frustum(radius, radius * rng.uniform(0.6, 1.0), height, 8);
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.translate(m.centroid(face) - 0.4 * height * n);
    t.rotate(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), n));
    add_shell(m, bolt, t, m.label[static_cast<size_t>(face)], "bolt_" + std::to_string(i));
    r.counts["small-parts"] += 1;
  }
  // Glides under the parts that rest on the ground (lowest point within 0.1% of the diagonal).
  double ground = std::numeric_limits<double>::infinity();
  for (int f = 0; f < nf; ++f)
    if (!m.removed[static_cast<size_t>(m.component[static_cast<size_t>(f)])])
      for (int k = 0; k < 3; ++k)
        ground = std::min(
            ground,
            m.V[static_cast<size_t>(m.F[static_cast<size_t>(f)][static_cast<size_t>(k)])].y());
  const int ncomp = m.num_components();
  int glides = 0;
  for (int c = 0; c < ncomp; ++c) {
    if (m.removed[static_cast<size_t>(c)] ||
        m.component_names[static_cast<size_t>(c)].rfind("bolt_", 0) == 0)
      continue;
    const std::vector<int> faces = m.faces_of(c);
    if (faces.empty()) continue;
    Eigen::Vector3d low(0, std::numeric_limits<double>::infinity(), 0);
    for (int f : faces)
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& p =
            m.V[static_cast<size_t>(m.F[static_cast<size_t>(f)][static_cast<size_t>(k)])];
        if (p.y() < low.y()) low = p;
      }
    if (low.y() > ground + 1e-3 * diag || !rng.chance(in.glide_probability)) continue;
    const double radius = diag * rng.uniform(0.008, 0.015);
    const double height = diag * rng.uniform(0.004, 0.008);
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.translate(Eigen::Vector3d(low.x(), ground - 0.5 * height, low.z()));
    add_shell(m, frustum(radius, radius, height, 8), t, m.label[static_cast<size_t>(faces[0])],
              "glide_" + std::to_string(glides++));
    r.counts["glides"] += 1;
  }
}

}  // namespace partsynth::sample
