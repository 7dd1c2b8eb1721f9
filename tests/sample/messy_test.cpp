// The messy sample collections (`sample --messy`): labels kept, every defect present,
// deterministic per seed, and the output imports.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include <Eigen/Geometry>

#include "partsynth/core/error.h"
#include "partsynth/io/collection_reader.h"
#include "partsynth/io/seg_file.h"
#include "partsynth/io/write_obj.h"
#include "partsynth/sample/generate.h"
#include "partsynth/sample/make_messy.h"
#include "run_cli.h"
#include "test_data.h"

namespace partsynth::sample {
namespace {

using Area = std::map<int, double>;

Area messy_label_areas(const Shape& s) {
  Area a;
  for (int f = 0; f < s.num_faces(); ++f) {
    const Eigen::Vector3d p = s.mesh.V.row(s.mesh.F(f, 0)), q = s.mesh.V.row(s.mesh.F(f, 1)),
                          r = s.mesh.V.row(s.mesh.F(f, 2));
    a[s.labels[f]] += 0.5 * (q - p).cross(r - p).norm();
  }
  return a;
}

/// Vertices whose position equals another vertex's exactly.
int messy_coincident_vertices(const Mesh& m) {
  std::vector<std::array<double, 3>> p;
  for (int v = 0; v < m.num_vertices(); ++v) p.push_back({m.V(v, 0), m.V(v, 1), m.V(v, 2)});
  std::sort(p.begin(), p.end());
  int n = 0;
  for (size_t i = 1; i < p.size(); ++i) n += p[i] == p[i - 1];
  return n;
}

/// Undirected edges with three or more faces, and edges two faces traverse the same way.
struct EdgeStats {
  int non_manifold = 0, same_direction = 0, double_sided = 0;
};
EdgeStats messy_edge_stats(const Mesh& m) {
  std::map<std::pair<int, int>, std::vector<int>> directed;  // (a, b) -> faces running a -> b
  std::map<std::pair<int, int>, int> undirected;
  std::set<std::array<int, 3>> sorted_faces;
  EdgeStats s;
  for (int f = 0; f < m.num_faces(); ++f) {
    std::array<int, 3> t{m.F(f, 0), m.F(f, 1), m.F(f, 2)};
    std::sort(t.begin(), t.end());
    if (!sorted_faces.insert(t).second) ++s.double_sided;
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      directed[{a, b}].push_back(f);
      ++undirected[{std::min(a, b), std::max(a, b)}];
    }
  }
  for (const auto& [e, n] : undirected) s.non_manifold += n >= 3;
  for (const auto& [e, fs] : directed) s.same_direction += fs.size() >= 2;
  return s;
}

double messy_max_aspect(const Mesh& m) {
  double worst = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d p = m.V.row(m.F(f, 0)), q = m.V.row(m.F(f, 1)), r = m.V.row(m.F(f, 2));
    const double area = 0.5 * (q - p).cross(r - p).norm();
    const double longest = std::max({(q - p).norm(), (r - q).norm(), (p - r).norm()});
    if (area > 0) worst = std::max(worst, longest * longest / area);
  }
  return worst;
}

Collection messy_collection(Family f, int count, int level, const std::string& defects = "all",
                            uint64_t seed = 1) {
  SampleOptions o;
  o.count = count;
  o.seed = seed;
  o.messy.level = level;
  o.messy.defects = parse_defects(defects);
  return generate_collection(f, o);
}

Collection clean_collection(Family f, int count) {
  SampleOptions o;
  o.count = count;
  return generate_collection(f, o);
}

TEST(MessySample, DefectNamesParse) {
  EXPECT_EQ(parse_defects("all").size(), all_defects().size());
  EXPECT_EQ(parse_defects("split,flip"), (std::vector<Defect>{Defect::split, Defect::flip}));
  for (Defect d : all_defects()) {
    EXPECT_EQ(parse_defects(defect_name(d)), std::vector<Defect>{d});
    EXPECT_FALSE(defect_description(d).empty());
  }
  EXPECT_THROW(parse_defects("split,bogus"), UsageError);
  EXPECT_THROW(messy_intensity(4), UsageError);
  SampleOptions o;
  o.count = 1;
  o.messy.level = -1;
  EXPECT_THROW(generate_collection(Family::chairs, o), UsageError);
}

TEST(MessySample, LevelZeroIsTheCleanCollection) {
  const Collection clean = clean_collection(Family::vases, 3);
  const Collection zero = messy_collection(Family::vases, 3, 0);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(zero.shapes[i].mesh.V, clean.shapes[i].mesh.V);
    EXPECT_EQ(zero.shapes[i].mesh.F, clean.shapes[i].mesh.F);
  }
}

TEST(MessySample, AreaPreservingDefectsKeepEveryLabelsArea) {
  for (Family fam : all_families()) {
    const Collection clean = clean_collection(fam, 5);
    SampleOptions o;
    o.count = 5;
    o.messy.level = 3;
    o.messy.defects = parse_defects("split,seams,flip,slivers,dense,transform");
    for (int i = 0; i < 5; ++i) {
      MessyReport rep;
      const Shape& c = clean.shapes[static_cast<size_t>(i)];
      const Shape m = make_messy(c, o.messy, mix64(static_cast<uint64_t>(i) + 7), &rep);
      ASSERT_EQ(m.labels.size(), m.num_faces());
      EXPECT_GE(m.labels.minCoeff(), 0) << m.name;
      const Area before = messy_label_areas(c), after = messy_label_areas(m);
      ASSERT_EQ(before.size(), after.size()) << m.name;
      const double s2 = rep.scale * rep.scale;
      for (const auto& [label, area] : before)
        EXPECT_NEAR(after.at(label) / s2, area, 1e-9 * area) << m.name << " label " << label;
      EXPECT_GT(m.num_faces(), c.num_faces());
    }
  }
}

TEST(MessySample, EveryFaceLabeledAndLabelAreasWithinTheExpectedChange) {
  for (Family fam : all_families()) {
    const int n = 8;
    const Collection clean = clean_collection(fam, n);
    const Collection messy = messy_collection(fam, n, 2);
    ASSERT_EQ(messy.labels.names, clean.labels.names);
    for (int i = 0; i < n; ++i) {
      const Shape& c = clean.shapes[static_cast<size_t>(i)];
      const Shape& m = messy.shapes[static_cast<size_t>(i)];
      ASSERT_EQ(m.labels.size(), m.num_faces());
      EXPECT_GE(m.labels.minCoeff(), 0) << m.name;
      EXPECT_LT(m.labels.maxCoeff(), clean.labels.size()) << m.name;
      const Area before = messy_label_areas(c), after = messy_label_areas(m);
      double tb = 0, ta = 0;
      for (const auto& [l, a] : before) tb += a;
      for (const auto& [l, a] : after) ta += a;
      // Every label survives; its share of the area moves by less than a part's worth (a
      // missing or extra leg, bolts, inner and double-sided faces).
      EXPECT_EQ(before.size(), after.size()) << m.name;
      for (const auto& [l, a] : before) {
        ASSERT_TRUE(after.count(l)) << m.name << " lost label " << l;
        EXPECT_NEAR(after.at(l) / ta, a / tb, 0.15) << m.name << " label " << l;
      }
    }
  }
}

TEST(MessySample, EachDefectIsPresent) {
  const int n = 10;
  const Collection clean = clean_collection(Family::chairs, n);
  auto only = [&](const std::string& d) { return messy_collection(Family::chairs, n, 2, d); };
  int clean_components = 0, clean_faces = 0, clean_coincident = 0;
  EdgeStats clean_edges;
  double clean_aspect = 0;
  for (const Shape& s : clean.shapes) {
    clean_components += s.num_components();
    clean_faces += s.num_faces();
    clean_coincident += messy_coincident_vertices(s.mesh);
    const EdgeStats e = messy_edge_stats(s.mesh);
    clean_edges.non_manifold += e.non_manifold;
    clean_edges.same_direction += e.same_direction;
    clean_edges.double_sided += e.double_sided;
    clean_aspect = std::max(clean_aspect, messy_max_aspect(s.mesh));
  }
  ASSERT_EQ(clean_edges.non_manifold + clean_edges.same_direction + clean_edges.double_sided, 0);
  auto total = [&](const Collection& c, auto f) {
    long t = 0;
    for (const Shape& s : c.shapes) t += f(s);
    return t;
  };
  auto components = [](const Shape& s) { return s.num_components(); };
  auto faces = [](const Shape& s) { return s.num_faces(); };
  EXPECT_GT(total(only("split"), components), clean_components + n);
  EXPECT_GT(total(only("small-parts"), components), clean_components + 3 * n);
  EXPECT_GT(total(only("seams"), [](const Shape& s) { return messy_coincident_vertices(s.mesh); }),
            clean_coincident + 100);
  EXPECT_GT(
      total(only("flip"), [](const Shape& s) { return messy_edge_stats(s.mesh).same_direction; }),
      n);
  EXPECT_GT(total(only("non-manifold"),
                  [](const Shape& s) { return messy_edge_stats(s.mesh).non_manifold; }),
            3 * n);
  EXPECT_GT(total(only("double-sided"),
                  [](const Shape& s) { return messy_edge_stats(s.mesh).double_sided; }),
            n);
  EXPECT_GT(total(only("internal"), faces), clean_faces);
  EXPECT_GT(total(only("dense"), faces), clean_faces + 2 * 15 * 3 * n);
  double aspect = 0;
  for (const Shape& s : only("slivers").shapes) aspect = std::max(aspect, messy_max_aspect(s.mesh));
  EXPECT_GT(aspect, 4 * clean_aspect);
  // Transform: the extent changes by the reported scale, the floor stays at y = 0.
  SampleOptions o;
  o.count = 1;
  for (int i = 0; i < 4; ++i) {
    MessyOptions t;
    t.level = 2;
    t.defects = {Defect::transform};
    MessyReport rep;
    const Shape& c = clean.shapes[static_cast<size_t>(i)];
    const Shape m = make_messy(c, t, 1000 + static_cast<uint64_t>(i), &rep);
    EXPECT_NE(rep.scale, 1.0);
    EXPECT_NEAR(m.mesh.V.col(1).maxCoeff(), rep.scale * c.mesh.V.col(1).maxCoeff(), 1e-9);
    EXPECT_NEAR(m.mesh.V.col(1).minCoeff(), 0.0, 1e-12);
    EXPECT_LE(std::abs(rep.rotation), 0.26);
  }
  // Extra and missing parts, over enough shapes to see both.
  const Collection many_clean = clean_collection(Family::chairs, 40);
  const Collection extra = messy_collection(Family::chairs, 40, 3, "extra-parts");
  const Collection missing = messy_collection(Family::chairs, 40, 3, "missing-parts");
  EXPECT_GT(total(extra, components), total(many_clean, components));
  EXPECT_LT(total(missing, components), total(many_clean, components));
}

TEST(MessySample, TypicalLevelLooksLikeARepositoryModel) {
  const Collection messy = messy_collection(Family::chairs, 20, 2);
  double components = 0;
  for (const Shape& s : messy.shapes) components += s.num_components();
  components /= 20;
  EXPECT_GE(components, 10) << "components per shape";
  EXPECT_LE(components, 30) << "components per shape";
}

TEST(MessySample, DeterministicPerSeed) {
  for (Family fam : all_families()) {
    const Collection a = messy_collection(fam, 4, 2), b = messy_collection(fam, 4, 2);
    const Collection other = messy_collection(fam, 4, 2, "all", 2);
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(a.shapes[i].mesh.V, b.shapes[i].mesh.V);
      EXPECT_EQ(a.shapes[i].mesh.F, b.shapes[i].mesh.F);
      EXPECT_EQ(a.shapes[i].labels, b.shapes[i].labels);
      EXPECT_EQ(a.shapes[i].components, b.shapes[i].components);
      EXPECT_EQ(a.shapes[i].component_names, b.shapes[i].component_names);
      EXPECT_FALSE(a.shapes[i].mesh.V.rows() == other.shapes[i].mesh.V.rows() &&
                   a.shapes[i].mesh.V == other.shapes[i].mesh.V);
      // Shape i alone is shape i of the collection.
      const Shape alone =
          generate_messy_shape(fam, 1, static_cast<int>(i), 24, a.labels, MessyOptions{2, {}});
      EXPECT_EQ(alone.mesh.V, a.shapes[i].mesh.V);
    }
  }
}

TEST(MessySample, WrittenFolderReadsBackWithItsLabels) {
  const auto dir = partsynth::testing::scratch_dir() / "messy_sample_folder";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "shapes");
  std::filesystem::create_directories(dir / "gt");
  const Collection c = messy_collection(Family::airplanes, 3, 2);
  for (const Shape& s : c.shapes) {
    write_obj(dir / "shapes" / (s.name + ".obj"), s, c.labels);
    write_seg(dir / "gt" / (s.name + ".seg"), s.labels);
  }
  const Collection back = read_collection(dir);
  ASSERT_EQ(back.shapes.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.shapes[i].num_faces(), c.shapes[i].num_faces());
    EXPECT_EQ(back.shapes[i].mesh.num_vertices(),
              c.shapes[i].mesh.num_vertices());  // duplicates kept
    EXPECT_EQ(back.shapes[i].num_components(), c.shapes[i].num_components());
    // The .seg labels come back face by face (as raw numbers: one-to-one with the originals).
    std::map<int, int> to_original;
    for (int f = 0; f < c.shapes[i].num_faces(); ++f) {
      const auto [it, added] = to_original.emplace(back.shapes[i].labels[f], c.shapes[i].labels[f]);
      ASSERT_EQ(it->second, c.shapes[i].labels[f]) << "face " << f;
    }
  }
}

TEST(MessySample, CliWritesAMessyCollectionThatImports) {
  const auto dir = partsynth::testing::scratch_dir() / "messy_sample_cli";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  using partsynth::testing::q;
  using partsynth::testing::run_cli;
  auto r = run_cli("sample --family chairs --count 4 --messy --json -o " + q(dir / "c"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"level\": 2"), std::string::npos) << r.out;
  r = run_cli("import " + q(dir / "c") + " -o " + q(dir / "c.psdb") + " --quiet", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("info " + q(dir / "c.psdb") + " --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"shapes\": 4"), std::string::npos) << r.out;
  r = run_cli("sample --family chairs --count 2 --defects split,bogus -o " + q(dir / "d"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bogus"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "d"));
  r = run_cli("sample --family chairs --count 2 --messy-level 7 -o " + q(dir / "d"), dir);
  EXPECT_EQ(r.exit_code, 2);
  // Same seed, byte-identical files.
  r = run_cli("sample --family chairs --count 4 --messy --quiet -o " + q(dir / "c2"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"shapes/chairs_0000.obj", "gt/chairs_0003.seg", "manifest.json"}) {
    std::ifstream a(dir / "c" / f, std::ios::binary), b(dir / "c2" / f, std::ios::binary);
    const std::string sa((std::istreambuf_iterator<char>(a)), {}),
        sb((std::istreambuf_iterator<char>(b)), {});
    EXPECT_FALSE(sa.empty()) << f;
    EXPECT_EQ(sa, sb) << f;
  }
}

}  // namespace
}  // namespace partsynth::sample
