#pragma once
/// The options of the co-analysis and the analysis from Python keyword arguments — the names of
/// Database.coanalyze / Database.analyze, which are the CLI's options — over the C++ options
/// structs' defaults. The per-shape functions run on Dask workers take the same options as a
/// dict (docs/SCALE.md), so a worker computes exactly what the client's stage expects.
#include <map>
#include <optional>
#include <string>

#include <pybind11/pybind11.h>

#include "partsynth/coanalysis/coanalyze.h"
#include "partsynth/param/collection_analysis.h"

namespace partsynth::python {

/// Feature options with `weights` laid over `defaults` and the up axis ("y", "-z", …).
FeatureOptions feature_options(const std::optional<std::map<std::string, double>>& weights,
                               const std::map<std::string, double>& defaults,
                               const std::string& up);

/// CoanalysisOptions from {segment, segments, cluster, clusters (a count or "auto"),
/// refine, smoothness, iterations, weights, up, keep_names}; a missing or None
/// entry keeps the default. @throws UsageError for an unknown name or a bad value.
CoanalysisOptions coanalysis_options(const pybind11::dict& options);

/// AnalysisOptions from {up, gap, min_variance, raw, symmetry}; a missing or None entry keeps
/// the default. @throws UsageError for an unknown name or a bad value.
AnalysisOptions analysis_options(const pybind11::dict& options);

}  // namespace partsynth::python
