// Every kept shape of a small remix, recomputed from the GLB it was written to and checked against
// each criterion independently of the remix's own code paths (brute-force pair loops instead of
// OBB trees, a support-function test instead of the convex hull, the covariance's inverse instead
// of its factorisation, the relations' features from the file's own shape graph); the scripts
// replay to the same GLB through `partsynth synth`; remixes are deterministic per seed whatever the
// batch size; the CLI writes a complete folder or nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/LU>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "analyzed_db_fixture.h"
#include "partsynth/explore/collection_context.h"
#include "partsynth/geometry/obb.h"
#include "partsynth/geometry/point_triangle_distance.h"
#include "partsynth/geometry/triangle_intersection.h"
#include "partsynth/graph/build_shape_graph.h"
#include "partsynth/graph/find_symmetry.h"
#include "partsynth/io/mesh_file.h"
#include "partsynth/param/collection_analysis.h"
#include "partsynth/store/database.h"
#include "partsynth/synth/remix/remix.h"
#include "partsynth/synth/remix/remix_report.h"
#include "partsynth/synth/remix/shape_distance.h"
#include "run_cli.h"
#include "test_data.h"

namespace partsynth {
namespace remix_glb_test {

using json = nlohmann::json;
namespace fs = std::filesystem;

/// 40 sample chairs, imported and analyzed once per test process.
fs::path remix_db() {
  static const fs::path path = testing::analyzed_chairs_db("remix-db");
  return path;
}

std::shared_ptr<const CollectionContext> remix_ctx() {
  static auto ctx = std::make_shared<const CollectionContext>(
      load_collection_context(Database::open(remix_db())));
  return ctx;
}

RemixOptions small_remix(int count, std::uint64_t seed) {
  RemixOptions o;
  o.count = count;
  o.seed = seed;
  o.max_candidates = 400;
  return o;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The GLB's JSON chunk.
json glb_json(const std::string& bytes) {
  std::uint32_t len = 0;
  std::memcpy(&len, bytes.data() + 12, 4);
  return json::parse(bytes.substr(20, len));
}

struct GlbParts {
  Mesh mesh;
  std::vector<std::vector<int>> parts;  ///< faces per component
  std::vector<int> labels;              ///< per component
  double diagonal = 0;
};

GlbParts read_parts(const fs::path& p) {
  const MeshFile mf = read_mesh_file(p);
  GlbParts g;
  g.mesh = mf.shape.mesh;
  const int n = mf.shape.components.maxCoeff() + 1;
  g.parts.resize(static_cast<size_t>(n));
  g.labels.assign(static_cast<size_t>(n), -1);
  for (int f = 0; f < g.mesh.num_faces(); ++f) {
    g.parts[static_cast<size_t>(mf.shape.components[f])].push_back(f);
    g.labels[static_cast<size_t>(mf.shape.components[f])] = mf.shape.labels[f];
  }
  const Eigen::Vector3d lo = g.mesh.V.colwise().minCoeff(), hi = g.mesh.V.colwise().maxCoeff();
  g.diagonal = (hi - lo).norm();
  return g;
}

Eigen::Vector3d vtx(const Mesh& m, int f, int k) { return m.V.row(m.F(f, k)).transpose(); }

bool boxes_meet(const Mesh& m, int f, int g) {
  for (int d = 0; d < 3; ++d) {
    const double a0 = std::min({m.V(m.F(f, 0), d), m.V(m.F(f, 1), d), m.V(m.F(f, 2), d)});
    const double a1 = std::max({m.V(m.F(f, 0), d), m.V(m.F(f, 1), d), m.V(m.F(f, 2), d)});
    const double b0 = std::min({m.V(m.F(g, 0), d), m.V(m.F(g, 1), d), m.V(m.F(g, 2), d)});
    const double b1 = std::max({m.V(m.F(g, 0), d), m.V(m.F(g, 1), d), m.V(m.F(g, 2), d)});
    if (a1 < b0 - 1e-9 || b1 < a0 - 1e-9) return false;
  }
  return true;
}

/// Total crossing length of two parts, every face pair tested.
double brute_crossing(const GlbParts& g, int a, int b) {
  double len = 0;
  for (int f : g.parts[static_cast<size_t>(a)])
    for (int h : g.parts[static_cast<size_t>(b)]) {
      if (!boxes_meet(g.mesh, f, h)) continue;
      const TriTriResult r =
          tri_tri_intersection(vtx(g.mesh, f, 0), vtx(g.mesh, f, 1), vtx(g.mesh, f, 2),
                               vtx(g.mesh, h, 0), vtx(g.mesh, h, 1), vtx(g.mesh, h, 2));
      if (r.intersect) len += std::max((r.p1 - r.p0).norm(), 1e-300);
    }
  return len;
}

/// 0 when the parts meet, else the smallest vertex-to-face distance either way.
double brute_gap(const GlbParts& g, int a, int b) {
  if (brute_crossing(g, a, b) > 0) return 0.0;
  double best = INFINITY;
  for (auto [x, y] : {std::pair{a, b}, std::pair{b, a}})
    for (int f : g.parts[static_cast<size_t>(x)])
      for (int k = 0; k < 3; ++k)
        for (int h : g.parts[static_cast<size_t>(y)])
          best =
              std::min(best, point_triangle_squared_distance(vtx(g.mesh, f, k), vtx(g.mesh, h, 0),
                                                             vtx(g.mesh, h, 1), vtx(g.mesh, h, 2)));
  return std::sqrt(best);
}

/// Standing margin by the support function of the ground points over 7200 directions: for a point
/// inside a convex polygon, min over unit d of (max_p d·p − d·c) is its distance to the boundary.
double brute_margin(const Mesh& m, double tol) {
  double area_sum = 0, lo = INFINITY;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (int f = 0; f < m.num_faces(); ++f) {
    const double A = 0.5 * (vtx(m, f, 1) - vtx(m, f, 0)).cross(vtx(m, f, 2) - vtx(m, f, 0)).norm();
    com += A * (vtx(m, f, 0) + vtx(m, f, 1) + vtx(m, f, 2)) / 3;
    area_sum += A;
  }
  com /= area_sum;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) lo = std::min(lo, m.V(v, 1));
  const Eigen::Vector3d blo = m.V.colwise().minCoeff(), bhi = m.V.colwise().maxCoeff();
  const double diag = (bhi - blo).norm();
  double margin = INFINITY;
  for (int i = 0; i < 7200; ++i) {
    const double t = 2 * M_PI * i / 7200;
    const double dx = std::cos(t), dz = std::sin(t);
    double support = -INFINITY;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v)
      if (m.V(v, 1) <= lo + tol * diag)
        support = std::max(support, dx * m.V(v, 0) + dz * m.V(v, 2));
    margin = std::min(margin, support - (dx * com.x() + dz * com.z()));
  }
  return margin / diag;
}

/// Chamfer distance of two sample sets, every pair compared.
double brute_chamfer(const Eigen::MatrixXd& A, double da, const Eigen::MatrixXd& B, double db) {
  auto one_way = [](const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
    double s = 0;
    for (Eigen::Index i = 0; i < X.rows(); ++i)
      s += std::sqrt((Y.rowwise() - X.row(i)).rowwise().squaredNorm().minCoeff());
    return s / static_cast<double>(X.rows());
  };
  return 0.5 * (one_way(A, B) + one_way(B, A)) / std::max(da, db);
}

/// How far the relation features and distances recomputed from the written GLB may be from those
/// remix.json reports: the report reads the session's OBBs (an exchanged part keeps its donor's
/// OBB, moved and scaled with it), the file's parts get OBBs fitted anew to its float vertices.
/// Measured here: features up to 0.0045 apart (mostly the scale feature s), distances up to 0.017.
constexpr double k_feature_tolerance = 0.01;
constexpr double k_distance_tolerance = 0.05;

double diagonal_of(const Mesh& m) {
  return (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm();
}

TEST(RemixGlb, EveryKeptShapePassesEachCriterionRecomputedFromItsFile) {
  const auto ctx = remix_ctx();
  const RemixOptions o = small_remix(4, 5);
  const RemixResult r = run_remix(ctx, o);
  ASSERT_EQ(r.stats.kept, 4) << "built " << r.stats.built << " of " << r.stats.candidates;
  EXPECT_TRUE(r.stats.standing_applies);  // chairs stand
  const fs::path dir = testing::scratch_dir() / "out";
  write_remix_folder(dir, r, *ctx, o, "chairs.psdb", false, false);
  const json doc = json::parse(slurp(dir / "remix.json"));
  ASSERT_EQ(doc["shapes"].size(), 4u);
  const RemixThresholds& t = o.thresholds;

  std::vector<Eigen::MatrixXd> collection_samples;
  std::vector<double> collection_diag;
  for (const Shape& s : ctx->shapes) {
    collection_samples.push_back(surface_samples(s.mesh, o.samples));
    collection_diag.push_back(diagonal_of(s.mesh));
  }
  std::vector<Eigen::MatrixXd> kept_samples;
  std::vector<double> kept_diag;
  for (const json& s : doc["shapes"]) {
    SCOPED_TRACE(s["name"].get<std::string>());
    const fs::path file = dir / s["file"].get<std::string>();
    const GlbParts g = read_parts(file);
    const json& checks = s["checks"];
    std::set<std::pair<int, int>> adjacent;
    for (const json& e : s["adjacency"])
      adjacent.insert(std::minmax(e[0].get<int>(), e[1].get<int>()));
    ASSERT_FALSE(adjacent.empty());
    // contacts: every adjacent pair within 1 % of the diagonal.
    double worst_gap = 0;
    for (const auto& [a, b] : adjacent)
      worst_gap = std::max(worst_gap, brute_gap(g, a, b) / g.diagonal);
    EXPECT_LE(worst_gap, t.contact_gap + 1e-6);
    EXPECT_NEAR(worst_gap, checks["contacts"]["value"].get<double>(), 1e-5);
    // interpenetration: non-adjacent parts never cross.
    double crossing = 0;
    for (int a = 0; a < static_cast<int>(g.parts.size()); ++a)
      for (int b = a + 1; b < static_cast<int>(g.parts.size()); ++b)
        if (!adjacent.count({a, b})) crossing += brute_crossing(g, a, b);
    EXPECT_LE(crossing / g.diagonal, t.penetration + 1e-9);
    // standing: the centre of mass inside the ground contacts' hull.
    const double margin = brute_margin(g.mesh, t.ground_tolerance);
    EXPECT_GE(margin, t.stand_margin - 1e-6);
    EXPECT_NEAR(margin, checks["standing"]["value"].get<double>(), 1e-4);
    // relations: every edge's features (d_y, d_xz, θ, s) recomputed from the GLB's geometry —
    // the shape graph `analyze` would build from the file (parts, OBBs, contacts) — and its
    // Mahalanobis distance within the bound; remix.json's numbers are only compared with it.
    const Shape file_shape = read_mesh_file(file).shape;
    AnalysisOptions analysis;
    analysis.features = ctx->features;
    const ShapeGraph file_graph = build_shape_graph(file_shape, analysis.graph_options());
    const std::vector<Eigen::Vector4d> file_x = edge_features(file_graph, ctx->features);
    const auto component_of = [&](int part) {
      return file_shape.components[file_graph.parts[static_cast<size_t>(part)].faces.front()];
    };
    for (const json& e : checks["relations"]["detail"]) {
      ASSERT_FALSE(e["relation"].is_null());
      const std::string name = e["relation"].get<std::string>();
      const int rel =
          ctx->analysis.find_relation(ctx->label_index(name.substr(0, name.find('-'))),
                                      ctx->label_index(name.substr(name.find('-') + 1)));
      ASSERT_GE(rel, 0);
      const auto unordered = [](int a, int b) { return std::pair{std::min(a, b), std::max(a, b)}; };
      const auto parts = unordered(e["parts"][0].get<int>(), e["parts"][1].get<int>());
      int k = -1;
      for (size_t i = 0; i < file_graph.adjacency.size(); ++i)
        if (unordered(component_of(file_graph.adjacency[i].p),
                      component_of(file_graph.adjacency[i].q)) == parts)
          k = static_cast<int>(i);
      ASSERT_GE(k, 0) << "the file's parts " << parts.first << ", " << parts.second
                      << " are not adjacent in its shape graph";
      const Relation& R = ctx->analysis.relations[static_cast<size_t>(rel)];
      const Eigen::Vector4d x = file_x[static_cast<size_t>(k)];
      const Eigen::Matrix4d inv = (R.covariance + 1e-4 * Eigen::Matrix4d::Identity()).inverse();
      const double d = std::sqrt((x - R.mean).dot(inv * (x - R.mean)));
      EXPECT_LE(d, t.mahalanobis) << name << " " << e["parts"].dump();
      EXPECT_NEAR(d, e["distance"].get<double>(), k_distance_tolerance)
          << name << " " << e["parts"].dump();
      for (int f = 0; f < 4; ++f)
        EXPECT_NEAR(x[f], e["features"][f].get<double>(), k_feature_tolerance)
            << name << " " << e["parts"].dump() << " feature " << feature_name(f);
    }
    // symmetry: the symmetric pairs are found again on the file's parts.
    std::vector<PartNode> nodes(g.parts.size());
    for (size_t p = 0; p < g.parts.size(); ++p) {
      nodes[p].label = g.labels[p];
      nodes[p].faces = g.parts[p];
      std::vector<int> vs;
      for (int f : g.parts[p])
        for (int k = 0; k < 3; ++k) vs.push_back(g.mesh.F(f, k));
      Eigen::MatrixXd pts(static_cast<Eigen::Index>(vs.size()), 3);
      for (size_t i = 0; i < vs.size(); ++i)
        pts.row(static_cast<Eigen::Index>(i)) = g.mesh.V.row(vs[i]);
      nodes[p].obb = obb_from_points(pts);
    }
    GraphOptions go;
    std::vector<int> group(nodes.size());
    for (size_t i = 0; i < group.size(); ++i) group[i] = static_cast<int>(i);
    std::function<int(int)> root = [&](int x) {
      return group[static_cast<size_t>(x)] == x ? x : root(group[static_cast<size_t>(x)]);
    };
    for (const SymmetryEdge& e : find_symmetry(g.mesh, nodes, g.diagonal, go))
      group[static_cast<size_t>(root(e.a))] = root(e.b);
    for (const json& e : s["symmetry"])
      EXPECT_EQ(root(e[0].get<int>()), root(e[1].get<int>())) << e.dump();
    // sources: the GLB's provenance names at least two collection shapes.
    std::set<std::string> sources;
    const json gltf = glb_json(slurp(file));
    for (const json& node : gltf["nodes"])
      if (node.contains("extras") && node["extras"].contains("partsynth_provenance"))
        for (const json& run : node["extras"]["partsynth_provenance"])
          sources.insert(run[0].get<std::string>());
    EXPECT_GE(static_cast<int>(sources.size()), t.min_sources);
    EXPECT_EQ(sources, s["sources"].get<std::set<std::string>>());
    // novelty: no collection shape closer than the bound.
    const Eigen::MatrixXd mine = surface_samples(g.mesh, o.samples);
    double nearest = INFINITY;
    for (size_t c = 0; c < collection_samples.size(); ++c)
      nearest = std::min(
          nearest, brute_chamfer(mine, g.diagonal, collection_samples[c], collection_diag[c]));
    EXPECT_GE(nearest, t.novelty);
    EXPECT_NEAR(nearest, checks["novelty"]["value"].get<double>(), 1e-4);
    // diversity: no kept shape closer than the bound.
    for (size_t k = 0; k < kept_samples.size(); ++k)
      EXPECT_GE(brute_chamfer(mine, g.diagonal, kept_samples[k], kept_diag[k]), t.diversity);
    kept_samples.push_back(mine);
    kept_diag.push_back(g.diagonal);
  }
}

TEST(RemixGlb, SameSeedSameShapesWhateverTheBatch) {
  const auto ctx = remix_ctx();
  RemixOptions a = small_remix(3, 11), b = a, c = small_remix(3, 12);
  b.batch = 1;
  const RemixResult ra = run_remix(ctx, a), rb = run_remix(ctx, b), rc = run_remix(ctx, c);
  ASSERT_EQ(ra.kept.size(), 3u);
  ASSERT_EQ(rb.kept.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(ra.kept[i].candidate.steps, rb.kept[i].candidate.steps);
    EXPECT_EQ(ra.kept[i].candidate.shape->mesh().V, rb.kept[i].candidate.shape->mesh().V);
  }
  EXPECT_EQ(ra.stats.candidates, rb.stats.candidates);
  EXPECT_NE(ra.kept[0].candidate.steps, rc.kept[0].candidate.steps);
}

#define REQUIRE_REMIX_BINARY()                                                   \
  do {                                                                           \
    if (!fs::exists(testing::cli_binary()))                                      \
      GTEST_SKIP() << "partsynth binary not built at " << testing::cli_binary(); \
  } while (0)

TEST(RemixCli, ScriptsReplayToTheSameGlbAndTheSheetOpensFromDisk) {
  REQUIRE_REMIX_BINARY();
  const auto dir = testing::scratch_dir();
  const auto out = dir / "remix";
  const auto r = testing::run_cli(
      "-q remix " + testing::q(remix_db()) + " --count 2 --seed 3 --html -o " + testing::q(out),
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("kept 2 of"), std::string::npos) << r.out;
  const json doc = json::parse(slurp(out / "remix.json"));
  ASSERT_EQ(doc["shapes"].size(), 2u);
  const std::string html = slurp(out / "index.html");
  for (const json& s : doc["shapes"]) {
    const std::string name = s["name"];
    EXPECT_NE(html.find("thumbs/" + name + ".png"), std::string::npos);
    EXPECT_EQ(slurp(out / "thumbs" / (name + ".png")).substr(1, 3), "PNG");
    std::ofstream(dir / (name + ".json")) << s["script"].dump(1);
    const auto replay = testing::run_cli("synth " + testing::q(remix_db()) + " --script " +
                                             testing::q(dir / (name + ".json")) + " -o " +
                                             testing::q(dir / (name + "-replay.glb")),
                                         dir);
    ASSERT_EQ(replay.exit_code, 0) << replay.err;
    EXPECT_EQ(slurp(dir / (name + "-replay.glb")), slurp(out / (name + ".glb"))) << name;
    if (std::system("node --version >/dev/null 2>&1") == 0 &&
        fs::exists(fs::path(PARTSYNTH_SOURCE_DIR) / "node_modules" / "gltf-validator")) {
      const std::string cmd = "cd " + testing::q(PARTSYNTH_SOURCE_DIR) +
                              " && node tools/validate-gltf.mjs " +
                              testing::q(out / (name + ".glb")) + " >/dev/null 2>&1";
      EXPECT_EQ(std::system(cmd.c_str()), 0) << "the Khronos validator rejects " << name;
    }
  }
}

TEST(RemixCli, BadInputIsAUsageErrorAndWritesNothing) {
  REQUIRE_REMIX_BINARY();
  const auto dir = testing::scratch_dir();
  const std::string db = testing::q(remix_db());
  const auto bad_label =
      testing::run_cli("remix " + db + " --relations legs:nope -o " + testing::q(dir / "a"), dir);
  EXPECT_EQ(bad_label.exit_code, 2);
  EXPECT_NE(bad_label.err.find("nope"), std::string::npos) << bad_label.err;
  const auto bad_pair =
      testing::run_cli("remix " + db + " --relations legs -o " + testing::q(dir / "a"), dir);
  EXPECT_EQ(bad_pair.exit_code, 2);
  EXPECT_NE(bad_pair.err.find("MOVING:STAYING"), std::string::npos) << bad_pair.err;
  const auto bad_standing =
      testing::run_cli("remix " + db + " --standing maybe -o " + testing::q(dir / "a"), dir);
  EXPECT_EQ(bad_standing.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "a"));
  fs::create_directories(dir / "taken");
  const auto exists =
      testing::run_cli("remix " + db + " --count 1 -o " + testing::q(dir / "taken"), dir);
  EXPECT_EQ(exists.exit_code, 2);
  EXPECT_NE(exists.err.find("exists"), std::string::npos) << exists.err;
  EXPECT_TRUE(fs::is_empty(dir / "taken"));
}

}  // namespace remix_glb_test
}  // namespace partsynth
