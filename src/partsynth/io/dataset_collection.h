#pragma once
/// What the dataset importers (PartNet, ShapeNetCore, ShapeNet-Part) return: the collection,
/// database metadata rows to keep what a Shape has no field for (the ShapeNet model id of a
/// PartNet annotation, a model's synset), and figures for the import report.
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "partsynth/core/collection.h"

namespace partsynth {

struct DatasetCollection {
  Collection collection;
  /// Database meta rows, keys "shape/<shape name>/<field>" (docs/FORMATS.md "meta keys").
  std::map<std::string, std::string> meta;
  /// Figures of the import (e.g. the fraction of faces with an ambiguous label transfer).
  nlohmann::json report = nlohmann::json::object();
};

/// The meta key of `field` of shape `shape`: "shape/<shape>/<field>".
inline std::string shape_meta_key(const std::string& shape, const std::string& field) {
  return "shape/" + shape + "/" + field;
}

}  // namespace partsynth
