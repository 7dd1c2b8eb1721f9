#pragma once
/// ShapeNetCore import (Chang et al., "ShapeNet: an information-rich 3D model repository"):
/// folders <synset id>/<model id>/ holding model.obj (v1) or models/model_normalized.obj (v2),
/// found recursively. docs/DATASETS.md shows the layouts.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "partsynth/core/progress.h"
#include "partsynth/io/collection_reader.h"
#include "partsynth/io/dataset_collection.h"

namespace partsynth {

/// One ShapeNetCore model.
struct ShapeNetModel {
  std::filesystem::path mesh;  ///< its .obj
  std::string synset;          ///< taxonomy id of its category folder, e.g. "03001627"
  std::string model;           ///< model id (the model folder's name)
  std::string name;            ///< shape name: the model id, "<synset>_<model id>" when the
                               ///< same model id occurs in several synsets
};

/// Every model under `dir` (the ShapeNetCore root, one synset folder or one model folder),
/// searched recursively (at most 6 folder levels, symbolic links to folders not followed):
/// each file .../<model>/models/model_normalized.obj (v2) or .../<model>/model.obj (v1); the
/// synset is the model folder's parent folder name. When `taxonomy` is not empty only models
/// of those synsets are kept. Sorted by (synset, model id).
/// Throws InputError(dir, "", problem) when nothing is found ("no ShapeNetCore models ..."), and
/// when a taxonomy id of the filter has no model ("taxonomy id 02691156: no models under ...").
std::vector<ShapeNetModel> list_shapenet(const std::filesystem::path& dir,
                                         const std::set<std::string>& taxonomy = {});

/// Read the models list_shapenet finds: each OBJ through read_obj (groups, else materials, as
/// components; labels only with options.labels_from = material). Family: the category name
/// from the root's taxonomy.json when all models share one synset and the file names it, else
/// the synset id, else (several synsets) the folder name. Meta rows
/// "shape/<name>/shapenet_synset" (and "shapenet_model_id" when the name is not the model id).
/// Throws what list_shapenet and read_collection throw.
DatasetCollection read_shapenet(const std::filesystem::path& dir,
                                const std::set<std::string>& taxonomy, const ImportOptions& options,
                                Progress* progress = nullptr);

/// The category name taxonomy.json (ShapeNetCore v2's root, a list of {"synsetId", "name"})
/// gives `synset` ("chair" for "chair,seat" — the first name), or "" when there is no such
/// file or entry.
std::string shapenet_category_name(const std::filesystem::path& root, const std::string& synset);

}  // namespace partsynth
