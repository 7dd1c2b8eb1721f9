// Sessions of docs/API.md: create, state, steps (the script steps of docs/SCRIPT.md, run by the
// same engine calls as `partsynth synth`), gizmo matrices, exchange, undo/redo, mesh and export.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <regex>

#include "partsynth/explore/collection_context.h"
#include "partsynth/explore/session.h"
#include "partsynth/explore/similarity.h"
#include "server_fixture.h"

namespace partsynth::server_test {
namespace {

std::string new_session(httplib::Client& c) {
  const auto r = c.Post("/api/sessions");
  EXPECT_TRUE(r);
  if (!r) return "";
  EXPECT_EQ(r->status, 201) << r->body;
  return body_json(r)["session"].get<std::string>();
}

json steps(httplib::Client& c, const std::string& id, const json& body, int status = 200) {
  const auto r = post_json(c, "/api/sessions/" + id + "/steps", body);
  EXPECT_TRUE(r);
  if (!r) return nullptr;
  EXPECT_EQ(r->status, status) << r->body;
  return body_json(r);
}

std::shared_ptr<const CollectionContext> engine_context() {
  static const auto ctx = std::make_shared<const CollectionContext>(
      load_collection_context(Database::open(testing::sample_db(true))));
  return ctx;
}

TEST(SessionApi, StepsMatchTheEngineAndSurviveReload) {
  TestServer srv(testing::sample_db(true));
  auto& c = srv.client();
  const std::string id = new_session(c);
  EXPECT_TRUE(std::regex_match(id, std::regex("[0-9a-f]{32}"))) << id;
  const json fresh = body_json(c.Get(("/api/sessions/" + id).c_str()));
  EXPECT_EQ(fresh["has_shape"], false);
  EXPECT_EQ(fresh["history"], 0);

  const json sel = steps(c, id, {{"op", "select_shape"}, {"shape", "chairs_0003"}});
  EXPECT_EQ(sel["results"][0]["result"]["shape"], "chairs_0003");
  EXPECT_EQ(sel["mesh_changed"], true);
  EXPECT_EQ(sel["state"]["shape"]["name"], "chairs_0003");
  const json edge = steps(c, id, {{"op", "select_edge"}, {"edge", "legs:seat"}});
  EXPECT_EQ(edge["mesh_changed"], false);
  EXPECT_EQ(edge["results"][0]["result"]["relation"], "seat-legs");

  // A slider move: set_parameters + best_fit, as the engine computes it directly.
  const json slider = steps(c, id,
                            {{"steps",
                              {{{"op", "set_parameters"}, {"values", {0.5}}},
                               {{"op", "best_fit"},
                                {"all_relations", true},
                                {"omega", 1},
                                {"k", 4},
                                {"exclude_self", true}}}}});
  ASSERT_EQ(slider["results"].size(), 2u);
  EXPECT_GT(slider["timing_ms"]["engine"].get<double>(), 0.0);
  Session direct(engine_context());
  direct.select_shape("chairs_0003");
  direct.select_edge("legs", "seat");
  direct.set_parameters(Eigen::VectorXd::Constant(1, 0.5));
  BestFitOptions o;
  o.all_relations = true;
  o.omega = 1;
  o.k = 4;
  o.exclude_shape = direct.shape().origin_shape;
  const std::vector<ShapeFit> fits = direct.best_fit_shapes(o);
  const json& preview = slider["results"][1]["result"];
  ASSERT_EQ(preview.size(), fits.size());
  for (size_t i = 0; i < fits.size(); ++i) {
    EXPECT_EQ(preview[i]["name"],
              engine_context()->shapes[static_cast<size_t>(fits[i].shape)].name);
    EXPECT_DOUBLE_EQ(preview[i]["distance"].get<double>(), fits[i].distance);
    EXPECT_NE(preview[i]["name"], "chairs_0003");
  }

  // A page reload: the same id gives the same state, with the last fits.
  const json state = body_json(c.Get(("/api/sessions/" + id).c_str()));
  EXPECT_EQ(state["session"], id);
  EXPECT_EQ(state["shape"]["name"], "chairs_0003");
  EXPECT_EQ(state["last_fits"], preview);
  EXPECT_EQ(state["history"], 3);  // select shape, select edge, set parameters
  EXPECT_EQ(state["actions"].size(), 3u);
  EXPECT_EQ(state["actions"][0], "select shape chairs_0003");
  EXPECT_EQ(state["can_undo"], true);
  EXPECT_EQ(state["can_redo"], false);

  // The session mesh is the working copy.
  const auto m = c.Get(("/api/sessions/" + id + "/mesh").c_str());
  ASSERT_TRUE(m);
  const auto mesh = testing::decode_psm1(m->body);
  EXPECT_EQ(mesh.nf, static_cast<uint32_t>(direct.shape().mesh().num_faces()));
  EXPECT_EQ(mesh.parts, std::vector<int32_t>(direct.shape().geometry->part_of_face.data(),
                                             direct.shape().geometry->part_of_face.data() +
                                                 direct.shape().mesh().num_faces()));
}

/// The parameters of a gizmo step's result.
std::vector<double> gizmo_parameters(httplib::Client& c, const json& step) {
  const std::string id = new_session(c);
  steps(c, id,
        {{"steps",
          {{{"op", "select_shape"}, {"shape", "chairs_0005"}},
           {{"op", "select_edge"}, {"edge", "back:seat"}}}}});
  const json r = steps(c, id, step);
  return r["results"][0]["result"]["parameters"].get<std::vector<double>>();
}

TEST(SessionApi, GizmoMatrixEqualsTheSameTransformAsFields) {
  TestServer srv(testing::sample_db(true));
  auto& c = srv.client();
  // The drawn OBB of the back (the moving part) in chairs_0005.
  Session s(engine_context());
  s.select_shape("chairs_0005");
  const EdgeSelection sel = s.select_edge("back", "seat");
  const Obb& drawn = s.shape().display_obbs[static_cast<size_t>(moving_part(s.shape().graph, sel))];
  const Eigen::Vector3d t(0.02, -0.03, 0.01);
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 0.5, 0).normalized();
  const double degrees = 7.0;
  const Similarity T = Similarity::about(
      drawn.center, 1.1, axis_angle_rotation(axis, degrees * std::numbers::pi / 180), t);
  const Eigen::Matrix4d M = T.matrix();
  json matrix = json::array(), rounded = json::array();
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      matrix.push_back(M(row, col));
      rounded.push_back(static_cast<double>(static_cast<float>(M(row, col))));  // three.js: f32
    }
  const auto fields = gizmo_parameters(
      c, {{"op", "gizmo"},
          {"translate", {t.x(), t.y(), t.z()}},
          {"rotate", {{"axis", {axis.x(), axis.y(), axis.z()}}, {"degrees", degrees}}},
          {"scale", 1.1}});
  const auto from_matrix = gizmo_parameters(c, {{"op", "gizmo"}, {"matrix", matrix}});
  const auto from_f32 = gizmo_parameters(c, {{"op", "gizmo"}, {"matrix", rounded}});
  ASSERT_FALSE(fields.empty());
  ASSERT_EQ(from_matrix.size(), fields.size());
  ASSERT_EQ(from_f32.size(), fields.size());
  for (size_t i = 0; i < fields.size(); ++i) {
    EXPECT_NEAR(from_matrix[i], fields[i], 1e-9);
    EXPECT_NEAR(from_f32[i], fields[i], 1e-4);
  }
  // The identity leaves the parameters where they are; a shear is not a similarity (422).
  const std::string id = new_session(c);
  const json base = steps(c, id,
                          {{"steps",
                            {{{"op", "select_shape"}, {"shape", "chairs_0005"}},
                             {{"op", "select_edge"}, {"edge", "back:seat"}}}}});
  const json identity =
      steps(c, id, {{"op", "gizmo"}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}});
  const auto y0 = base["results"][1]["result"]["parameters"].get<std::vector<double>>();
  const auto y1 = identity["results"][0]["result"]["parameters"].get<std::vector<double>>();
  ASSERT_EQ(y0.size(), y1.size());
  for (size_t i = 0; i < y0.size(); ++i) EXPECT_NEAR(y0[i], y1[i], 1e-9);
  const json shear =
      steps(c, id,
            {{"op", "gizmo"}, {"matrix", {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}}, 422);
  EXPECT_NE(shear["error"].get<std::string>().find("similarity"), std::string::npos) << shear;
  const json mixed = steps(
      c, id,
      {{"op", "gizmo"}, {"scale", 2}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}},
      400);
  EXPECT_EQ(mixed["status"], 400);
}

TEST(SessionApi, ExchangeUndoRedoAndExport) {
  TestServer srv(testing::sample_db(true));
  auto& c = srv.client();
  const std::string id = new_session(c);
  const json fit =
      steps(c, id,
            {{"steps",
              {{{"op", "select_shape"}, {"first_with_labels", {"back", "seat", "legs"}}},
               {{"op", "select_edge"}, {"edge", "legs:seat"}},
               {{"op", "best_fit"},
                {"all_relations", true},
                {"omega", 5},
                {"k", 3},
                {"exclude_self", true}}}}});
  const std::string start = fit["state"]["shape"]["name"];
  const json ex = steps(c, id, {{"op", "exchange"}, {"best_fit", 1}});
  EXPECT_EQ(ex["mesh_changed"], true);
  EXPECT_EQ(ex["results"][0]["result"]["donor"], fit["results"][2]["result"][0]["name"]);
  EXPECT_FALSE(ex["results"][0]["result"]["new_parts"].empty());
  const int history = ex["state"]["history"];
  const auto exchanged =
      testing::decode_psm1(c.Get(("/api/sessions/" + id + "/mesh").c_str())->body);

  const json undo = steps(c, id, {{"op", "undo"}});
  EXPECT_EQ(undo["mesh_changed"], true);
  EXPECT_EQ(undo["state"]["can_redo"], true);
  EXPECT_EQ(undo["state"]["history"], history);
  EXPECT_EQ(undo["state"]["cursor"], history - 2);
  EXPECT_EQ(undo["state"]["actions"].size(), static_cast<size_t>(history));
  const auto original =
      testing::decode_psm1(c.Get(("/api/sessions/" + id + "/mesh").c_str())->body);
  EXPECT_NE(original.positions, exchanged.positions);
  const json redo = steps(c, id, {{"op", "redo"}});
  EXPECT_EQ(redo["mesh_changed"], true);
  EXPECT_EQ(redo["state"]["can_redo"], false);
  EXPECT_EQ(testing::decode_psm1(c.Get(("/api/sessions/" + id + "/mesh").c_str())->body).positions,
            exchanged.positions);
  const json none = steps(c, id, {{"op", "redo"}}, 422);
  EXPECT_NE(none["error"].get<std::string>().find("nothing to redo"), std::string::npos);
  // The exchange by name too.
  const json by_name =
      steps(c, id, {{"op", "exchange"}, {"shape", fit["results"][2]["result"][1]["name"]}});
  EXPECT_EQ(by_name["results"][0]["result"]["donor"], fit["results"][2]["result"][1]["name"]);

  const auto glb = c.Get(("/api/sessions/" + id + "/export?format=glb").c_str());
  ASSERT_TRUE(glb);
  ASSERT_EQ(glb->status, 200) << glb->body;
  EXPECT_EQ(glb->body.substr(0, 4), "glTF");
  EXPECT_NE(glb->get_header_value("Content-Disposition").find("attachment; filename=\""),
            std::string::npos);
  EXPECT_NE(glb->get_header_value("Content-Disposition").find(".glb\""), std::string::npos);
  const auto obj = c.Get(("/api/sessions/" + id + "/export?format=obj").c_str());
  ASSERT_TRUE(obj);
  EXPECT_NE(obj->body.find("partsynth-provenance"), std::string::npos);
  const auto bad = c.Get(("/api/sessions/" + id + "/export?format=stl").c_str());
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);

  const auto dir = testing::scratch_dir();
  const auto file = dir / "session.glb";
  std::ofstream(file, std::ios::binary) << glb->body;
  if (std::system("node --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "node not installed";
  const std::string cmd = "cd '" + std::string(PARTSYNTH_SOURCE_DIR) +
                          "' && node tools/validate-gltf.mjs '" + file.string() + "' >'" +
                          (dir / "validator.txt").string() + "' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << std::ifstream(dir / "validator.txt").rdbuf();
}

TEST(SessionApi, FailingStepKeepsTheEarlierSteps) {
  TestServer srv(testing::sample_db(true));
  auto& c = srv.client();
  const std::string id = new_session(c);
  const json r = steps(c, id,
                       {{"steps",
                         {{{"op", "select_shape"}, {"shape", "chairs_0001"}},
                          {{"op", "select_edge"}, {"edge", "legs:back"}},
                          {{"op", "select_edge"}, {"edge", "legs:seat"}}}}},
                       422);
  EXPECT_EQ(r["status"], 422);
  EXPECT_EQ(r["failed_step"], 1);
  EXPECT_NE(r["error"].get<std::string>().find("not adjacent"), std::string::npos) << r["error"];
  EXPECT_EQ(r["results"].size(), 1u);
  EXPECT_EQ(r["state"]["shape"]["name"], "chairs_0001");
  EXPECT_EQ(r["state"]["history"], 1);
  EXPECT_EQ(r["mesh_changed"], true);
  // Engine rejections of single steps; the session is unchanged.
  steps(c, id, {{"op", "set_parameters"}, {"values", {0.1}}}, 422);  // no edge selected
  steps(c, id, {{"op", "exchange"}, {"best_fit", 1}}, 422);          // no best_fit before
  steps(c, id, {{"op", "select_shape"}, {"shape", "nope"}}, 422);
  EXPECT_EQ(body_json(c.Get(("/api/sessions/" + id).c_str()))["history"], 1);
}

}  // namespace
}  // namespace partsynth::server_test

namespace partsynth::server_test {
namespace {

/// A slider step sent as the viewer sends it during a drag: with header X-Gesture.
json gesture_step(httplib::Client& c, const std::string& id, double value,
                  const std::string& gesture, int status = 200) {
  const json body = {
      {"steps", {{{"op", "set_parameters"}, {"values", {value}}}, {{"op", "best_fit"}, {"k", 3}}}}};
  const auto r = c.Post(("/api/sessions/" + id + "/steps").c_str(),
                        httplib::Headers{{"X-Gesture", gesture}}, body.dump(), "application/json");
  EXPECT_TRUE(r);
  if (!r) return nullptr;
  EXPECT_EQ(r->status, status) << r->body;
  return body_json(r);
}

TEST(SessionApi, OneGestureIsOneUndoStep) {
  TestServer srv(testing::sample_db(true));
  auto& c = srv.client();
  const std::string id = new_session(c);
  steps(c, id, {{"op", "select_shape"}, {"shape", "chairs_0003"}});
  const json edge = steps(c, id, {{"op", "select_edge"}, {"edge", "legs:seat"}});
  const int before = edge["state"]["history"];
  // Nine moves of one drag: one history entry, holding the last values.
  json last;
  for (int i = 1; i <= 9; ++i) last = gesture_step(c, id, 0.1 * i, "drag-1");
  EXPECT_EQ(last["state"]["history"], before + 1);
  EXPECT_EQ(last["state"]["actions"].back(), "set parameters 0.9");
  // A second drag is a second entry; a step without the header between two requests of one
  // gesture ends it.
  gesture_step(c, id, -0.2, "drag-2");
  const json second = gesture_step(c, id, -0.3, "drag-2");
  EXPECT_EQ(second["state"]["history"], before + 2);
  steps(c, id, {{"op", "set_parameters"}, {"values", {0.0}}});
  const json after = gesture_step(c, id, 0.4, "drag-2");
  EXPECT_EQ(after["state"]["history"], before + 4);
  // Undo goes back past the whole first drag to the edge selection.
  for (int i = 0; i < 3; ++i) steps(c, id, {{"op", "undo"}});
  const json undone = steps(c, id, {{"op", "undo"}});
  EXPECT_EQ(undone["state"]["cursor"], before - 1);
  EXPECT_EQ(undone["state"]["actions"][before - 1], edge["state"]["actions"].back());
  // An undo in between: the next request of the same gesture is a new entry, the redo tail goes.
  steps(c, id, {{"op", "redo"}});
  const json branched = gesture_step(c, id, 0.7, "drag-2");
  EXPECT_EQ(branched["state"]["history"], before + 2);
  // Not an id: 400, nothing run.
  const json bad = gesture_step(c, id, 0.1, std::string(65, 'a'), 400);
  EXPECT_NE(bad["error"].get<std::string>().find("X-Gesture"), std::string::npos);
}

}  // namespace
}  // namespace partsynth::server_test
