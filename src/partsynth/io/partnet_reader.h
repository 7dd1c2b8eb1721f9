#pragma once
/// PartNet import (Mo et al., "PartNet: a large-scale benchmark for fine-grained and hierarchical
/// part-level 3D object understanding"): one folder per annotation, a hierarchy of semantic parts
/// over per-piece meshes. docs/DATASETS.md shows the layout and the label names per category.
#include <filesystem>
#include <string>
#include <vector>

#include "partsynth/core/progress.h"
#include "partsynth/io/dataset_collection.h"
#include "partsynth/io/label_csv.h"

namespace partsynth {

struct PartNetOptions {
  /// Depth of the hierarchy the labels are taken from: 0 = the object, 1 = its children
  /// (chair_back, chair_seat, chair_base, chair_arm for chairs), ...
  int level = 1;
  /// Optional mapping of hierarchy paths (node names from the root joined by '/', e.g.
  /// "table/regular_table/tabletop") to label names, replacing `level`: a CSV "path,label", or
  /// one of PartNet's level files (stats/after_merging2_label_ids/Table-level-1.txt: lines
  /// "<id> <path> <kind>", the label being the path's last name). See read_partnet_mapping.
  std::filesystem::path mapping;
  /// Only annotations whose meta.json "model_cat" is this (case-insensitive, e.g. "Chair");
  /// empty = all. PartNet's data_v0 holds every category in one folder.
  std::string category;
};

/// One hierarchy node with the meshes of its leaf pieces.
struct PartNetLeaf {
  std::vector<std::string> path;  ///< node names from the root to this leaf
  int id = -1;                    ///< the node's "id"
  std::vector<std::string> objs;  ///< mesh names (objs/<name>.obj)
};

/// The leaves of a PartNet hierarchy file (result_after_merging.json or result.json): a JSON list
/// whose first element is the root node {"name", "text", "id", "objs", "children"}. Nodes
/// without children are leaves; every leaf needs at least one obj.
/// Throws InputError(file, "node <path>", problem) for a node that is not an object, lacks a
/// "name", has "objs" / "children" that are not arrays of strings / nodes, an obj name that is
/// not a plain file name, an obj claimed by two leaves, or a leaf without objs.
std::vector<PartNetLeaf> parse_partnet_hierarchy(std::string_view json_text,
                                                 const std::string& file);

/// Read a PartNet folder: DIR/<anno_id>/ with objs/*.obj, result_after_merging.json (else
/// result.json) and meta.json ({"model_cat", "model_id", "anno_id"}); DIR may also be one
/// annotation folder. Each leaf of the hierarchy becomes one component named by its path; its
/// label is the name of its ancestor at options.level (a leaf shallower than that keeps its own
/// name) or, with a mapping, the label of the longest mapped path that is a prefix of the
/// leaf's path (leaves no row covers stay unlabeled). Shape names are the anno ids (meta.json,
/// else the folder name), sorted as shape_name_less; meta rows "shape/<anno>/shapenet_model_id"
/// and "shape/<anno>/partnet_category". Family: the category when all shapes share it, else the
/// folder name. With options.category only that category's annotations are read (an error when
/// none is). Ticks `progress` once per annotation folder.
/// Throws InputError naming the file and element for a missing obj named in the hierarchy
/// ("node chair/chair_back/back_surface: objs/new-3.obj: cannot open file ..."), a level deeper
/// than every leaf of a shape ("no part at depth 4: the hierarchy is 3 levels deep"), a bad
/// mapping CSV, bad meta.json, any bad obj, and a folder without annotations.
DatasetCollection read_partnet(const std::filesystem::path& dir, const PartNetOptions& options,
                               Progress* progress = nullptr);

/// Read a PartNet path mapping: a CSV whose header is "path,label" (read_name_map_csv), else a
/// PartNet level file, each non-blank line "<id> <path> [<kind>]" mapping the path to its last
/// name (several paths may give one label: table/regular_table/tabletop and
/// table/game_table/pool_table/tabletop are both "tabletop").
/// Throws InputError(file, "line N", problem) for a line of neither form.
NameMapTable read_partnet_mapping(const std::filesystem::path& file);

/// The annotation folders read_partnet would read, in its order (for progress counts).
std::vector<std::filesystem::path> list_partnet(const std::filesystem::path& dir);

}  // namespace partsynth
