// Tested by tests/synth/synth_script_test.cpp (every step kind replayed).
#include "partsynth/synth/script_steps.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <optional>

#include "partsynth/core/error.h"
#include "partsynth/explore/copy_part.h"
#include "partsynth/explore/explore_json.h"
#include "partsynth/synth/exchange_part.h"

namespace partsynth {
namespace {

using nlohmann::json;

/// How many of `names` the step has.
int count_present(const json& step, std::initializer_list<const char*> names) {
  int n = 0;
  for (const char* x : names) n += step.contains(x);
  return n;
}

std::string no_rules(const json&) { return ""; }

/// A single part from a reference: an index, "last" (the highest index) or a label name (the
/// lowest-index part with that label).
int resolve_part(const Session& s, const std::string& ref) {
  if (ref == "last") return s.shape().num_parts() - 1;
  return resolve_parts(s.shape(), s.collection(), ref).front();
}

std::string to_index_ref(const Session& s, const std::string& ref) {
  return ref == "last" ? std::to_string(s.shape().num_parts() - 1) : ref;
}

void select_edge_of(Session& s, const json& refpair) {
  const auto [p, q] = ref_pair(refpair);
  s.select_edge(to_index_ref(s, p), to_index_ref(s, q));
}

void report_edit(StepReport& report, const ParameterEdit& edit) {
  report.result = parameter_edit_to_json(edit);
  report.notices = edit.notices;
}

void report_edit(StepReport& report, const PartEdit& edit) {
  report.result = part_edit_to_json(edit);
  report.notices = edit.notices;
}

std::vector<int> label_indices(const CollectionContext& ctx, const json& names) {
  std::vector<int> out;
  for (const auto& l : names) out.push_back(ctx.label_index(l.get<std::string>()));
  return out;
}

// select_shape: by name, or the first shape with (and without) some labels.

const StepFields k_select_shape_fields{{"shape", {FieldType::string}},
                                       {"first_with_labels", {FieldType::strings}},
                                       {"without_labels", {FieldType::strings}}};

std::string check_select_shape(const json& st) {
  if (count_present(st, {"shape", "first_with_labels"}) != 1)
    return "give exactly one of 'shape' or 'first_with_labels'";
  if (st.contains("without_labels") && !st.contains("first_with_labels"))
    return "'without_labels' goes with 'first_with_labels'";
  return "";
}

void run_select_shape(StepState& state, const json& a, StepReport& rep) {
  Session& s = state.session;
  if (a.contains("shape")) {
    s.select_shape(a["shape"].get<std::string>());
  } else {
    const CollectionContext& ctx = s.collection();
    const std::optional<int> found = ctx.first_shape_with_labels(
        label_indices(ctx, a["first_with_labels"]), a.contains("without_labels")
                                                        ? label_indices(ctx, a["without_labels"])
                                                        : std::vector<int>{});
    if (!found) throw UsageError("no shape of the collection has those labels");
    s.select_shape(*found);
  }
  rep.result = {{"shape", s.shape().name},
                {"parts", s.shape().num_parts()},
                {"edges", s.shape().num_edges()}};
}

// select_edge: the adjacency edge whose parameters later steps edit.

const StepFields k_select_edge_fields{{"edge", {FieldType::refpair, true}}};

void run_select_edge(StepState& state, const json& a, StepReport& rep) {
  Session& s = state.session;
  select_edge_of(s, a["edge"]);
  const EdgeSelection& sel = *s.selection();
  const SessionShape& sh = s.shape();
  const int r = sh.edge_relation[static_cast<size_t>(sel.edge)];
  const Eigen::VectorXd& y = sh.parameters[static_cast<size_t>(sel.edge)];
  rep.result = {{"edge", sel.edge},
                {"moving", moving_part(sh.graph, sel)},
                {"anchor", anchor_part(sh.graph, sel)},
                {"relation", r >= 0 ? json(s.collection().relation_name(r)) : json(nullptr)},
                {"parameters", std::vector<double>(y.data(), y.data() + y.size())}};
}

// set_parameters: the selected edge's parameters as values, a change, or range fractions.

const StepFields k_set_parameters_fields{{"values", {FieldType::numbers}},
                                         {"delta", {FieldType::numbers}},
                                         {"range_fraction", {FieldType::numbers}}};

std::string check_set_parameters(const json& st) {
  return count_present(st, {"values", "delta", "range_fraction"}) != 1
             ? "give exactly one of 'values', 'delta' or 'range_fraction'"
             : "";
}

void run_set_parameters(StepState& state, const json& a, StepReport& rep) {
  Session& s = state.session;
  if (!s.selection()) throw UsageError("no edge selected (select an edge first)");
  const SessionShape& sh = s.shape();
  const size_t e = static_cast<size_t>(s.selection()->edge);
  Eigen::VectorXd y;
  if (a.contains("values")) {
    y = numbers_value(a["values"]);
  } else if (a.contains("delta")) {
    y = numbers_value(a["delta"]);
    if (y.size() != sh.parameters[e].size())
      throw UsageError("'delta' has " + std::to_string(y.size()) + " value(s), the edge has " +
                       std::to_string(sh.parameters[e].size()) + " parameter(s)");
    y += sh.parameters[e];
  } else {
    const Eigen::VectorXd f = numbers_value(a["range_fraction"]);
    const int r = sh.edge_relation[e];
    if (r < 0) throw UsageError("the selected edge's label pair does not occur in the collection");
    const Relation& rel = s.collection().analysis.relations[static_cast<size_t>(r)];
    if (f.size() != rel.num_params)
      throw UsageError("'range_fraction' has " + std::to_string(f.size()) + " value(s), relation " +
                       s.collection().relation_name(r) + " has " + std::to_string(rel.num_params) +
                       " parameter(s)");
    y = rel.score_at_fraction(f);
  }
  report_edit(rep, s.set_parameters(y));
}

// gizmo: move the selected edge's moving part by a similarity; parameters follow.

const StepFields k_gizmo_fields{{"translate", {FieldType::vec3}},
                                {"rotate", {FieldType::rotate}},
                                {"scale", {FieldType::number}},
                                {"matrix", {FieldType::matrix4}}};

std::string check_gizmo(const json& st) {
  if (count_present(st, {"translate", "rotate", "scale", "matrix"}) == 0)
    return "give at least one of 'translate', 'rotate', 'scale' (or 'matrix')";
  if (st.contains("matrix") && count_present(st, {"translate", "rotate", "scale"}) != 0)
    return "give 'matrix' alone, not with 'translate', 'rotate', 'scale'";
  if (st.contains("scale") && !(st["scale"].get<double>() > 0)) return "'scale' must be > 0";
  return "";
}

void run_gizmo(StepState& state, const json& a, StepReport& rep) {
  Session& s = state.session;
  if (!s.selection()) throw UsageError("no edge selected (select an edge first)");
  const int m = moving_part(s.shape().graph, *s.selection());
  const Obb& drawn = s.shape().display_obbs[static_cast<size_t>(m)];
  const Similarity T = a.contains("matrix")
                           ? similarity_from_matrix(matrix4_value(a["matrix"]))
                           : Similarity::about(drawn.center, a.value("scale", 1.0), rotate_value(a),
                                               a.contains("translate") ? vec3_value(a["translate"])
                                                                       : Eigen::Vector3d::Zero());
  report_edit(rep, s.apply_gizmo(T));
}

// best_fit: rank the collection's shapes by fit to the current parameters (eq. 4.11–4.13).

const StepFields k_best_fit_fields{{"all_relations", {FieldType::boolean}},
                                   {"omega", {FieldType::number}},
                                   {"k", {FieldType::integer}},
                                   {"exclude_self", {FieldType::boolean}}};

std::string check_best_fit(const json& st) {
  if (st.contains("k") && st["k"].get<long>() < 1) return "'k' must be >= 1";
  if (st.contains("omega") && !(st["omega"].get<double>() >= 0)) return "'omega' must be >= 0";
  return "";
}

void run_best_fit(StepState& state, const json& a, StepReport& rep) {
  Session& s = state.session;
  BestFitOptions o;
  o.all_relations = a.value("all_relations", false);
  o.omega = a.value("omega", o.omega);
  o.k = a.value("k", o.k);
  o.exclude_shape = a.value("exclude_self", false) ? s.shape().origin_shape : -1;
  state.last_fits = s.best_fit_shapes(o);
  rep.result = shape_fits_to_json(state.last_fits, s.collection());
}

// copy_part: a copy of a part, attached to another part (thesis §4.4.2).

const StepFields k_copy_part_fields{
    {"part", {FieldType::ref, true}}, {"to", {FieldType::ref, true}},
    {"translate", {FieldType::vec3}}, {"rotate", {FieldType::rotate}},
    {"scale", {FieldType::number}},   {"label", {FieldType::string}}};

std::string check_copy_part(const json& st) {
  return st.contains("scale") && !(st["scale"].get<double>() > 0) ? "'scale' must be > 0" : "";
}

void run_copy_part(StepState& state, const json& a, StepReport& rep) {
  Session& s = state.session;
  const int p = resolve_part(s, ref_text(a["part"]));
  const int q = resolve_part(s, ref_text(a["to"]));
  const Similarity T = transform_about_part(
      s.shape(), p, a.contains("translate") ? vec3_value(a["translate"]) : Eigen::Vector3d::Zero(),
      rotate_value(a), a.value("scale", 1.0));
  std::optional<int> label;
  if (a.contains("label")) label = s.collection().label_index(a["label"].get<std::string>());
  report_edit(rep, s.copy_part(p, q, T, label));
}

// relabel_part: give a copied part another label.

const StepFields k_relabel_part_fields{{"part", {FieldType::ref, true}},
                                       {"label", {FieldType::string, true}}};

void run_relabel_part(StepState& state, const json& a, StepReport& rep) {
  Session& s = state.session;
  report_edit(rep, s.relabel_part(resolve_part(s, ref_text(a["part"])),
                                  s.collection().label_index(a["label"].get<std::string>())));
}

// delete_edge: remove the moving side of an edge (the given one or the selected one).

const StepFields k_delete_edge_fields{{"edge", {FieldType::refpair}}};

void run_delete_edge(StepState& state, const json& a, StepReport& rep) {
  Session& s = state.session;
  if (a.contains("edge")) select_edge_of(s, a["edge"]);
  report_edit(rep, s.delete_selected_edge());
}

// delete_part: remove one part.

const StepFields k_delete_part_fields{{"part", {FieldType::ref, true}}};

void run_delete_part(StepState& state, const json& a, StepReport& rep) {
  Session& s = state.session;
  report_edit(rep, s.delete_part(resolve_part(s, ref_text(a["part"]))));
}

// exchange: replace the moving part of the selected edge by a donor's (thesis §4.5).

const StepFields k_exchange_fields{{"shape", {FieldType::string}},
                                   {"best_fit", {FieldType::integer}},
                                   {"donor_edge", {FieldType::integer}},
                                   {"replace_symmetric", {FieldType::boolean}},
                                   {"scale", {FieldType::string}}};

std::string check_exchange(const json& st) {
  if (count_present(st, {"shape", "best_fit"}) != 1)
    return "give exactly one of 'shape' or 'best_fit' (a rank)";
  if (st.contains("scale") && !parse_exchange_scale(st["scale"].get<std::string>()))
    return "'scale' must be \"auto\", \"contact\", \"anchor\" or \"none\"";
  if (st.contains("best_fit") && st["best_fit"].get<long>() < 1) return "'best_fit' is a rank >= 1";
  return "";
}

/// A number, or null for NaN (JSON has no NaN).
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

/// A placed part's proportions (ExchangeQuality): its size against its anchor's, the donor's
/// and the replaced part's ratio, the collection's range for the relation, and s with its range.
json proportions_json(const ExchangeQuality& x) {
  return {
      {"size_ratio", x.size_ratio},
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

void run_exchange(StepState& state, const json& a, StepReport& rep) {
  Session& s = state.session;
  int donor;
  if (a.contains("shape")) {
    donor = s.collection().shape_index(a["shape"].get<std::string>());
  } else {
    const long rank = a["best_fit"].get<long>();
    if (state.last_fits.empty()) throw UsageError("'best_fit' needs an earlier best_fit step");
    if (rank > static_cast<long>(state.last_fits.size()))
      throw UsageError("the last best_fit step found only " +
                       std::to_string(state.last_fits.size()) + " shape(s)");
    donor = state.last_fits[static_cast<size_t>(rank - 1)].shape;
  }
  ExchangeOptions o;
  o.donor_edge = a.value("donor_edge", -1);
  o.replace_symmetric = a.value("replace_symmetric", true);
  if (a.contains("scale")) o.scale = *parse_exchange_scale(a["scale"].get<std::string>());
  const ExchangeResult r = exchange_part(s, donor, o);
  rep.result = exchange_json(r, s.collection());
  rep.notices = r.notices;
}

// undo, redo: step back or forward through the session's history.

const StepFields k_history_fields{{"count", {FieldType::integer}}};

std::string check_history(const json& st) {
  return st.contains("count") && st["count"].get<long>() < 1 ? "'count' must be >= 1" : "";
}

void move_in_history(StepState& state, const json& a, StepReport& rep, bool back) {
  Session& s = state.session;
  const long n = a.value("count", 1L);
  for (long i = 0; i < n; ++i)
    if (!(back ? s.undo() : s.redo()))
      throw UsageError(std::string("nothing to ") + (back ? "undo" : "redo") + " (" +
                       std::to_string(i) + " of " + std::to_string(n) + " done)");
  rep.result = {{"history_size", s.history_size()}};
}

void run_undo(StepState& state, const json& a, StepReport& rep) {
  move_in_history(state, a, rep, true);
}

void run_redo(StepState& state, const json& a, StepReport& rep) {
  move_in_history(state, a, rep, false);
}

// export: the shape of this moment goes to a file (written by write_exports).

const StepFields k_export_fields{{"path", {FieldType::string, true}}};

std::string check_export(const json& st) {
  std::string ext = std::filesystem::path(st["path"].get<std::string>()).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext != ".obj" && ext != ".ply" && ext != ".glb" ? "'path' must end in .obj, .ply or .glb"
                                                         : "";
}

void run_export(StepState& state, const json& a, StepReport& rep) {
  std::filesystem::path p = a["path"].get<std::string>();
  if (p.is_relative()) p = state.base_dir / p;
  state.exports.emplace_back(p, state.session.shape());
  rep.result = {{"path", p.string()}};
}

}  // namespace

const std::vector<StepKind>& step_kinds() {
  static const std::vector<StepKind> kinds{
      {"select_shape", k_select_shape_fields, check_select_shape, run_select_shape},
      {"select_edge", k_select_edge_fields, no_rules, run_select_edge},
      {"set_parameters", k_set_parameters_fields, check_set_parameters, run_set_parameters},
      {"gizmo", k_gizmo_fields, check_gizmo, run_gizmo},
      {"best_fit", k_best_fit_fields, check_best_fit, run_best_fit},
      {"copy_part", k_copy_part_fields, check_copy_part, run_copy_part},
      {"relabel_part", k_relabel_part_fields, no_rules, run_relabel_part},
      {"delete_edge", k_delete_edge_fields, no_rules, run_delete_edge},
      {"delete_part", k_delete_part_fields, no_rules, run_delete_part},
      {"exchange", k_exchange_fields, check_exchange, run_exchange},
      {"undo", k_history_fields, check_history, run_undo},
      {"redo", k_history_fields, check_history, run_redo},
      {"export", k_export_fields, check_export, run_export},
  };
  return kinds;
}

const StepKind* find_step_kind(const std::string& op) {
  for (const StepKind& k : step_kinds())
    if (k.op == op) return &k;
  return nullptr;
}

}  // namespace partsynth
