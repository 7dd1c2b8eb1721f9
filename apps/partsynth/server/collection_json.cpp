// Tested by tests/server/collection_api_test.cpp (GET /api/collection and its pages).
#include "server/collection_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace partsynth::server {

std::string color_hex(const Color& c) {
  char buf[8];
  auto byte = [](float x) {
    return static_cast<int>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255));
  };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c[0]), byte(c[1]), byte(c[2]));
  return buf;
}

std::vector<double> score_density(const Relation& relation, int param, int bins) {
  std::vector<double> h(static_cast<size_t>(bins), 0.0);
  const double lo = relation.score_min[param], hi = relation.score_max[param];
  for (Eigen::Index e = 0; e < relation.scores.rows(); ++e) {
    const double t = hi > lo ? (relation.scores(e, param) - lo) / (hi - lo) : 0.0;
    const int b = std::clamp(static_cast<int>(std::floor(t * bins)), 0, bins - 1);
    h[static_cast<size_t>(b)] += 1.0;
  }
  const double top = *std::max_element(h.begin(), h.end());
  if (top > 0)
    for (double& x : h) x /= top;
  return h;
}

namespace {

nlohmann::json relation_json(const CollectionContext& ctx, int r) {
  const Relation& rel = ctx.analysis.relations[static_cast<size_t>(r)];
  nlohmann::json range = nlohmann::json::array(), density = nlohmann::json::array();
  for (int p = 0; p < rel.num_params; ++p) {
    range.push_back({rel.score_min[p], rel.score_max[p]});
    density.push_back(score_density(rel, p));
  }
  return {{"index", r},
          {"name", ctx.relation_name(r)},
          {"labels", {rel.label_a, rel.label_b}},
          {"parameters", rel.num_params},
          {"mode", parameter_mode_name(rel.mode)},
          {"edges", rel.edges.size()},
          {"edges_per_shape", {rel.edges_per_shape_min, rel.edges_per_shape_max}},
          {"score_range", range},
          {"density", density},
          {"note", rel.note}};
}

}  // namespace

nlohmann::json build_collection_json(const Database& db, const CollectionContext* ctx,
                                     bool analysis_stale) {
  // Labels only: no mesh is read (10,000 shapes answer in a fraction of a second).
  const LabelSet label_set = db.labels();
  nlohmann::json labels = nlohmann::json::array();
  for (int i = 0; i < label_set.size(); ++i)
    labels.push_back({{"index", i},
                      {"name", label_set.names[static_cast<size_t>(i)]},
                      {"color", color_hex(i < static_cast<int>(label_set.colors.size())
                                              ? label_set.colors[static_cast<size_t>(i)]
                                              : palette_color(i))}});
  nlohmann::json shapes = nlohmann::json::array();
  const std::vector<Database::ShapeLabels> stored = db.list_shape_labels();
  for (size_t i = 0; i < stored.size(); ++i) {
    const Database::ShapeLabels& s = stored[i];
    std::vector<int> present(s.labels.data(), s.labels.data() + s.labels.size());
    std::sort(present.begin(), present.end());
    present.erase(std::unique(present.begin(), present.end()), present.end());
    const bool fully_labeled = present.empty() || present.front() >= 0;  // as Shape::fully_labeled
    std::erase(present, -1);
    shapes.push_back({{"index", i},
                      {"name", s.row.name},
                      {"faces", s.row.num_faces},
                      {"vertices", s.row.num_vertices},
                      {"labels", present},
                      {"fully_labeled", fully_labeled}});
  }
  nlohmann::json relations = nlohmann::json::array();
  if (ctx)
    for (int r = 0; r < static_cast<int>(ctx->analysis.relations.size()); ++r)
      relations.push_back(relation_json(*ctx, r));
  return {{"name", db.path().filename().string()},
          {"family", db.meta("family").value_or("")},
          {"shape_count", shapes.size()},
          {"analyzed", ctx != nullptr},
          {"analysis_stale", analysis_stale},
          {"labels", labels},
          {"shapes", shapes},
          {"relations", relations}};
}

}  // namespace partsynth::server

namespace partsynth::server {

nlohmann::json collection_without_shapes(const nlohmann::json& collection) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, value] : collection.items())
    if (key != "shapes") out[key] = value;
  return out;
}

nlohmann::json shape_page_json(const nlohmann::json& collection, long offset, long limit) {
  const nlohmann::json& shapes = collection.at("shapes");
  const long total = static_cast<long>(shapes.size());
  nlohmann::json page = nlohmann::json::array();
  for (long i = std::min(offset, total); i < std::min(offset + limit, total); ++i)
    page.push_back(shapes[static_cast<size_t>(i)]);
  return {{"total", total}, {"offset", offset}, {"limit", limit}, {"shapes", page}};
}

}  // namespace partsynth::server
