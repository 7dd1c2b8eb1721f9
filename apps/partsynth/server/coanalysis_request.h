#pragma once
/// The body of a co-analysis job request (docs/API.md "Co-analysis"): POST /api/jobs
/// {"kind": "coanalyze", "segment", "segments", "cluster", "clusters",
/// "refine", "weights"} checked field by field into the options of the co-analysis stage
/// (thesis §4.2, CoanalysisOptions), so that a bad request is refused before a job starts.
#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "partsynth/coanalysis/coanalyze.h"

namespace partsynth::server {

/// The options of a coanalyze job from its request body (every field optional, defaults as
/// CoanalysisOptions; the given weights replace the default weights feature by feature; `up`
/// is the server's --up axis).
/// @throws HttpError 400 naming the field: unknown field, wrong type, unknown segmentation or
///         clustering algorithm, a count out of range, an unknown feature, a weight < 0, or
///         every feature at weight 0.
CoanalysisOptions parse_coanalysis_request(const nlohmann::json& body, const Eigen::Vector3d& up);

/// Feature weights {"agd": 1, …} (known feature names, finite numbers >= 0), as given.
/// @throws HttpError 400 naming `field` and the feature.
std::map<std::string, double> parse_feature_weights(const nlohmann::json& weights,
                                                    const std::string& field = "weights");

}  // namespace partsynth::server
