#include "partsynth/synth/exchange_part.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <tuple>
#include <utility>

#include "partsynth/core/error.h"
#include "partsynth/explore/edit_parameters.h"
#include "partsynth/explore/session_parts.h"
#include "partsynth/geometry/sub_mesh.h"
#include "partsynth/graph/spatial_features.h"
#include "partsynth/synth/surface_gap.h"

namespace partsynth {
namespace {

/// The donor part's own mesh (compacted vertices) and per-face provenance.
struct DonorPart {
  Mesh mesh;
  std::vector<FaceSource> provenance;
};

DonorPart extract_part(const CollectionContext& ctx, int shape, int part) {
  const Shape& s = ctx.shapes[static_cast<size_t>(shape)];
  const PartNode& node =
      ctx.analysis.graphs[static_cast<size_t>(shape)].parts[static_cast<size_t>(part)];
  DonorPart d;
  d.mesh = sub_mesh(s.mesh, node.faces);
  for (const int f : node.faces) d.provenance.push_back({shape, part, f});
  return d;
}

/// The donor edge a*: between a part labeled `lp` and one labeled `lq`, closest in parameters.
int choose_donor_edge(const CollectionContext& ctx, int donor, int lp, int lq,
                      const Eigen::VectorXd& y, int relation) {
  const ShapeGraph& g = ctx.analysis.graphs[static_cast<size_t>(donor)];
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t e = 0; e < g.adjacency.size(); ++e) {
    const AdjacencyEdge& a = g.adjacency[e];
    const int la = g.parts[static_cast<size_t>(a.p)].label,
              lb = g.parts[static_cast<size_t>(a.q)].label;
    if (!((la == lp && lb == lq) || (la == lq && lb == lp))) continue;
    double d = 0.0;
    if (relation >= 0) {
      const Relation& rel = ctx.analysis.relations[static_cast<size_t>(relation)];
      const int row = ctx.analysis.relation_edge_index(relation, donor, static_cast<int>(e));
      if (rel.num_params > 0 && row >= 0 && y.size() == rel.num_params)
        d = (rel.scores.row(row).transpose() - y).norm();
    }
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(e);
    }
  }
  return best;
}

/// d(a) / d(b) of two OBB diameters (1 when b has none).
double diameter_ratio(const Obb& a, const Obb& b) {
  const double db = b.diameter();
  return db > 0 ? a.diameter() / db : 1.0;
}

/// "4.8×" for a scale factor or a size ratio.
std::string format_factor(double k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g×", k);
  return buf;
}

}  // namespace

const char* exchange_scale_name(ExchangeScale s) {
  switch (s) {
    case ExchangeScale::automatic:
      return "auto";
    case ExchangeScale::contact_diameter:
      return "contact";
    case ExchangeScale::anchor_size:
      return "anchor";
    case ExchangeScale::none:
      return "none";
  }
  return "?";
}

std::optional<ExchangeScale> parse_exchange_scale(const std::string& name) {
  for (const ExchangeScale s : {ExchangeScale::automatic, ExchangeScale::contact_diameter,
                                ExchangeScale::anchor_size, ExchangeScale::none})
    if (name == exchange_scale_name(s)) return s;
  return std::nullopt;
}

ExchangeResult exchange_part(const CollectionContext& ctx, const SessionShape& shape,
                             const EdgeSelection& sel, int donor, const ExchangeOptions& options) {
  check_selection(shape, sel);
  if (donor < 0 || donor >= ctx.num_shapes())
    throw UsageError("exchange: donor shape " + std::to_string(donor) + " out of range");
  const ShapeGraph& g = shape.graph;
  const int m = moving_part(g, sel), a = anchor_part(g, sel);
  const int lm = g.parts[static_cast<size_t>(m)].label, la = g.parts[static_cast<size_t>(a)].label;
  const std::string donor_name = ctx.shapes[static_cast<size_t>(donor)].name;
  auto lname = [&](int l) { return l >= 0 && l < ctx.labels.size() ? ctx.labels.names[l] : "?"; };

  ExchangeResult out;
  out.donor_shape = donor;
  const ShapeGraph& dg = ctx.analysis.graphs[static_cast<size_t>(donor)];
  const int relation = shape.edge_relation[static_cast<size_t>(sel.edge)];
  int de = options.donor_edge;
  if (de >= 0) {
    if (de >= static_cast<int>(dg.adjacency.size()))
      throw UsageError("exchange: donor edge " + std::to_string(de) + " out of range for shape " +
                       donor_name);
  } else {
    de = choose_donor_edge(ctx, donor, lm, la, shape.parameters[static_cast<size_t>(sel.edge)],
                           relation);
  }
  if (de < 0)
    throw UsageError("exchange: shape " + donor_name + " has no " + lname(lm) +
                     " part adjacent to a " + lname(la) + " part");
  const AdjacencyEdge& dedge = dg.adjacency[static_cast<size_t>(de)];
  const int dp = dg.parts[static_cast<size_t>(dedge.p)].label == lm ? dedge.p : dedge.q;
  const int dq = dp == dedge.p ? dedge.q : dedge.p;
  if (dg.parts[static_cast<size_t>(dp)].label != lm ||
      dg.parts[static_cast<size_t>(dq)].label != la)
    throw UsageError("exchange: donor edge " + std::to_string(de) + " of " + donor_name +
                     " does not join a " + lname(lm) + " part and a " + lname(la) + " part");
  out.donor_edge = de;
  out.donor_part = dp;
  const DonorPart part = extract_part(ctx, donor, dp);
  const Obb& donor_obb = dg.parts[static_cast<size_t>(dp)].obb;

  // The parts to replace and the edge each is aligned on.
  std::vector<int> P = options.replace_symmetric ? g.symmetric_group(m) : std::vector<int>{m};
  const std::vector<int> Q = g.symmetric_group(a);
  std::vector<int> replaced, aligned_edge;
  for (int pi : P) {
    int best = -1, rank = 3;
    for (int e : edges_of_part(g, pi)) {
      const AdjacencyEdge& x = g.adjacency[static_cast<size_t>(e)];
      const int other = x.p == pi ? x.q : x.p;
      if (g.parts[static_cast<size_t>(other)].label != la) continue;
      const int r = (pi == m && e == sel.edge)                      ? 0
                    : other == a                                    ? 1
                    : std::binary_search(Q.begin(), Q.end(), other) ? 2
                                                                    : 3;
      if (best < 0 || r < rank) best = e, rank = r;
    }
    if (best < 0) {
      out.notices.push_back("part " + part_description(shape, ctx, pi) + " is symmetric to part " +
                            std::to_string(m) + " but touches no " + lname(la) + " part: kept");
      continue;
    }
    replaced.push_back(pi);
    aligned_edge.push_back(best);
  }

  // Place one copy of p* per replaced part.
  struct Placed {
    Mesh mesh;
    Obb obb;
    ContactAlignment alignment;
    Contact target;
    Eigen::Vector3d target_part_center;
    ExchangeScale scale_mode = ExchangeScale::contact_diameter;
  };
  std::vector<Placed> placed;
  for (size_t i = 0; i < replaced.size(); ++i) {
    const AdjacencyEdge& x = g.adjacency[static_cast<size_t>(aligned_edge[i])];
    Placed pl;
    pl.target = x.contact;
    pl.target_part_center = g.parts[static_cast<size_t>(replaced[i])].obb.center;
    const int anchor_i = x.p == replaced[i] ? x.q : x.p;
    pl.scale_mode =
        options.scale == ExchangeScale::automatic ? ExchangeScale::anchor_size : options.scale;
    double forced = 0.0;
    if (pl.scale_mode == ExchangeScale::none) forced = 1.0;
    if (pl.scale_mode == ExchangeScale::anchor_size) {
      const double da = g.parts[static_cast<size_t>(anchor_i)].obb.diameter();
      const double dd = dg.parts[static_cast<size_t>(dq)].obb.diameter();
      forced = da > 0 && dd > 0 ? da / dd : 1.0;
    }
    pl.alignment =
        align_contacts(x.contact, pl.target_part_center, dedge.contact, donor_obb.center, forced);
    const double k = pl.alignment.scale;
    if (!(k <= options.max_scale && k * options.max_scale >= 1.0))
      throw UsageError("exchange: the " + lname(lm) + " of " + donor_name + " would be scaled " +
                       format_factor(k) + " to replace part " + std::to_string(replaced[i]) + " (" +
                       exchange_scale_name(pl.scale_mode) + " scale; the bound is " +
                       format_factor(options.max_scale) +
                       " either way): try scale \"anchor\" or "
                       "\"none\", or another donor");
    pl.mesh = part.mesh;
    transform_points(pl.mesh.V, pl.alignment.transform);
    if (pl.alignment.mirrored) pl.mesh.F.col(1).swap(pl.mesh.F.col(2));  // keep normals outward
    pl.obb = transform_obb(donor_obb, pl.alignment.transform);
    if (pl.alignment.scale_fallback)
      out.notices.push_back("a contact diameter is 0: part " + std::to_string(replaced[i]) +
                            " was exchanged without scaling");
    placed.push_back(std::move(pl));
  }

  // Build the result: remove the replaced parts, append the placed ones, rewire their edges.
  SessionShape res = shape;
  struct OldEdge {
    int other;
    Contact contact;
    AdjacencyKind kind;
  };
  std::vector<std::vector<OldEdge>> old_edges(replaced.size());
  for (size_t i = 0; i < replaced.size(); ++i)
    for (int e : edges_of_part(g, replaced[i])) {
      const AdjacencyEdge& x = g.adjacency[static_cast<size_t>(e)];
      old_edges[i].push_back({x.p == replaced[i] ? x.q : x.p, x.contact, x.kind});
    }
  std::vector<SymmetryEdge> old_sym;
  for (const SymmetryEdge& s : g.symmetry)
    if (std::find(replaced.begin(), replaced.end(), s.a) != replaced.end() &&
        std::find(replaced.begin(), replaced.end(), s.b) != replaced.end())
      old_sym.push_back(s);
  const std::vector<int> map = remove_parts(res, replaced);
  std::vector<int> new_index(replaced.size());
  PartOrigin origin{donor, dp, false, true};
  for (size_t i = 0; i < replaced.size(); ++i)
    new_index[i] = append_part(res, placed[i].mesh, lm, origin, part.provenance, placed[i].obb);
  auto new_of = [&](int old) {
    for (size_t i = 0; i < replaced.size(); ++i)
      if (replaced[i] == old) return new_index[i];
    return map[static_cast<size_t>(old)];
  };
  int selected_new_edge = -1;
  for (size_t i = 0; i < replaced.size(); ++i)
    for (const OldEdge& x : old_edges[i]) {
      const int other = new_of(x.other);
      if (other < 0) continue;
      const int e = add_edge(res, ctx, new_index[i], other, x.contact, x.kind);
      if (replaced[i] == m && x.other == a) selected_new_edge = e;
    }
  for (const SymmetryEdge& s : old_sym) {
    SymmetryEdge t = s;
    t.a = new_of(s.a);
    t.b = new_of(s.b);
    if (t.a > t.b) std::swap(t.a, t.b);
    res.graph.symmetry.push_back(t);
  }

  // Quality of every placement.
  const double diag = res.graph.shape_diagonal > 0 ? res.graph.shape_diagonal : 1.0;
  for (size_t i = 0; i < replaced.size(); ++i) {
    const Placed& pl = placed[i];
    const AdjacencyEdge& x = g.adjacency[static_cast<size_t>(aligned_edge[i])];
    const int anchor_old = x.p == replaced[i] ? x.q : x.p;
    ExchangeQuality q;
    q.part = new_index[i];
    q.anchor = new_of(anchor_old);
    q.mirrored = pl.alignment.mirrored;
    q.scale = pl.alignment.scale;
    q.scale_mode = pl.scale_mode;
    q.donor_size_ratio = diameter_ratio(donor_obb, dg.parts[static_cast<size_t>(dq)].obb);
    q.replaced_size_ratio = diameter_ratio(g.parts[static_cast<size_t>(replaced[i])].obb,
                                           g.parts[static_cast<size_t>(anchor_old)].obb);
    q.size_ratio = diameter_ratio(res.graph.parts[static_cast<size_t>(q.part)].obb,
                                  res.graph.parts[static_cast<size_t>(q.anchor)].obb);
    const int new_edge = find_edge(res.graph, q.part, q.anchor);
    const int rel = new_edge >= 0 ? res.edge_relation[static_cast<size_t>(new_edge)] : -1;
    if (new_edge >= 0) q.scale_feature = res.base_features[static_cast<size_t>(new_edge)][k_scale];
    if (rel >= 0) {
      const Relation& R = ctx.analysis.relations[static_cast<size_t>(rel)];
      q.scale_feature_min = R.feature_min[k_scale];
      q.scale_feature_max = R.feature_max[k_scale];
      // s is stored with the lower label first: d(label_a part) / d(label_b part).
      double lo = relative_scale_from_bounded(q.scale_feature_min, true);
      double hi = relative_scale_from_bounded(q.scale_feature_max, true);
      if (lm != R.label_a) std::tie(lo, hi) = std::make_pair(1.0 / hi, 1.0 / lo);
      q.size_ratio_min = lo;
      q.size_ratio_max = hi;
      const double tol = std::max(1.0, options.proportion_tolerance);
      q.out_of_proportion = !(q.size_ratio * tol >= lo && q.size_ratio <= hi * tol);
    }
    const double change = std::max(1.0, options.proportion_change);
    const double distortion = q.size_ratio / q.donor_size_ratio;
    if (!(distortion <= change && distortion * change >= 1.0)) q.out_of_proportion = true;
    if (q.out_of_proportion) {
      std::string range;
      if (rel >= 0)
        range = ", the collection's " + lname(lm) + "-" + lname(la) + " pairs " +
                format_factor(q.size_ratio_min) + "–" + format_factor(q.size_ratio_max);
      out.notices.push_back("part " + std::to_string(q.part) + " (" + lname(lm) + " of " +
                            donor_name + ", scaled " + format_factor(q.scale) + " by " +
                            exchange_scale_name(q.scale_mode) +
                            ") is out of proportion: " + format_factor(q.size_ratio) +
                            " the size of the " + lname(la) + " it sits on, against " +
                            format_factor(q.donor_size_ratio) + " on " + donor_name + range +
                            " (the replaced part: " + format_factor(q.replaced_size_ratio) + ")");
    }
    const Similarity& T = pl.alignment.transform;
    q.center_gap = (T.apply(dedge.contact.center) - pl.target.center).norm() / diag;
    const Eigen::Vector3d nt = pl.alignment.target_frame.col(2);
    const Eigen::Vector3d nd = T.rotation * pl.alignment.donor_frame.col(2);
    q.normal_angle = std::acos(std::clamp(nt.normalized().dot(nd.normalized()), -1.0, 1.0));
    q.same_side = (pl.obb.center - pl.target.center).dot(nt) > 0 ||
                  (pl.target_part_center - pl.target.center).dot(nt) <= 0;
    const double rho = options.quality_radius * std::max(pl.target.diameter, 1e-3 * diag);
    const Mesh& mesh = res.geometry->mesh;
    std::vector<int> verts;
    std::vector<char> seen(static_cast<size_t>(mesh.num_vertices()), 0);
    for (int f : res.graph.parts[static_cast<size_t>(q.part)].faces)
      for (int k = 0; k < 3; ++k)
        if (!seen[static_cast<size_t>(mesh.F(f, k))]) {
          seen[static_cast<size_t>(mesh.F(f, k))] = 1;
          verts.push_back(mesh.F(f, k));
        }
    q.surface_gap = surface_gap(mesh, verts, res.graph.parts[static_cast<size_t>(q.anchor)].faces,
                                pl.target.center, rho) /
                    diag;
    out.quality.push_back(q);
  }
  out.replaced_parts = replaced;
  out.new_parts = new_index;
  if (selected_new_edge >= 0) {
    const AdjacencyEdge& e = res.graph.adjacency[static_cast<size_t>(selected_new_edge)];
    out.selection = EdgeSelection{selected_new_edge, e.p != new_of(m)};
  }
  out.shape = std::move(res);
  return out;
}

ExchangeResult exchange_part(Session& session, int donor, const ExchangeOptions& options) {
  if (!session.selection()) throw UsageError("exchange: no edge selected (select an edge first)");
  ExchangeResult r =
      exchange_part(session.collection(), session.shape(), *session.selection(), donor, options);
  session.commit(r.shape, r.selection,
                 "exchange with " + session.collection().shapes[static_cast<size_t>(donor)].name);
  return r;
}

}  // namespace partsynth
