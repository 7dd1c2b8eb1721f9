// The co-analysis endpoints of docs/API.md (thesis §5.4 panels): the options, one feature of a
// shape for the color map, and coanalyze jobs — bad requests refused naming the field, the job's
// labels written to the database (the same labels `partsynth coanalyze` writes), and a failed or
// cancelled job leaving the labels as they were.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <set>
#include <thread>

#include "partsynth/coanalysis/coanalyze.h"
#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/store/database.h"
#include "server/coanalysis_request.h"
#include "server_fixture.h"

namespace partsynth::server_test {
namespace {

/// Every shape's labels, by name.
std::map<std::string, std::vector<int>> stored_labels(const std::filesystem::path& db_file) {
  const Database db = Database::open(db_file);
  std::map<std::string, std::vector<int>> out;
  for (const auto& row : db.list_shapes()) {
    const Shape s = db.load_shape(row.name);
    out[row.name] = std::vector<int>(s.labels.data(), s.labels.data() + s.labels.size());
  }
  return out;
}

/// Poll job `id` until it is no longer running (at most 5 minutes); returns its last status.
/// `running` (optional) collects every status seen while it ran.
json wait_for_job(httplib::Client& c, const std::string& id, std::vector<json>* running = nullptr) {
  json status;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (std::chrono::steady_clock::now() < deadline) {
    status = body_json(c.Get(("/api/jobs/" + id).c_str()));
    if (status["state"] != "running") break;
    if (running) running->push_back(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return status;
}

/// The error of a refused request: its status and message.
std::pair<int, std::string> refused(const httplib::Result& r) {
  if (!r) return {0, "no response"};
  const json j = body_json(r);
  return {r->status,
          j.is_object() && j.contains("error") ? j["error"].get<std::string>() : r->body};
}

TEST(CoanalysisApi, OptionsListFeaturesAlgorithmsAndDefaults) {
  TestServer srv(testing::sample_db(true));
  const auto r = srv.client().Get("/api/coanalysis/options");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json j = body_json(r);
  // The engine's defaults (CoanalysisOptions: coanalysis_feature_weights()), not a copy.
  const CoanalysisOptions defaults;
  std::vector<std::string> names;
  for (const json& f : j["features"]) {
    names.push_back(f["name"]);
    EXPECT_EQ(f["weight"], defaults.features.weight(f["name"])) << f;
    EXPECT_EQ(j["defaults"]["weights"][f["name"].get<std::string>()], f["weight"]);
    EXPECT_FALSE(f["title"].get<std::string>().empty());
    EXPECT_EQ(f["categorical"], f["name"] == "sc");
  }
  EXPECT_EQ(names, feature_names());
  std::set<std::string> seg, cl;
  for (const json& s : j["segmentation"]) {
    seg.insert(s["name"].get<std::string>());
    const bool counted = s["parameters"] == json::array({"segments"});
    EXPECT_EQ(counted,
              s["name"] == "auto" || s["name"] == "ncuts" || s["name"] == "ncuts-recursive")
        << s;
  }
  for (const json& s : j["clustering"]) {
    cl.insert(s["name"].get<std::string>());
    EXPECT_EQ(s["requires_features"], s["name"] != "passthrough") << s;
    EXPECT_EQ(s["parameters"].empty(), s["name"] == "passthrough") << s;
  }
  EXPECT_EQ(seg, (std::set<std::string>{"auto", "ncuts", "ncuts-recursive", "labels",
                                        "labels-split", "components"}));
  EXPECT_EQ(cl, (std::set<std::string>{"histogram", "structural", "passthrough"}));
  const json& d = j["defaults"];
  EXPECT_EQ(d["segment"], "auto");
  EXPECT_EQ(d["segments"], 8);
  EXPECT_EQ(d["cluster"], "histogram");
  EXPECT_EQ(d["clusters"], 3);
  EXPECT_EQ(d["refine"], true);
  EXPECT_EQ(d["weights"].size(), feature_names().size());
  EXPECT_EQ(srv.client().Post("/api/coanalysis/options", "{}", "application/json")->status, 405);
}

TEST(CoanalysisApi, ShapeFeatureIsOneValuePerFaceWithMinAndMax) {
  const auto file = testing::db_copy(false);
  TestServer srv(file);
  auto& c = srv.client();
  const json col = body_json(c.Get("/api/collection"));
  const int index = 3;
  const int faces = col["shapes"][index]["faces"];
  const auto r = c.Get(("/api/shapes/" + std::to_string(index) + "/features?feature=gc").c_str());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json j = body_json(r);
  EXPECT_EQ(j["index"], index);
  EXPECT_EQ(j["shape"], col["shapes"][index]["name"]);
  EXPECT_EQ(j["feature"], "gc");
  EXPECT_EQ(j["categories"], 0);
  ASSERT_EQ(j["faces"], faces);
  ASSERT_EQ(j["values"].size(), static_cast<size_t>(faces));
  std::vector<double> v = j["values"].get<std::vector<double>>();
  EXPECT_DOUBLE_EQ(j["min"].get<double>(), *std::min_element(v.begin(), v.end()));
  EXPECT_DOUBLE_EQ(j["max"].get<double>(), *std::max_element(v.begin(), v.end()));
  EXPECT_LT(j["min"].get<double>(), j["max"].get<double>());  // a chair is not flat everywhere

  // The engine's values for this mesh (Gaussian curvature needs no collection-wide step).
  const Database db = Database::open(file);
  const Shape shape = db.load_shape(j["shape"].get<std::string>());
  FeatureOptions o;
  o.weights = {{"agd", 0}, {"cf", 0}, {"sdf", 0}, {"sc", 0}, {"normal", 0}, {"base", 0}};
  const FaceFeatures direct = compute_shape_features(shape.mesh, o);
  ASSERT_EQ(direct.num_faces(), faces);
  for (int f = 0; f < faces; ++f)
    ASSERT_NEAR(v[static_cast<size_t>(f)], direct.values(f, 0),
                1e-5 * (1 + std::abs(direct.values(f, 0))))
        << "face " << f;

  // Binary Float32: the same values, min and max in headers.
  const auto b =
      c.Get(("/api/shapes/" + std::to_string(index) + "/features?feature=gc&format=f32").c_str());
  ASSERT_TRUE(b);
  ASSERT_EQ(b->status, 200);
  EXPECT_EQ(b->get_header_value("Content-Type"), "application/octet-stream");
  ASSERT_EQ(b->body.size(), 4u * static_cast<size_t>(faces));
  std::vector<float> fv(static_cast<size_t>(faces));
  std::memcpy(fv.data(), b->body.data(), b->body.size());
  for (int f = 0; f < faces; ++f)
    ASSERT_EQ(fv[static_cast<size_t>(f)], static_cast<float>(v[static_cast<size_t>(f)]));
  EXPECT_EQ(std::stod(b->get_header_value("X-Feature-Min")), j["min"].get<double>());
  EXPECT_EQ(std::stod(b->get_header_value("X-Feature-Max")), j["max"].get<double>());

  // The quantized Shape Context is categorical: cluster indices 0..k-1.
  const json sc =
      body_json(c.Get(("/api/shapes/" + std::to_string(index) + "/features?feature=sc").c_str()));
  ASSERT_GT(sc["categories"].get<int>(), 1) << sc.dump().substr(0, 200);
  for (const json& x : sc["values"]) {
    const double k = x.get<double>();
    ASSERT_EQ(k, std::floor(k));
    ASSERT_GE(k, 0);
    ASSERT_LT(k, sc["categories"].get<int>());
  }
}

TEST(CoanalysisApi, ShapeFeatureRefusesBadRequests) {
  TestServer srv(testing::sample_db(true));
  auto& c = srv.client();
  auto [status, error] = refused(c.Get("/api/shapes/0/features"));
  EXPECT_EQ(status, 400);
  EXPECT_NE(error.find("'feature'"), std::string::npos) << error;
  std::tie(status, error) = refused(c.Get("/api/shapes/0/features?feature=colour"));
  EXPECT_EQ(status, 400);
  EXPECT_NE(error.find("colour"), std::string::npos) << error;
  std::tie(status, error) = refused(c.Get("/api/shapes/0/features?feature=gc&format=xml"));
  EXPECT_EQ(status, 400);
  EXPECT_NE(error.find("'format'"), std::string::npos) << error;
  std::tie(status, error) = refused(c.Get("/api/shapes/999/features?feature=gc"));
  EXPECT_EQ(status, 404);
  EXPECT_NE(error.find("999"), std::string::npos) << error;
}

TEST(CoanalysisApi, CoanalyzeJobRefusesBadFieldsNamingThem) {
  const auto file = testing::db_copy(true);
  const auto before = stored_labels(file);
  TestServer srv(file);
  auto& c = srv.client();
  const std::vector<std::pair<json, std::string>> bad = {
      {{{"segment", "nope"}}, "'segment'"},
      {{{"segment", 3}}, "'segment'"},
      {{{"segments", 0}}, "'segments'"},
      {{{"segments", "8"}}, "'segments'"},
      {{{"segments", 2.5}}, "'segments'"},
      {{{"cluster", "kmeans"}}, "'cluster'"},
      {{{"clusters", -1}}, "'clusters'"},
      {{{"clusters", 100000}}, "'clusters'"},
      {{{"refine", "yes"}}, "'refine'"},
      {{{"clusters", "many"}}, "'clusters'"},
      {{{"auto_clusters", true}}, "'auto_clusters'"},  // not a field: "clusters": "auto" is
      {{{"weights", {{"agd", -1}}}}, "'weights.agd'"},
      {{{"weights", {{"sdf", "high"}}}}, "'weights.sdf'"},
      {{{"weights", {{"color", 1}}}}, "'weights'"},
      {{{"weights", json::array({1, 2})}}, "'weights'"},
      {{{"weights",
         {{"agd", 0}, {"gc", 0}, {"cf", 0}, {"sdf", 0}, {"sc", 0}, {"normal", 0}, {"base", 0}}}},
       "'weights'"},
      {{{"colour", "red"}}, "'colour'"},
  };
  for (const auto& [fields, name] : bad) {
    json body = fields;
    body["kind"] = "coanalyze";
    const auto [status, error] = refused(post_json(c, "/api/jobs", body));
    EXPECT_EQ(status, 400) << body;
    EXPECT_NE(error.find(name), std::string::npos) << body << " -> " << error;
  }
  EXPECT_FALSE(srv.server().state().jobs.running());
  EXPECT_EQ(stored_labels(file), before);
}

TEST(CoanalysisApi, RequestWeightsReplaceTheDefaultsOneByOne) {
  const CoanalysisOptions defaults;
  const CoanalysisOptions o = server::parse_coanalysis_request(
      {{"kind", "coanalyze"}, {"weights", {{"agd", 0.5}, {"gc", 2}}}, {"segments", 4}},
      Eigen::Vector3d::UnitZ());
  EXPECT_EQ(o.features.weight("agd"), 0.5);
  EXPECT_EQ(o.features.weight("gc"), 2.0);
  for (const char* n : {"cf", "sdf", "sc", "normal", "base"})
    EXPECT_EQ(o.features.weight(n), defaults.features.weight(n)) << n;
  EXPECT_EQ(o.segments, 4);
  EXPECT_EQ(o.clusters, defaults.clusters);
  EXPECT_EQ(o.features.up, Eigen::Vector3d::UnitZ());
}

TEST(CoanalysisApi, CoanalyzeJobWritesTheLabelsTheCliWrites) {
  const auto file = testing::db_copy(false);
  const auto cli_file = file.parent_path() / "cli.psdb";
  std::filesystem::copy_file(file, cli_file);
  const auto before = stored_labels(file);
  TestServer srv(file);
  auto& c = srv.client();
  const json request = {{"kind", "coanalyze"},
                        {"segment", "ncuts"},
                        {"segments", 5},
                        {"cluster", "histogram"},
                        {"clusters", 3},
                        {"refine", true},
                        {"weights", {{"gc", 0}, {"cf", 0}}}};
  const auto start = post_json(c, "/api/jobs", request);
  ASSERT_TRUE(start);
  ASSERT_EQ(start->status, 202) << start->body;
  const std::string id = body_json(start)["job"];
  // While it runs (the features of 30 shapes take seconds): the server answers, a second job
  // and label painting are refused.
  const auto col = c.Get("/api/collection");
  ASSERT_TRUE(col);
  EXPECT_EQ(col->status, 200);
  EXPECT_EQ(post_json(c, "/api/jobs", request)->status, 409);
  const auto faces = col ? body_json(col)["shapes"][0]["faces"].get<size_t>() : 0;
  EXPECT_EQ(c.Put("/api/shapes/0/labels", json{{"labels", std::vector<int>(faces, 0)}}.dump(),
                  "application/json")
                ->status,
            409);
  std::vector<json> running;
  const json status = wait_for_job(c, id, &running);
  // Progress moves forward through the steps (1 only with the job's final summary).
  ASSERT_FALSE(running.empty());
  double last = 0;
  std::set<std::string> messages;
  for (const json& r : running) {
    EXPECT_GE(r["progress"].get<double>(), last) << r;
    EXPECT_TRUE(r["progress"].get<double>() < 1.0 || r["message"] == status["message"]) << r;
    last = r["progress"].get<double>();
    messages.insert(r["message"].get<std::string>());
  }
  EXPECT_GE(messages.size(), 2u);
  ASSERT_EQ(status["state"], "done") << status;
  EXPECT_EQ(status["kind"], "coanalyze");
  EXPECT_EQ(status["progress"], 1.0);
  EXPECT_NE(status["message"].get<std::string>().find("3 labels"), std::string::npos) << status;
  // The panel's summary: every label's share of the shapes and of the area.
  EXPECT_NE(status["message"].get<std::string>().find("label0 in "), std::string::npos) << status;
  EXPECT_NE(status["message"].get<std::string>().find("of the area"), std::string::npos) << status;

  // The database holds label0..label2 on every face of every shape ...
  const auto after = stored_labels(file);
  ASSERT_EQ(after.size(), before.size());
  EXPECT_NE(after, before);
  std::set<int> used;
  for (const auto& [name, labels] : after)
    for (int l : labels) {
      ASSERT_GE(l, 0) << name;
      ASSERT_LT(l, 3) << name;
      used.insert(l);
    }
  EXPECT_EQ(used.size(), 3u);
  EXPECT_EQ(Database::open(file).labels().names,
            (std::vector<std::string>{"label0", "label1", "label2"}));
  // ... exactly what `partsynth coanalyze` writes with the same settings.
  ASSERT_EQ(
      cli::run({"--quiet", "coanalyze", cli_file.string(), "--segment", "ncuts", "--segments", "5",
                "--cluster", "histogram", "--clusters", "3", "--refine", "--weights", "gc=0,cf=0"}),
      0);
  EXPECT_EQ(after, stored_labels(cli_file));

  // The collection answer and the meshes show the new labels at once.
  const json now = body_json(c.Get("/api/collection"));
  ASSERT_EQ(now["labels"].size(), 3u);
  EXPECT_EQ(now["labels"][0]["name"], "label0");
  const auto mesh = c.Get("/api/shapes/0/mesh");
  ASSERT_TRUE(mesh);
  const testing::Psm1 m = testing::decode_psm1(mesh->body);
  EXPECT_EQ(std::vector<int>(m.labels.begin(), m.labels.end()), after.at(now["shapes"][0]["name"]));
}

TEST(CoanalysisApi, KeepNamesNamesTheNewLabelsAfterTheStoredOnes) {
  EXPECT_TRUE(server::parse_coanalysis_request({{"keep_names", true}}, Eigen::Vector3d::UnitZ())
                  .keep_names);
  EXPECT_FALSE(
      server::parse_coanalysis_request(json::object(), Eigen::Vector3d::UnitZ()).keep_names);
  const auto file = testing::db_copy(true);  // labeled: back, seat, legs, arm
  const auto cli_file = file.parent_path() / "cli.psdb";
  std::filesystem::copy_file(file, cli_file);
  const std::vector<std::string> stored = Database::open(file).labels().names;
  ASSERT_EQ(stored.size(), 4u);
  TestServer srv(file);
  auto& c = srv.client();
  const auto bad = post_json(c, "/api/jobs", {{"kind", "coanalyze"}, {"keep_names", "yes"}});
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_NE(body_json(bad)["error"].get<std::string>().find("keep_names"), std::string::npos);
  const auto start =
      post_json(c, "/api/jobs",
                {{"kind", "coanalyze"}, {"segments", 6}, {"clusters", 4}, {"keep_names", true}});
  ASSERT_TRUE(start);
  ASSERT_EQ(start->status, 202) << start->body;
  const json status = wait_for_job(c, body_json(start)["job"]);
  ASSERT_EQ(status["state"], "done") << status;
  // Four new labels, each named after the stored label it overlaps most (one-to-one; a label
  // whose match it does not overlap keeps its "labelN"): the chairs' back, seat and legs return.
  const std::vector<std::string> names = Database::open(file).labels().names;
  ASSERT_EQ(names.size(), 4u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), 4u) << "unique names";
  for (size_t i = 0; i < names.size(); ++i)
    EXPECT_TRUE(std::count(stored.begin(), stored.end(), names[i]) ||
                names[i] == "label" + std::to_string(i))
        << names[i];
  for (const char* part : {"back", "seat", "legs"})
    EXPECT_TRUE(std::count(names.begin(), names.end(), std::string(part))) << part;
  // `coanalyze --keep-names` writes the same labels under the same names.
  ASSERT_EQ(cli::run({"--quiet", "coanalyze", cli_file.string(), "--segments", "6", "--clusters",
                      "4", "--keep-names"}),
            0);
  EXPECT_EQ(Database::open(cli_file).labels().names, names);
  EXPECT_EQ(stored_labels(file), stored_labels(cli_file));
}

TEST(CoanalysisApi, AFailedJobLeavesTheLabelsAsTheyWere) {
  const auto file = testing::db_copy(true);
  const auto before = stored_labels(file);
  const auto names_before = Database::open(file).labels().names;
  TestServer srv(file);
  auto& c = srv.client();
  // More clusters than the collection has segments: the clustering step fails.
  const auto start = post_json(
      c, "/api/jobs",
      {{"kind", "coanalyze"}, {"segments", 2}, {"clusters", 999}, {"cluster", "histogram"}});
  ASSERT_EQ(start->status, 202) << start->body;
  const json status = wait_for_job(c, body_json(start)["job"]);
  EXPECT_EQ(status["state"], "failed") << status;
  EXPECT_NE(status["error"].get<std::string>().find("999"), std::string::npos) << status;
  EXPECT_EQ(stored_labels(file), before);
  EXPECT_EQ(Database::open(file).labels().names, names_before);
  EXPECT_EQ(body_json(c.Get("/api/collection"))["analysis_stale"], false);
}

TEST(CoanalysisApi, ACancelledJobLeavesTheLabelsAsTheyWere) {
  const auto file = testing::db_copy(true);
  const auto before = stored_labels(file);
  TestServer srv(file);
  auto& c = srv.client();
  // The features of 30 shapes take far longer than the cancel request.
  const auto start = post_json(c, "/api/jobs", {{"kind", "coanalyze"}, {"refine", true}});
  ASSERT_EQ(start->status, 202) << start->body;
  const std::string id = body_json(start)["job"];
  const auto cancel = c.Delete(("/api/jobs/" + id).c_str());
  ASSERT_TRUE(cancel);
  EXPECT_EQ(cancel->status, 200);
  EXPECT_EQ(body_json(cancel)["cancel_requested"], true);
  const json status = wait_for_job(c, id);
  EXPECT_EQ(status["state"], "cancelled") << status;
  EXPECT_EQ(stored_labels(file), before);
  // Cancelling a finished job changes nothing; an unknown job is 404.
  EXPECT_EQ(body_json(c.Delete(("/api/jobs/" + id).c_str()))["state"], "cancelled");
  EXPECT_EQ(c.Delete("/api/jobs/nope")->status, 404);
}

}  // namespace
}  // namespace partsynth::server_test
