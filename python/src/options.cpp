#include "options.h"

#include <set>

#include <pybind11/stl.h>

#include "partsynth/core/error.h"
#include "partsynth/core/up_axis.h"

namespace partsynth::python {
namespace {

namespace py = pybind11;

/// Every key of `options` is one of `known` (else UsageError listing them).
void check_names(const py::dict& options, const std::set<std::string>& known,
                 const std::string& what) {
  for (const auto& [k, v] : options) {
    const std::string name = py::str(k);
    if (known.count(name)) continue;
    std::string list;
    for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
    throw UsageError(what + " options: unknown option '" + name + "' (expected " + list + ")");
  }
}

/// options[name] converted to T, or nullopt when missing or None.
template <class T>
std::optional<T> get(const py::dict& options, const char* name) {
  if (!options.contains(name) || options[name].is_none()) return std::nullopt;
  try {
    return options[name].cast<T>();
  } catch (const py::cast_error&) {
    throw UsageError(std::string(name) + ": unexpected value " +
                     std::string(py::str(py::repr(options[name]))));
  }
}

}  // namespace

FeatureOptions feature_options(const std::optional<std::map<std::string, double>>& weights,
                               const std::map<std::string, double>& defaults,
                               const std::string& up) {
  FeatureOptions o;
  o.weights = defaults;
  if (weights)
    for (const auto& [k, v] : *weights) o.weights[k] = v;
  o.up = parse_up_axis(up);
  return o;
}

CoanalysisOptions coanalysis_options(const py::dict& options) {
  check_names(options,
              {"segment", "segments", "cluster", "clusters", "refine", "smoothness", "iterations",
               "weights", "up", "keep_names"},
              "coanalysis");
  CoanalysisOptions o;
  if (const auto v = get<std::string>(options, "segment")) o.segmentation = *v;
  if (const auto v = get<int>(options, "segments")) o.segments = *v;
  if (const auto v = get<std::string>(options, "cluster")) o.clustering = *v;
  if (options.contains("clusters") && !options["clusters"].is_none()) {
    const py::object c = options["clusters"];
    if (py::isinstance<py::str>(c)) {
      if (c.cast<std::string>() != "auto")
        throw UsageError("clusters: expected a count >= 1 or 'auto', got '" +
                         c.cast<std::string>() + "'");
      o.auto_clusters = true;
    } else {
      const int k = *get<int>(options, "clusters");
      if (k < 1)
        throw UsageError("clusters: expected a count >= 1 or 'auto', got '" + std::to_string(k) +
                         "'");
      o.clusters = k;
    }
  }
  if (const auto v = get<bool>(options, "refine")) o.refine = *v;
  if (const auto v = get<double>(options, "smoothness")) o.refinement.smoothness.smoothness = *v;
  if (const auto v = get<int>(options, "iterations")) o.refinement.iterations = *v;
  const std::string up = get<std::string>(options, "up").value_or("y");
  o.features.weights = feature_options(get<std::map<std::string, double>>(options, "weights"),
                                       coanalysis_feature_weights(), up)
                           .weights;
  o.features.up = parse_up_axis(up);
  if (const auto v = get<bool>(options, "keep_names")) o.keep_names = *v;
  return o;
}

AnalysisOptions analysis_options(const py::dict& options) {
  check_names(options, {"up", "gap", "min_variance", "raw", "symmetry"}, "analysis");
  AnalysisOptions o;
  o.features.up = parse_up_axis(get<std::string>(options, "up").value_or("y"));
  if (const auto v = get<bool>(options, "raw")) o.relations.standardized = !*v;
  if (const auto v = get<double>(options, "gap")) o.graph.gap_fraction = *v;
  if (const auto v = get<bool>(options, "symmetry")) o.graph.detect_symmetry = *v;
  if (const auto v = get<double>(options, "min_variance")) o.relations.min_variance = *v;
  if (!(o.graph.gap_fraction >= 0 && o.graph.gap_fraction <= 0.5))
    throw UsageError("gap must be in [0, 0.5]");
  if (!(o.relations.min_variance >= 0)) throw UsageError("min_variance must be >= 0");
  return o;
}

}  // namespace partsynth::python
