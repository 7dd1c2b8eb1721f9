// The collection endpoints of docs/API.md: /api/collection, shape meshes, upload, delete, label
// painting and new labels.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "partsynth/explore/collection_context.h"
#include "partsynth/io/mesh_file.h"
#include "partsynth/store/database.h"
#include "server_fixture.h"

namespace partsynth::server_test {
namespace {

TEST(CollectionApi, DescribesShapesLabelsAndRelations) {
  TestServer srv(testing::sample_db(true));
  const auto r = srv.client().Get("/api/collection",
                                  httplib::Headers{{"Accept-Encoding", "gzip, deflate, br"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/json; charset=utf-8");
  EXPECT_FALSE(r->has_header("Content-Encoding"));
  const json j = body_json(r);
  EXPECT_EQ(j["name"], "analyzed.psdb");
  EXPECT_EQ(j["family"], "chairs");
  EXPECT_EQ(j["analyzed"], true);
  EXPECT_EQ(j["analysis_stale"], false);

  const Database db = Database::open(testing::sample_db(true));
  const auto rows = db.list_shapes();
  ASSERT_EQ(j["shapes"].size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(j["shapes"][i]["index"], i);
    EXPECT_EQ(j["shapes"][i]["name"], rows[i].name);
    EXPECT_EQ(j["shapes"][i]["faces"], rows[i].num_faces);
  }
  const Shape s3 = db.load_shape(rows[3].name);
  std::set<int> present(s3.labels.data(), s3.labels.data() + s3.labels.size());
  present.erase(-1);
  EXPECT_EQ(j["shapes"][3]["labels"].get<std::set<int>>(), present);

  const LabelSet labels = db.labels();
  ASSERT_EQ(j["labels"].size(), static_cast<size_t>(labels.size()));
  std::set<std::string> colors;
  for (int l = 0; l < labels.size(); ++l) {
    EXPECT_EQ(j["labels"][l]["name"], labels.names[static_cast<size_t>(l)]);
    const std::string c = j["labels"][l]["color"];
    EXPECT_TRUE(std::regex_match(c, std::regex("#[0-9a-f]{6}"))) << c;
    colors.insert(c);
  }
  EXPECT_EQ(colors.size(), static_cast<size_t>(labels.size())) << "label colors are distinct";

  // Relations: as the engine loads them; the density strips have 32 bins, max 1, and the bins
  // holding the extreme scores are not empty.
  const CollectionContext ctx = load_collection_context(db);
  ASSERT_EQ(j["relations"].size(), ctx.analysis.relations.size());
  ASSERT_FALSE(ctx.analysis.relations.empty());
  int explorable = 0;
  for (size_t ri = 0; ri < ctx.analysis.relations.size(); ++ri) {
    const Relation& rel = ctx.analysis.relations[ri];
    const json& jr = j["relations"][ri];
    EXPECT_EQ(jr["name"], ctx.relation_name(static_cast<int>(ri)));
    EXPECT_EQ(jr["labels"], json({rel.label_a, rel.label_b}));
    EXPECT_EQ(jr["edges"], rel.edges.size());
    ASSERT_EQ(jr["parameters"], rel.num_params);
    ASSERT_EQ(jr["density"].size(), static_cast<size_t>(rel.num_params));
    explorable += rel.num_params > 0;
    for (int p = 0; p < rel.num_params; ++p) {
      EXPECT_DOUBLE_EQ(jr["score_range"][p][0].get<double>(), rel.score_min[p]);
      EXPECT_DOUBLE_EQ(jr["score_range"][p][1].get<double>(), rel.score_max[p]);
      const auto d = jr["density"][p].get<std::vector<double>>();
      ASSERT_EQ(d.size(), 32u);
      EXPECT_DOUBLE_EQ(*std::max_element(d.begin(), d.end()), 1.0);
      EXPECT_GT(d.front(), 0.0) << jr["name"];
      EXPECT_GT(d.back(), 0.0) << jr["name"];
    }
  }
  EXPECT_GT(explorable, 0);
}

TEST(CollectionApi, ShapesArePagedWithTheirTotal) {
  TestServer srv(testing::sample_db(true));
  const json all = body_json(srv.client().Get("/api/collection"));
  ASSERT_EQ(all["shapes"].size(), 30u);
  EXPECT_EQ(all["shape_count"], 30);
  // Pages of 7 cover the collection answer's entries exactly, in order, the last one short.
  json joined = json::array();
  for (int offset = 0; offset < 30; offset += 7) {
    const json page =
        body_json(srv.client().Get("/api/shapes?offset=" + std::to_string(offset) + "&limit=7"));
    EXPECT_EQ(page["total"], 30);
    EXPECT_EQ(page["offset"], offset);
    EXPECT_EQ(page["limit"], 7);
    EXPECT_EQ(page["shapes"].size(), static_cast<size_t>(std::min(7, 30 - offset)));
    for (const json& s : page["shapes"]) joined.push_back(s);
  }
  EXPECT_EQ(joined, all["shapes"]);
  // Defaults (offset 0, limit 100) and a page past the end.
  const json first = body_json(srv.client().Get("/api/shapes"));
  EXPECT_EQ(first["limit"], 100);
  EXPECT_EQ(first["shapes"], all["shapes"]);
  const json past = body_json(srv.client().Get("/api/shapes?offset=40&limit=5"));
  EXPECT_EQ(past["total"], 30);
  EXPECT_TRUE(past["shapes"].empty());
  // The collection answer without its shapes (the viewer pages them): everything else the same.
  const json small = body_json(srv.client().Get("/api/collection?shapes=none"));
  EXPECT_FALSE(small.contains("shapes"));
  json rest = all;
  rest.erase("shapes");
  EXPECT_EQ(small, rest);
  EXPECT_EQ(small["shape_count"], 30);
  EXPECT_EQ(body_json(srv.client().Get("/api/collection?shapes=all")), all);
  const auto bad = srv.client().Get("/api/collection?shapes=some");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_NE(bad->body.find("shapes"), std::string::npos) << bad->body;
  // Bad parameters: 400 naming the parameter.
  for (const std::string q : {"limit=0", "limit=1001", "limit=ten", "offset=-1", "offset=1e3"}) {
    const auto r = srv.client().Get("/api/shapes?" + q);
    ASSERT_TRUE(r) << q;
    EXPECT_EQ(r->status, 400) << q;
    EXPECT_NE(r->body.find(q.substr(0, q.find('='))), std::string::npos) << r->body;
  }
}

TEST(CollectionApi, UnanalyzedDatabaseIsServed) {
  TestServer srv(testing::sample_db(false));
  const json j = body_json(srv.client().Get("/api/collection"));
  EXPECT_EQ(j["analyzed"], false);
  EXPECT_EQ(j["shapes"].size(), 30u);
  EXPECT_TRUE(j["relations"].empty());
  // No parts without an analysis.
  const auto m = srv.client().Get("/api/shapes/0/mesh");
  ASSERT_TRUE(m);
  const auto mesh = testing::decode_psm1(m->body);
  EXPECT_TRUE(std::all_of(mesh.parts.begin(), mesh.parts.end(), [](int p) { return p == -1; }));
  // Sessions need the analysis.
  const auto s = srv.client().Post("/api/sessions");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->status, 409);
}

TEST(CollectionApi, ShapeMeshMatchesTheDatabase) {
  TestServer srv(testing::sample_db(true));
  const Database db = Database::open(testing::sample_db(true));
  const CollectionContext ctx = load_collection_context(db);
  for (int index : {0, 7}) {
    const auto r = srv.client().Get(("/api/shapes/" + std::to_string(index) + "/mesh").c_str());
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200);
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/octet-stream");
    const testing::Psm1 m = testing::decode_psm1(r->body);
    const Shape s = db.load_shape(db.list_shapes()[static_cast<size_t>(index)].name);
    ASSERT_EQ(m.nv, static_cast<uint32_t>(s.mesh.num_vertices()));
    ASSERT_EQ(m.nf, static_cast<uint32_t>(s.num_faces()));
    for (int f = 0; f < s.num_faces(); ++f) {
      EXPECT_EQ(m.labels[static_cast<size_t>(f)], s.labels[f]);
      EXPECT_EQ(m.parts[static_cast<size_t>(f)], ctx.part_of_face[static_cast<size_t>(index)][f]);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(m.triangles[3 * static_cast<size_t>(f) + static_cast<size_t>(c)],
                  static_cast<uint32_t>(s.mesh.F(f, c)));
      }
    }
    for (int v = 0; v < s.mesh.num_vertices(); v += 17) {
      EXPECT_FLOAT_EQ(m.positions[3 * static_cast<size_t>(v) + 1],
                      static_cast<float>(s.mesh.V(v, 1)));
    }
    EXPECT_GT(*std::max_element(m.parts.begin(), m.parts.end()), 0) << "several parts";
  }
  const auto missing = srv.client().Get("/api/shapes/30/mesh");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_EQ(body_json(missing)["status"], 404);
}

/// The bytes of a mesh file of the sample folder and its format.
std::pair<std::string, std::string> sample_mesh_file() {
  for (const auto& e : std::filesystem::recursive_directory_iterator(testing::sample_folder()))
    if (e.is_regular_file() && is_mesh_file(e.path())) {
      std::ifstream in(e.path(), std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      return {ss.str(), lower_extension(e.path()).substr(1)};
    }
  ADD_FAILURE() << "no mesh file in the sample folder";
  return {};
}

TEST(CollectionApi, UploadAndDeleteShapes) {
  const auto file = testing::db_copy(true);
  TestServer srv(file);
  auto& c = srv.client();
  const auto [bytes, format] = sample_mesh_file();
  const auto up = c.Post(("/api/shapes?name=uploaded&format=" + format).c_str(), bytes,
                         "application/octet-stream");
  ASSERT_TRUE(up);
  ASSERT_EQ(up->status, 201) << up->body;
  const json added = body_json(up);
  EXPECT_EQ(added["name"], "uploaded");
  EXPECT_EQ(added["index"], 30);
  {
    const Database db = Database::open(file);
    ASSERT_EQ(db.list_shapes().size(), 31u);
    const Shape s = db.load_shape("uploaded");
    EXPECT_EQ(added["faces"], s.num_faces());
    EXPECT_GT(s.num_faces(), 0);
  }
  const json col = body_json(c.Get("/api/collection"));
  EXPECT_EQ(col["shapes"].size(), 31u);
  EXPECT_EQ(col["shapes"][30]["name"], "uploaded");
  EXPECT_EQ(col["analysis_stale"], true);
  const auto mesh = c.Get("/api/shapes/30/mesh");
  ASSERT_TRUE(mesh);
  EXPECT_EQ(testing::decode_psm1(mesh->body).nf, added["faces"].get<uint32_t>());

  // The same name again, a bad file, a bad format: refused, nothing written.
  const auto again = c.Post(("/api/shapes?name=uploaded&format=" + format).c_str(), bytes,
                            "application/octet-stream");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 409);
  const auto bad = c.Post("/api/shapes?name=broken&format=off", "OFF\n3 1 0\n0 0 0\n",
                          "application/octet-stream");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400) << bad->body;
  EXPECT_NE(body_json(bad)["error"].get<std::string>().find("broken.off"), std::string::npos);
  const auto fmt = c.Post("/api/shapes?name=x&format=exe", bytes, "application/octet-stream");
  ASSERT_TRUE(fmt);
  EXPECT_EQ(fmt->status, 400);
  const auto slash =
      c.Post(("/api/shapes?name=../x&format=" + format).c_str(), bytes, "application/octet-stream");
  ASSERT_TRUE(slash);
  EXPECT_EQ(slash->status, 400);
  EXPECT_EQ(Database::open(file).list_shapes().size(), 31u);

  const auto del = c.Delete("/api/shapes/30");
  ASSERT_TRUE(del);
  EXPECT_EQ(del->status, 200) << del->body;
  EXPECT_EQ(body_json(del)["deleted"], "uploaded");
  EXPECT_FALSE(Database::open(file).find_shape("uploaded"));
  EXPECT_EQ(body_json(c.Get("/api/collection"))["shapes"].size(), 30u);
  // The encoded meshes the server keeps are of the collection before the removal: dropped.
  const auto after = c.Get("/api/shapes/30/mesh");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 404);
  const auto gone = c.Delete("/api/shapes/30");
  ASSERT_TRUE(gone);
  EXPECT_EQ(gone->status, 404);
}

TEST(CollectionApi, PaintedLabelsAreValidatedAndSaved) {
  const auto file = testing::db_copy(true);
  TestServer srv(file);
  auto& c = srv.client();
  const Database db = Database::open(file);
  const std::string name = db.list_shapes()[2].name;
  const Shape before = db.load_shape(name);
  const int nf = before.num_faces();
  const int num_labels = db.labels().size();
  // Read once before the painting (the server keeps the encoded mesh).
  EXPECT_EQ(testing::decode_psm1(c.Get("/api/shapes/2/mesh")->body).labels,
            std::vector<int32_t>(before.labels.data(), before.labels.data() + nf));

  // Wrong count, out-of-range label, wrong type: 400 and the database is unchanged.
  std::vector<int> labels(static_cast<size_t>(nf), 0);
  for (const json& body : {json{{"labels", std::vector<int>(static_cast<size_t>(nf - 1), 0)}},
                           json{{"labels",
                                 [&] {
                                   auto l = labels;
                                   l.back() = num_labels;
                                   return l;
                                 }()}},
                           json{{"labels", json::array({"seat"})}}, json{{"colors", labels}}}) {
    const auto r = c.Put("/api/shapes/2/labels", body.dump(), "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << r->body;
    EXPECT_EQ(Database::open(file).load_shape(name).labels, before.labels);
  }
  // A valid painting: face 0 becomes unlabeled, the rest label 1.
  for (int f = 0; f < nf; ++f) labels[static_cast<size_t>(f)] = f == 0 ? -1 : 1;
  const auto ok =
      c.Put("/api/shapes/2/labels", json{{"labels", labels}}.dump(), "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200) << ok->body;
  EXPECT_EQ(body_json(ok)["changed"], true);
  const Shape after = Database::open(file).load_shape(name);
  EXPECT_EQ(std::vector<int>(after.labels.data(), after.labels.data() + nf), labels);
  const auto mesh = testing::decode_psm1(c.Get("/api/shapes/2/mesh")->body);
  EXPECT_EQ(mesh.labels, std::vector<int32_t>(labels.begin(), labels.end()))
      << "the mesh kept from before the painting was served";
  EXPECT_EQ(body_json(c.Get("/api/collection"))["analysis_stale"], true);

  // New labels.
  const auto add = testing::post_json(c, "/api/labels", {{"name", "headrest"}});
  ASSERT_TRUE(add);
  EXPECT_EQ(add->status, 201) << add->body;
  EXPECT_EQ(body_json(add)["index"], num_labels);
  EXPECT_EQ(Database::open(file).labels().names.back(), "headrest");
  EXPECT_EQ(body_json(c.Get("/api/collection"))["labels"].size(),
            static_cast<size_t>(num_labels + 1));
  const auto dup = testing::post_json(c, "/api/labels", {{"name", "headrest"}});
  ASSERT_TRUE(dup);
  EXPECT_EQ(dup->status, 409);
  const auto empty = testing::post_json(c, "/api/labels", {{"name", ""}});
  ASSERT_TRUE(empty);
  EXPECT_EQ(empty->status, 400);
  EXPECT_EQ(Database::open(file).labels().size(), num_labels + 1);
}

}  // namespace
}  // namespace partsynth::server_test
