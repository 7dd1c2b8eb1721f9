// Tested by tests/server/collection_api_test.cpp (every collection route over HTTP).

// The collection side of docs/API.md: the collection answer, shape meshes, shape upload and
// delete, and the label editing of the co-analysis panel (thesis §5.4). Writes are transactions.
#include <algorithm>
#include <set>

#include "partsynth/core/error.h"
#include "partsynth/io/mesh_file.h"
#include "partsynth/store/import_collection.h"
#include "server/collection_json.h"
#include "server/routes.h"
#include "server/shape_mesh.h"

namespace partsynth::server {
namespace {

using nlohmann::json;

/// The row of collection shape `index` (database order). @throws HttpError 404.
Database::ShapeRow shape_row(const Database& db, int index) {
  const auto rows = db.list_shapes();
  if (index >= static_cast<int>(rows.size()))
    throw HttpError(404, "no shape " + std::to_string(index) + " (the collection has " +
                             std::to_string(rows.size()) + ")");
  return rows[static_cast<size_t>(index)];
}

/// Query parameter `name` as a whole number in [lo, hi], `fallback` when absent.
/// @throws HttpError 400 naming the parameter.
long query_count(const httplib::Request& req, const char* name, long fallback, long lo, long hi) {
  if (!req.has_param(name)) return fallback;
  const std::string v = req.get_param_value(name);
  if (v.empty() || v.size() > 9 || v.find_first_not_of("0123456789") != std::string::npos ||
      std::stol(v) < lo || std::stol(v) > hi)
    throw HttpError(400, std::string("?") + name + "= must be a whole number from " +
                             std::to_string(lo) + " to " + std::to_string(hi) + ", not '" +
                             v.substr(0, 20) + "'");
  return std::stol(v);
}

/// Shape and label writes never overlap a job (it reads the shapes and writes its results for
/// them in one transaction): 409 while one runs, and no job starts while the write lasts.
using NoJob = JobRunner::Write;

/// The labels of an uploaded file as a label set to import with: the file's own label names
/// (files written by partsynth), else the collection's labels (raw numbers are label indices).
LabelSet upload_labels(const MeshFile& file, const Database& db) {
  if (!file.has_labels || file.raw_label_names.empty()) return db.labels();
  LabelSet labels;
  for (size_t r = 0; r < file.raw_label_names.size(); ++r)
    labels.add(file.raw_label_names[r].empty() ? "label" + std::to_string(r)
                                               : file.raw_label_names[r]);
  return labels;
}

void upload_shape(ServerState& state, const httplib::Request& req, httplib::Response& res) {
  const NoJob no_job(state.jobs);
  const std::string name = req.get_param_value("name");
  const std::string format = req.get_param_value("format");
  if (name.empty() || name.size() > 200 || name.find('/') != std::string::npos ||
      name.find('\\') != std::string::npos || name[0] == '.')
    throw HttpError(400, "?name= must be a shape name (no slashes, not starting with '.')");
  static const std::set<std::string> formats{"off", "obj", "ply", "glb"};
  if (!formats.count(format)) throw HttpError(400, "?format= must be off, obj, ply or glb");
  if (req.body.empty()) throw HttpError(400, "the body must be the mesh file's bytes");
  Database db = state.collection.open();
  if (db.find_shape(name)) throw HttpError(409, "the collection already has a shape " + name);
  // Read on the upload reader's thread, within its time budget.
  MeshFile mesh = state.uploads.read(name, format, req.body);
  mesh.shape.name = name;
  mesh.shape.source_path.clear();
  Collection c;
  c.family = db.meta("family").value_or("");
  c.labels = upload_labels(mesh, db);
  c.shapes.push_back(std::move(mesh.shape));
  import_collection(db, c);  // one shape: one transaction (labels merged by name)
  state.collection.shapes_changed();
  const auto rows = db.list_shapes();
  const auto it = std::find_if(rows.begin(), rows.end(),
                               [&](const Database::ShapeRow& r) { return r.name == name; });
  send_json(res,
            {{"index", it - rows.begin()},
             {"name", name},
             {"faces", it->num_faces},
             {"vertices", it->num_vertices}},
            201);
}

/// PUT /api/shapes/{index}/labels: a painted labeling, validated before anything is written.
void paint_labels(ServerState& state, const httplib::Request& req, httplib::Response& res) {
  const NoJob no_job(state.jobs);
  const json body = parse_json_body(req);
  if (!body.is_object() || !body.contains("labels") || !body["labels"].is_array())
    throw HttpError(400, "the body must be {\"labels\": [label per face]}");
  for (auto it = body.begin(); it != body.end(); ++it)
    if (it.key() != "labels") throw HttpError(400, "unknown field '" + it.key() + "'");
  Database db = state.collection.open();
  const Database::ShapeRow row = shape_row(db, index_in_path(req));
  const json& labels = body["labels"];
  if (labels.size() != static_cast<size_t>(row.num_faces))
    throw HttpError(400, "'labels' has " + std::to_string(labels.size()) + " entries, shape " +
                             row.name + " has " + std::to_string(row.num_faces) + " faces");
  const int num_labels = db.labels().size();
  Shape shape = db.load_shape(row.name);
  for (size_t f = 0; f < labels.size(); ++f) {
    const json& l = labels[f];
    if (!l.is_number_integer() || l.get<long>() < -1 || l.get<long>() >= num_labels)
      throw HttpError(400, "face " + std::to_string(f) + ": label " + l.dump() +
                               " is not -1 or a label index below " + std::to_string(num_labels));
    shape.labels[static_cast<Eigen::Index>(f)] = l.get<int>();
  }
  bool changed = false;
  db.transaction([&] { changed = db.put_shape(shape); });
  if (changed) state.collection.shapes_changed();
  send_json(res, {{"index", index_in_path(req)}, {"name", row.name}, {"changed", changed}});
}

/// POST /api/labels {"name"}: a new label, with the next palette color.
void add_label(ServerState& state, const httplib::Request& req, httplib::Response& res) {
  const NoJob no_job(state.jobs);
  const json body = parse_json_body(req);
  if (!body.is_object() || !body.contains("name") || !body["name"].is_string() ||
      body["name"].get<std::string>().empty() || body.size() != 1)
    throw HttpError(400, "the body must be {\"name\": \"label name\"}");
  const std::string name = body["name"].get<std::string>();
  Database db = state.collection.open();
  int index = -1;
  LabelSet labels;
  db.transaction([&] {
    labels = db.labels();
    if (labels.find(name)) throw HttpError(409, "the collection already has a label " + name);
    index = labels.add(name);
    db.put_labels(labels);
  });
  state.collection.labels_changed();
  send_json(res,
            {{"index", index},
             {"name", name},
             {"color", color_hex(labels.colors[static_cast<size_t>(index)])}},
            201);
}

}  // namespace

void add_collection_routes(Router& router, ServerState& state) {
  // `?shapes=none` leaves the shapes out (the viewer pages through /api/shapes): at 10,000
  // shapes they are nearly all of the answer's megabyte.
  router.add(
      "GET", "/api/collection", [&state](const httplib::Request& req, httplib::Response& res) {
        const std::string shapes = req.has_param("shapes") ? req.get_param_value("shapes") : "all";
        if (shapes != "all" && shapes != "none")
          throw HttpError(400, "shapes must be all or none, not '" + shapes + "'");
        const auto collection = state.collection.collection_json();
        if (shapes == "all")
          send_json(res, *collection);
        else
          send_json(res, collection_without_shapes(*collection));
      });
  // The shapes a page at a time (docs/API.md "Shapes, paged"): a list of 10,000 shapes is read
  // in pages of at most 1,000 entries.
  router.add("GET", "/api/shapes", [&state](const httplib::Request& req, httplib::Response& res) {
    const long offset = query_count(req, "offset", 0, 0, 999999999);
    const long limit = query_count(req, "limit", 100, 1, 1000);
    send_json(res, shape_page_json(*state.collection.collection_json(), offset, limit));
  });
  router.add("GET", R"(/api/shapes/(\d+)/mesh)",
             [&state](const httplib::Request& req, httplib::Response& res) {
               std::string name;
               std::string bytes = collection_shape_psm1(state, index_in_path(req), &name);
               res.set_header("X-Shape-Name", name);
               res.set_content(bytes, "application/octet-stream");
             });
  router.add(
      "POST", "/api/shapes",
      [&state](const httplib::Request& req, httplib::Response& res) {
        upload_shape(state, req, res);
      },
      k_mesh_body_limit, BodyType::octets);
  router.add("DELETE", R"(/api/shapes/(\d+))",
             [&state](const httplib::Request& req, httplib::Response& res) {
               const NoJob no_job(state.jobs);
               Database db = state.collection.open();
               const Database::ShapeRow row = shape_row(db, index_in_path(req));
               db.transaction([&] { db.remove_shape(row.name); });
               state.collection.shapes_changed();
               send_json(res, {{"deleted", row.name}, {"index", index_in_path(req)}});
             });
  router.add("PUT", R"(/api/shapes/(\d+)/labels)",
             [&state](const httplib::Request& req, httplib::Response& res) {
               paint_labels(state, req, res);
             });
  router.add("POST", "/api/labels", [&state](const httplib::Request& req, httplib::Response& res) {
    add_label(state, req, res);
  });
}

}  // namespace partsynth::server
