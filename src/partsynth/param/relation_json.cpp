// Tested by tests/param/relation_test.cpp (relations through JSON).
#include "partsynth/param/relation_json.h"

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

nlohmann::json vec(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

/// Matrix as an array of rows.
nlohmann::json rows(const Eigen::MatrixXd& m) {
  nlohmann::json out = nlohmann::json::array();
  // A rows x 0 matrix has no storage: taking its row would offset a null pointer (UB).
  if (m.cols() == 0) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) out.push_back(nlohmann::json::array());
    return out;
  }
  for (Eigen::Index i = 0; i < m.rows(); ++i) out.push_back(vec(m.row(i).transpose()));
  return out;
}

Eigen::VectorXd to_vec(const nlohmann::json& j) {
  const auto v = j.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Eigen::Vector4d to_vec4(const nlohmann::json& j) {
  const Eigen::VectorXd v = to_vec(j);
  if (v.size() != 4) throw StoreError("relation: expected 4 feature values");
  return v;
}

Eigen::MatrixXd to_rows(const nlohmann::json& j, Eigen::Index cols) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()), cols);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Eigen::VectorXd r = to_vec(j[static_cast<size_t>(i)]);
    if (r.size() != cols) throw StoreError("relation: row of wrong length");
    if (cols > 0) m.row(i) = r.transpose();  // no row of a storage-less rows x 0 matrix
  }
  return m;
}

ParameterMode mode_from(const std::string& s) {
  for (auto m : {ParameterMode::none, ParameterMode::one_feature, ParameterMode::one_pc,
                 ParameterMode::two_pcs, ParameterMode::two_features})
    if (s == parameter_mode_name(m)) return m;
  throw StoreError("relation: unknown parameter mode '" + s + "'");
}

}  // namespace

nlohmann::json relation_to_json(const Relation& r, const LabelSet* labels) {
  nlohmann::json edges = nlohmann::json::array();
  for (size_t i = 0; i < r.edges.size(); ++i) {
    const RelationEdge& e = r.edges[i];
    edges.push_back({{"shape", e.shape},
                     {"edge", e.edge},
                     {"p", e.part_p},
                     {"q", e.part_q},
                     {"x", vec(e.x)},
                     // A relation without parameters has #edges × 0 scores: no row to take
                     // (Eigen's row() of an empty matrix offsets a null pointer).
                     {"y", r.scores.cols() == 0
                               ? nlohmann::json::array()
                               : vec(r.scores.row(static_cast<Eigen::Index>(i)).transpose())}});
  }
  nlohmann::json j = {{"label_a", r.label_a},
                      {"label_b", r.label_b},
                      {"num_edges", r.edges.size()},
                      {"features", {"d_y", "d_xz", "theta", "s"}},
                      {"mean", vec(r.mean)},
                      {"variance", vec(r.variance)},
                      {"kept", r.kept},
                      {"covariance", rows(r.covariance)},
                      {"standardized", r.standardized},
                      {"pc_variances", r.pc_variances},
                      {"pc_directions", rows(r.pc_directions)},
                      {"mode", parameter_mode_name(r.mode)},
                      {"num_params", r.num_params},
                      {"coefficients", rows(r.coefficients)},
                      {"projection", rows(r.projection)},
                      {"feature_min", vec(r.feature_min)},
                      {"feature_max", vec(r.feature_max)},
                      {"score_min", vec(r.score_min)},
                      {"score_max", vec(r.score_max)},
                      {"edges_per_shape_min", r.edges_per_shape_min},
                      {"edges_per_shape_max", r.edges_per_shape_max},
                      {"note", r.note},
                      {"edges", edges}};
  if (labels && r.label_a >= 0 && r.label_b >= 0 && r.label_a < labels->size() &&
      r.label_b < labels->size()) {
    j["name_a"] = labels->names[r.label_a];
    j["name_b"] = labels->names[r.label_b];
    j["name"] = labels->names[r.label_a] + "-" + labels->names[r.label_b];
  }
  return j;
}

Relation relation_from_json(const nlohmann::json& j) {
  try {
    Relation r;
    r.label_a = j.at("label_a");
    r.label_b = j.at("label_b");
    r.mean = to_vec4(j.at("mean"));
    r.variance = to_vec4(j.at("variance"));
    r.kept = j.at("kept").get<std::array<bool, 4>>();
    r.covariance = to_rows(j.at("covariance"), 4);
    r.standardized = j.at("standardized");
    r.pc_variances = j.at("pc_variances").get<std::vector<double>>();
    r.mode = mode_from(j.at("mode"));
    r.num_params = j.at("num_params");
    const Eigen::Index m = static_cast<Eigen::Index>(r.pc_variances.size());
    r.pc_directions =
        j.at("pc_directions").empty() ? Eigen::MatrixXd(4, m) : to_rows(j.at("pc_directions"), m);
    r.coefficients = j.at("coefficients").empty() ? Eigen::MatrixXd(4, r.num_params)
                                                  : to_rows(j.at("coefficients"), r.num_params);
    r.projection = j.at("projection").empty() ? Eigen::MatrixXd(4, r.num_params)
                                              : to_rows(j.at("projection"), r.num_params);
    r.feature_min = to_vec4(j.at("feature_min"));
    r.feature_max = to_vec4(j.at("feature_max"));
    r.score_min = to_vec(j.at("score_min"));
    r.score_max = to_vec(j.at("score_max"));
    r.edges_per_shape_min = j.at("edges_per_shape_min");
    r.edges_per_shape_max = j.at("edges_per_shape_max");
    r.note = j.at("note");
    const auto& edges = j.at("edges");
    r.scores.resize(static_cast<Eigen::Index>(edges.size()), r.num_params);
    for (size_t i = 0; i < edges.size(); ++i) {
      const auto& e = edges[i];
      RelationEdge re;
      re.shape = e.at("shape");
      re.edge = e.at("edge");
      re.part_p = e.at("p");
      re.part_q = e.at("q");
      re.x = to_vec4(e.at("x"));
      const Eigen::VectorXd y = to_vec(e.at("y"));
      if (y.size() != r.num_params) throw StoreError("relation: edge score of wrong length");
      if (r.num_params > 0) r.scores.row(static_cast<Eigen::Index>(i)) = y.transpose();
      r.edges.push_back(re);
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw StoreError(std::string("relation: malformed stored relation: ") + e.what());
  }
}

}  // namespace partsynth
