#include "partsynth/synth/synth_script.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "partsynth/core/bounded_json.h"
#include "partsynth/core/error.h"
#include "partsynth/explore/copy_part.h"
#include "partsynth/explore/explore_json.h"
#include "partsynth/synth/exchange_part.h"
#include "partsynth/synth/export_session_shape.h"

namespace partsynth {
namespace {

using nlohmann::json;

enum class Type {
  string, ref, number, integer, boolean, numbers, vec3, rotate, refpair, strings, matrix4
};

struct Field {
  Type type;
  bool required = false;
};

const std::map<std::string, std::map<std::string, Field>>& schema() {
  static const std::map<std::string, std::map<std::string, Field>> s = {
      {"select_shape",
       {{"shape", {Type::string}},
        {"first_with_labels", {Type::strings}},
        {"without_labels", {Type::strings}}}},
      {"select_edge", {{"edge", {Type::refpair, true}}}},
      {"set_parameters",
       {{"values", {Type::numbers}},
        {"delta", {Type::numbers}},
        {"range_fraction", {Type::numbers}}}},
      {"gizmo",
       {{"translate", {Type::vec3}},
        {"rotate", {Type::rotate}},
        {"scale", {Type::number}},
        {"matrix", {Type::matrix4}}}},
      {"best_fit",
       {{"all_relations", {Type::boolean}},
        {"omega", {Type::number}},
        {"k", {Type::integer}},
        {"exclude_self", {Type::boolean}}}},
      {"copy_part",
       {{"part", {Type::ref, true}},
        {"to", {Type::ref, true}},
        {"translate", {Type::vec3}},
        {"rotate", {Type::rotate}},
        {"scale", {Type::number}},
        {"label", {Type::string}}}},
      {"relabel_part", {{"part", {Type::ref, true}}, {"label", {Type::string, true}}}},
      {"delete_edge", {{"edge", {Type::refpair}}}},
      {"delete_part", {{"part", {Type::ref, true}}}},
      {"exchange",
       {{"shape", {Type::string}},
        {"best_fit", {Type::integer}},
        {"donor_edge", {Type::integer}},
        {"replace_symmetric", {Type::boolean}},
        {"scale", {Type::string}}}},
      {"undo", {{"count", {Type::integer}}}},
      {"redo", {{"count", {Type::integer}}}},
      {"export", {{"path", {Type::string, true}}}},
  };
  return s;
}

bool is_ref(const json& v) {
  return (v.is_number_integer() && v.get<long>() >= 0) ||
         (v.is_string() && !v.get<std::string>().empty());
}

bool is_vec3(const json& v) {
  return v.is_array() && v.size() == 3 &&
         std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); });
}

std::string check_type(const json& v, Type t) {
  switch (t) {
    case Type::string:
      return v.is_string() ? "" : "must be a string";
    case Type::ref:
      return is_ref(v) ? "" : "must be a part index (>= 0), a label name or \"last\"";
    case Type::number:
      return v.is_number() && std::isfinite(v.get<double>()) ? "" : "must be a number";
    case Type::integer:
      return v.is_number_integer() ? "" : "must be an integer";
    case Type::boolean:
      return v.is_boolean() ? "" : "must be true or false";
    case Type::numbers:
      return v.is_array() && (v.size() == 1 || v.size() == 2) &&
                     std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); })
                 ? ""
                 : "must be an array of one or two numbers";
    case Type::vec3:
      return is_vec3(v) ? "" : "must be an array of three numbers";
    case Type::rotate:
      return v.is_object() && v.contains("axis") && is_vec3(v["axis"]) &&
                     ((v.contains("degrees") && v["degrees"].is_number()) ||
                      (v.contains("radians") && v["radians"].is_number())) &&
                     v.size() == 2
                 ? ""
                 : "must be {\"axis\": [x, y, z], \"degrees\": a} (or \"radians\")";
    case Type::refpair:
      if (v.is_string()) {
        const std::string s = v.get<std::string>();
        const auto c = s.find(':');
        return c != std::string::npos && c > 0 && c + 1 < s.size() ? ""
                                                                   : "must be \"P:Q\" or [P, Q]";
      }
      return v.is_array() && v.size() == 2 && is_ref(v[0]) && is_ref(v[1])
                 ? ""
                 : "must be \"P:Q\" or [P, Q]";
    case Type::matrix4:
      return v.is_array() && v.size() == 16 &&
                     std::all_of(v.begin(), v.end(),
                                 [](const json& x) {
                                   return x.is_number() && std::isfinite(x.get<double>());
                                 })
                 ? ""
                 : "must be an array of 16 numbers (a 4x4 matrix, column-major)";
    case Type::strings:
      return v.is_array() && !v.empty() &&
                     std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_string(); })
                 ? ""
                 : "must be a non-empty array of strings";
  }
  return "";
}

std::string ref_text(const json& v) {
  return v.is_string() ? v.get<std::string>() : std::to_string(v.get<long>());
}

std::pair<std::string, std::string> pair_refs(const json& v) {
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    const auto c = s.find(':');
    return {s.substr(0, c), s.substr(c + 1)};
  }
  return {ref_text(v[0]), ref_text(v[1])};
}

Eigen::VectorXd numbers(const json& v) {
  Eigen::VectorXd y(static_cast<Eigen::Index>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) y[static_cast<Eigen::Index>(i)] = v[i].get<double>();
  return y;
}

Eigen::Vector3d vec3(const json& v) {
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

Eigen::Matrix3d rotation(const json& args) {
  if (!args.contains("rotate")) return Eigen::Matrix3d::Identity();
  const json& r = args["rotate"];
  const double angle = r.contains("degrees") ? r["degrees"].get<double>() * std::numbers::pi / 180.0
                                             : r["radians"].get<double>();
  const Eigen::Vector3d axis = vec3(r["axis"]);
  if (!(axis.norm() > 0)) throw UsageError("rotate: the axis must not be zero");
  return axis_angle_rotation(axis, angle);
}

/// The similarity transform of a 4×4 column-major matrix (a viewer's gizmo, e.g. three.js
/// Matrix4.elements): the bottom row must be (0, 0, 0, 1) and the upper 3×3 block a positive
/// uniform scale times a rotation. Single-precision input is accepted: the rotation is the
/// nearest orthonormal matrix (polar decomposition), within a tolerance of 1e-4.
Similarity similarity_from_matrix(const json& m) {
  Eigen::Matrix4d M;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) M(r, c) = m[static_cast<size_t>(4 * c + r)].get<double>();
  const double tol = 1e-4;
  if ((M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > tol)
    throw UsageError("'matrix': the bottom row must be 0, 0, 0, 1 (elements 3, 7, 11, 15)");
  const Eigen::Matrix3d A = M.topLeftCorner<3, 3>();
  const double det = A.determinant();
  if (!(det > 0))
    throw UsageError("'matrix': the 3x3 part must be a rotation times a positive scale (det > 0)");
  const double scale = std::cbrt(det);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(A / scale, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Similarity T;
  T.scale = scale;
  T.rotation = svd.matrixU() * svd.matrixV().transpose();
  T.translation = M.topRightCorner<3, 1>();
  if ((A / scale - T.rotation).cwiseAbs().maxCoeff() > tol)
    throw UsageError("'matrix' is not a similarity (rotation, uniform scale, translation)");
  return T;
}

/// A single part from a reference: an index, "last" (the highest index) or a label name (the
/// lowest-index part with that label).
int resolve_part(const Session& s, const std::string& ref) {
  if (ref == "last") return s.shape().num_parts() - 1;
  return resolve_parts(s.shape(), s.collection(), ref).front();
}

std::string to_index_ref(const Session& s, const std::string& ref) {
  return ref == "last" ? std::to_string(s.shape().num_parts() - 1) : ref;
}

json edge_json(const Session& s) {
  const EdgeSelection& sel = *s.selection();
  const SessionShape& sh = s.shape();
  const int r = sh.edge_relation[static_cast<size_t>(sel.edge)];
  const Eigen::VectorXd& y = sh.parameters[static_cast<size_t>(sel.edge)];
  return {{"edge", sel.edge},
          {"moving", moving_part(sh.graph, sel)},
          {"anchor", anchor_part(sh.graph, sel)},
          {"relation", r >= 0 ? json(s.collection().relation_name(r)) : json(nullptr)},
          {"parameters", std::vector<double>(y.data(), y.data() + y.size())}};
}

/// A number, or null for NaN (JSON has no NaN).
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

/// A placed part's proportions (ExchangeQuality): its size against its anchor's, the donor's
/// and the replaced part's ratio, the collection's range for the relation, and s with its range.
json proportions_json(const ExchangeQuality& x) {
  return {{"size_ratio", x.size_ratio},
          {"donor_size_ratio", x.donor_size_ratio},
          {"replaced_size_ratio", x.replaced_size_ratio},
          {"size_ratio_range", {number_or_null(x.size_ratio_min), number_or_null(x.size_ratio_max)}},
          {"scale_feature", x.scale_feature},
          {"scale_feature_range",
           {number_or_null(x.scale_feature_min), number_or_null(x.scale_feature_max)}},
          {"out_of_proportion", x.out_of_proportion}};
}

json exchange_json(const ExchangeResult& r, const CollectionContext& ctx) {
  json q = json::array();
  for (const ExchangeQuality& x : r.quality)
    q.push_back({{"part", x.part},
                 {"anchor", x.anchor},
                 {"center_gap", x.center_gap},
                 {"normal_angle", x.normal_angle},
                 {"surface_gap", x.surface_gap},
                 {"same_side", x.same_side},
                 {"mirrored", x.mirrored},
                 {"scale", x.scale},
                 {"scale_mode", exchange_scale_name(x.scale_mode)},
                 {"proportions", proportions_json(x)}});
  return {{"donor", ctx.shapes[static_cast<size_t>(r.donor_shape)].name},
          {"donor_part", r.donor_part},
          {"donor_edge", r.donor_edge},
          {"replaced_parts", r.replaced_parts},
          {"new_parts", r.new_parts},
          {"quality", q},
          {"notices", r.notices}};
}

}  // namespace

const std::vector<std::string>& script_operations() {
  static const std::vector<std::string> ops{
      "select_shape", "select_edge",  "set_parameters", "gizmo",       "best_fit",
      "copy_part",    "relabel_part", "delete_edge",    "delete_part", "exchange",
      "undo",         "redo",         "export"};
  return ops;
}

Script parse_script(const std::string& text, const std::string& file) {
  json doc;
  JsonProblem problem;
  if (!try_parse_bounded_json(text, doc, problem))
    throw InputError(file, problem.line > 0 ? "line " + std::to_string(problem.line) : "",
                     "not valid JSON: " + problem.message);
  const json* steps = &doc;
  if (doc.is_object()) {
    for (auto it = doc.begin(); it != doc.end(); ++it)
      if (it.key() != "steps" && it.key() != "comment" && it.key() != "version")
        throw InputError(file, "",
                         "unknown top-level field '" + it.key() + "' (expected \"steps\")");
    if (!doc.contains("steps")) throw InputError(file, "", "missing \"steps\": [...]");
    steps = &doc["steps"];
  }
  if (!steps->is_array()) throw InputError(file, "", "\"steps\" must be an array of step objects");
  Script script;
  script.file = file;
  for (size_t i = 0; i < steps->size(); ++i)
    script.steps.push_back(parse_step((*steps)[i], static_cast<int>(i), file));
  return script;
}

ScriptStep parse_step(const json& st, int index, const std::string& file) {
  std::string known;
  for (const auto& op : script_operations()) known += (known.empty() ? "" : ", ") + op;
  const std::string where = "step " + std::to_string(index);
  if (!st.is_object() || !st.contains("op") || !st["op"].is_string())
    throw InputError(file, where, "a step must be an object with \"op\": NAME");
  const std::string op = st["op"].get<std::string>();
  const std::string element = where + " (" + op + ")";
  const auto it = schema().find(op);
  if (it == schema().end())
    throw InputError(file, element, "unknown operation '" + op + "' (known: " + known + ")");
  for (auto f = st.begin(); f != st.end(); ++f) {
    if (f.key() == "op" || f.key() == "comment") continue;
    const auto fi = it->second.find(f.key());
    if (fi == it->second.end())
      throw InputError(file, element, "unknown field '" + f.key() + "'");
    const std::string problem = check_type(f.value(), fi->second.type);
    if (!problem.empty()) throw InputError(file, element, "'" + f.key() + "' " + problem);
  }
  for (const auto& [name, field] : it->second)
    if (field.required && !st.contains(name))
      throw InputError(file, element, "missing '" + name + "'");
  auto count = [&](std::initializer_list<const char*> names) {
    int n = 0;
    for (const char* x : names) n += st.contains(x);
    return n;
  };
  if (op == "select_shape" && count({"shape", "first_with_labels"}) != 1)
    throw InputError(file, element, "give exactly one of 'shape' or 'first_with_labels'");
  if (op == "select_shape" && st.contains("without_labels") && !st.contains("first_with_labels"))
    throw InputError(file, element, "'without_labels' goes with 'first_with_labels'");
  if (op == "set_parameters" && count({"values", "delta", "range_fraction"}) != 1)
    throw InputError(file, element, "give exactly one of 'values', 'delta' or 'range_fraction'");
  if (op == "gizmo" && count({"translate", "rotate", "scale", "matrix"}) == 0)
    throw InputError(file, element,
                     "give at least one of 'translate', 'rotate', 'scale' (or 'matrix')");
  if (op == "gizmo" && st.contains("matrix") && count({"translate", "rotate", "scale"}) != 0)
    throw InputError(file, element, "give 'matrix' alone, not with 'translate', 'rotate', 'scale'");
  if (op == "exchange" && count({"shape", "best_fit"}) != 1)
    throw InputError(file, element, "give exactly one of 'shape' or 'best_fit' (a rank)");
  if ((op == "gizmo" || op == "copy_part") && st.contains("scale") &&
      !(st["scale"].get<double>() > 0))
    throw InputError(file, element, "'scale' must be > 0");
  if (op == "best_fit" && st.contains("k") && st["k"].get<long>() < 1)
    throw InputError(file, element, "'k' must be >= 1");
  if (op == "best_fit" && st.contains("omega") && !(st["omega"].get<double>() >= 0))
    throw InputError(file, element, "'omega' must be >= 0");
  if (op == "exchange" && st.contains("scale")) {
    const std::string m = st["scale"].get<std::string>();
    if (m != "auto" && m != "contact" && m != "anchor" && m != "none")
      throw InputError(file, element,
                       "'scale' must be \"auto\", \"contact\", \"anchor\" or \"none\"");
  }
  if (op == "exchange" && st.contains("best_fit") && st["best_fit"].get<long>() < 1)
    throw InputError(file, element, "'best_fit' is a rank >= 1");
  if (op == "export") {
    std::string ext = std::filesystem::path(st["path"].get<std::string>()).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext != ".obj" && ext != ".ply" && ext != ".glb")
      throw InputError(file, element, "'path' must end in .obj, .ply or .glb");
  }
  if ((op == "undo" || op == "redo") && st.contains("count") && st["count"].get<long>() < 1)
    throw InputError(file, element, "'count' must be >= 1");
  return {index, op, st};
}

Script load_script(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open the script");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_script(ss.str(), path.string());
}

ScriptRunner::ScriptRunner(Session& session, std::string file, std::filesystem::path base_dir)
    : session_(session), file_(std::move(file)), base_dir_(std::move(base_dir)) {}

StepReport ScriptRunner::run_step(const ScriptStep& step) {
  Session& s = session_;
  const CollectionContext& ctx = s.collection();
  const json& a = step.args;
  StepReport rep;
  rep.index = step.index;
  rep.op = step.op;
  try {
    if (step.op == "select_shape") {
      if (a.contains("shape")) {
        s.select_shape(a["shape"].get<std::string>());
      } else {
        std::vector<int> with, without;
        for (const auto& l : a["first_with_labels"])
          with.push_back(ctx.label_index(l.get<std::string>()));
        if (a.contains("without_labels"))
          for (const auto& l : a["without_labels"])
            without.push_back(ctx.label_index(l.get<std::string>()));
        int found = -1;
        for (int i = 0; i < ctx.num_shapes() && found < 0; ++i) {
          const std::vector<int> present =
              ctx.analysis.graphs[static_cast<size_t>(i)].labels_present();
          auto has = [&](int l) { return std::binary_search(present.begin(), present.end(), l); };
          if (std::all_of(with.begin(), with.end(), has) &&
              std::none_of(without.begin(), without.end(), has))
            found = i;
        }
        if (found < 0) throw UsageError("no shape of the collection has those labels");
        s.select_shape(found);
      }
      rep.result = {{"shape", s.shape().name},
                    {"parts", s.shape().num_parts()},
                    {"edges", s.shape().num_edges()}};
    } else if (step.op == "select_edge") {
      const auto [p, q] = pair_refs(a["edge"]);
      s.select_edge(to_index_ref(s, p), to_index_ref(s, q));
      rep.result = edge_json(s);
    } else if (step.op == "set_parameters") {
      if (!s.selection()) throw UsageError("no edge selected (select an edge first)");
      const SessionShape& sh = s.shape();
      const size_t e = static_cast<size_t>(s.selection()->edge);
      Eigen::VectorXd y;
      if (a.contains("values")) {
        y = numbers(a["values"]);
      } else if (a.contains("delta")) {
        y = numbers(a["delta"]);
        if (y.size() != sh.parameters[e].size())
          throw UsageError("'delta' has " + std::to_string(y.size()) +
                           " value(s), the edge has " + std::to_string(sh.parameters[e].size()) +
                           " parameter(s)");
        y += sh.parameters[e];
      } else {
        const Eigen::VectorXd f = numbers(a["range_fraction"]);
        const int r = sh.edge_relation[e];
        if (r < 0)
          throw UsageError("the selected edge's label pair does not occur in the collection");
        const Relation& rel = ctx.analysis.relations[static_cast<size_t>(r)];
        if (f.size() != rel.num_params)
          throw UsageError("'range_fraction' has " + std::to_string(f.size()) +
                           " value(s), relation " + ctx.relation_name(r) + " has " +
                           std::to_string(rel.num_params) + " parameter(s)");
        y = rel.score_min + f.cwiseProduct(rel.score_max - rel.score_min);
      }
      const ParameterEdit edit = s.set_parameters(y);
      rep.result = parameter_edit_to_json(edit);
      rep.notices = edit.notices;
    } else if (step.op == "gizmo") {
      if (!s.selection()) throw UsageError("no edge selected (select an edge first)");
      const int m = moving_part(s.shape().graph, *s.selection());
      const Obb& drawn = s.shape().display_obbs[static_cast<size_t>(m)];
      const Similarity T =
          a.contains("matrix")
              ? similarity_from_matrix(a["matrix"])
              : Similarity::about(
                    drawn.center, a.value("scale", 1.0), rotation(a),
                    a.contains("translate") ? vec3(a["translate"]) : Eigen::Vector3d::Zero());
      const ParameterEdit edit = s.apply_gizmo(T);
      rep.result = parameter_edit_to_json(edit);
      rep.notices = edit.notices;
    } else if (step.op == "best_fit") {
      BestFitOptions o;
      o.all_relations = a.value("all_relations", false);
      o.omega = a.value("omega", o.omega);
      o.k = a.value("k", o.k);
      o.exclude_shape = a.value("exclude_self", false) ? s.shape().origin_shape : -1;
      last_fits_ = s.best_fit_shapes(o);
      rep.result = shape_fits_to_json(last_fits_, ctx);
    } else if (step.op == "copy_part") {
      const int p = resolve_part(s, ref_text(a["part"]));
      const int q = resolve_part(s, ref_text(a["to"]));
      const Similarity T = transform_about_part(
          s.shape(), p, a.contains("translate") ? vec3(a["translate"]) : Eigen::Vector3d::Zero(),
          rotation(a), a.value("scale", 1.0));
      std::optional<int> label;
      if (a.contains("label")) label = ctx.label_index(a["label"].get<std::string>());
      const PartEdit edit = s.copy_part(p, q, T, label);
      rep.result = part_edit_to_json(edit);
      rep.notices = edit.notices;
    } else if (step.op == "relabel_part") {
      const PartEdit edit = s.relabel_part(resolve_part(s, ref_text(a["part"])),
                                           ctx.label_index(a["label"].get<std::string>()));
      rep.result = part_edit_to_json(edit);
      rep.notices = edit.notices;
    } else if (step.op == "delete_edge") {
      if (a.contains("edge")) {
        const auto [p, q] = pair_refs(a["edge"]);
        s.select_edge(to_index_ref(s, p), to_index_ref(s, q));
      }
      const PartEdit edit = s.delete_selected_edge();
      rep.result = part_edit_to_json(edit);
      rep.notices = edit.notices;
    } else if (step.op == "delete_part") {
      const PartEdit edit = s.delete_part(resolve_part(s, ref_text(a["part"])));
      rep.result = part_edit_to_json(edit);
      rep.notices = edit.notices;
    } else if (step.op == "exchange") {
      int donor;
      if (a.contains("shape")) {
        donor = ctx.shape_index(a["shape"].get<std::string>());
      } else {
        const long rank = a["best_fit"].get<long>();
        if (last_fits_.empty()) throw UsageError("'best_fit' needs an earlier best_fit step");
        if (rank > static_cast<long>(last_fits_.size()))
          throw UsageError("the last best_fit step found only " +
                           std::to_string(last_fits_.size()) + " shape(s)");
        donor = last_fits_[static_cast<size_t>(rank - 1)].shape;
      }
      ExchangeOptions o;
      o.donor_edge = a.value("donor_edge", -1);
      o.replace_symmetric = a.value("replace_symmetric", true);
      const std::string mode = a.value("scale", std::string("auto"));
      o.scale = mode == "contact"  ? ExchangeScale::contact_diameter
                : mode == "anchor" ? ExchangeScale::anchor_size
                : mode == "none"   ? ExchangeScale::none
                                   : ExchangeScale::automatic;
      const ExchangeResult r = exchange_part(s, donor, o);
      rep.result = exchange_json(r, ctx);
      rep.notices = r.notices;
    } else if (step.op == "undo" || step.op == "redo") {
      const long n = a.value("count", 1L);
      for (long i = 0; i < n; ++i)
        if (!(step.op == "undo" ? s.undo() : s.redo()))
          throw UsageError("nothing to " + step.op + " (" + std::to_string(i) + " of " +
                           std::to_string(n) + " done)");
      rep.result = {{"history_size", s.history_size()}};
    } else if (step.op == "export") {
      std::filesystem::path p = a["path"].get<std::string>();
      if (p.is_relative()) p = base_dir_ / p;
      exports_.emplace_back(p, s.shape());
      rep.result = {{"path", p.string()}};
    }
  } catch (const UsageError& e) {
    throw UsageError(file_ + ": step " + std::to_string(step.index) + " (" + step.op +
                     "): " + e.what());
  } catch (const InputError& e) {
    throw UsageError(file_ + ": step " + std::to_string(step.index) + " (" + step.op +
                     "): " + e.what());
  }
  return rep;
}

nlohmann::json step_report_to_json(const StepReport& r) {
  return {{"index", r.index}, {"op", r.op}, {"result", r.result}, {"notices", r.notices}};
}

ScriptRun run_script(Session& session, const Script& script,
                     const std::filesystem::path& base_dir) {
  ScriptRunner runner(session, script.file, base_dir);
  ScriptRun run;
  for (const ScriptStep& step : script.steps) run.steps.push_back(runner.run_step(step));
  run.exports = runner.take_exports();
  return run;
}

void write_exports(const ScriptRun& run, const CollectionContext& ctx) {
  for (const auto& [path, shape] : run.exports) export_session_shape(path, shape, ctx);
}

}  // namespace partsynth
