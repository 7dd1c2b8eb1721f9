#pragma once
/// Writing a whole collection as a folder that `import` reads back to an equal collection, and
/// that COSEG / Princeton Segmentation Benchmark tools read as meshes with .seg files
/// (docs/FORMATS.md "Collection folders written by export --all").
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "partsynth/core/collection.h"
#include "partsynth/core/progress.h"
#include "partsynth/io/write_glb.h"

namespace partsynth {

/// The mesh format of every shape of a written collection.
enum class MeshFormat { off, obj, ply, glb };

/// "off", "obj", "ply" or "glb"; throws UsageError for anything else.
MeshFormat parse_mesh_format(std::string_view text);

/// The file extension of `format`, with the dot (".off").
std::string mesh_extension(MeshFormat format);

struct CollectionWriteOptions {
  MeshFormat format = MeshFormat::ply;
  /// Replace `dir` when it exists (else that is a UsageError).
  bool force = false;
  /// The manifest's "generator" value.
  std::string generator = "partsynth export";
  /// For GLB: the scene extras of each shape's file (e.g. provenance), given the shape.
  std::function<nlohmann::json(const Shape&)> glb_scene_extras;
};

/// Write every shape of `collection` into the new folder `dir`:
///   dir/shapes/<file>.<ext>   the mesh (OBJ also writes <file>.mtl beside it);
///   dir/gt/<file>.seg         one label index per face (-1 = unlabeled), COSEG / PSB layout;
///   dir/components/<file>.seg per-face component ids (OFF only: OFF has no groups);
///   dir/labels.csv            "shape,label,name": every label each shape uses;
///   dir/manifest.json         family, labels with colours, label_names_csv, and per shape its
///                             name, mesh, labels (and components, component_names for OFF).
/// <file> is the shape name when it is a safe file name (no '/', '\\', not starting with '.',
/// at most 200 bytes), else "shape_<index>"; the manifest keeps the real name. Everything is
/// written into a hidden sibling folder first and renamed to `dir` when complete, so a failure
/// leaves no partial folder. Ticks `progress` once per shape.
/// Throws UsageError when `dir` exists (without force) or its parent folder does not, or when a
/// shape cannot be written (check_writable); InputError on I/O failure.
void write_collection(const std::filesystem::path& dir, const Collection& collection,
                      const CollectionWriteOptions& options, Progress* progress = nullptr);

/// A CSV field, double-quoted (quotes doubled) when it holds a comma, a quote or outer blanks.
std::string csv_field(std::string_view text);

}  // namespace partsynth
