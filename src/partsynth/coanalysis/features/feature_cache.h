#pragma once
/// Byte encoding of per-shape features for the database's result cache (stage "features"; the
/// thesis's feature export/import, §4.2.1).
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "partsynth/coanalysis/features/face_features.h"

namespace partsynth {

/// Names, categories, values (doubles) and SC histograms (floats), little-endian.
std::string encode_face_features(const FaceFeatures& f);
/// Inverse of encode_face_features; nullopt for anything malformed.
std::optional<FaceFeatures> decode_face_features(std::string_view bytes);

/// A k by d matrix of doubles; and its inverse (nullopt when malformed).
std::string encode_matrix(const Eigen::MatrixXd& M);
std::optional<Eigen::MatrixXd> decode_matrix(std::string_view bytes);

}  // namespace partsynth
