#pragma once
/// Importing a collection of labeled shapes from a folder or a JSON manifest.
///
/// Folder layouts (mesh files: .off .obj .ply .glb .gltf, any case); a folder that holds a
/// "manifest.json" is read through that manifest instead:
///   DIR/shapes/<n>.<ext> with labels DIR/gt/<n>.seg (or DIR/shapes/<n>.seg), or
///   DIR/<n>.<ext> with labels DIR/<n>.seg side by side.
/// A mesh without .seg keeps the labels stored in the mesh file, if any.
///
/// Manifest (a .json file; paths relative to the manifest's folder; see docs/FORMATS.md):
///   {"family": "chairs",                                   // optional, default: folder name
///    "labels": [{"name": "seat", "color": [r, g, b]}, ...], // optional; colors in [0,1] optional
///    "label_names_csv": "labels.csv",                       // optional, like ImportOptions
///    "shapes": [{"name": "1", "mesh": "shapes/1.obj", "labels": "gt/1.seg",
///                "components": "components/1.seg", "component_names": ["seat", ...]}, ...]}
///   "name" defaults to the mesh file's stem, "labels" (a .seg file) is optional, so are
///   "components" (a .seg-style file of per-face component ids, for formats without groups such
///   as OFF) and "component_names".
///
/// Raw label r of a shape gets its name from, in this order: the CSV row (shape, r) when a CSV
/// is given (a missing row is an error); for labels stored in the mesh file, the name the file
/// records (MeshFile::raw_label_names); the manifest's labels[r] (0-based; r beyond the list is
/// an error); else the number itself ("1", "2", ...). Names are added to the collection's
/// LabelSet in shape order, raw labels ascending; manifest labels come first, in their order.
/// Raw label -1 stays unlabeled.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "partsynth/core/collection.h"
#include "partsynth/core/progress.h"
#include "partsynth/core/shape_stream.h"
#include "partsynth/io/labels_from.h"

namespace partsynth {

struct ImportOptions {
  /// Optional CSV "shape,label,name" (header line required) naming every raw label of every
  /// shape; overrides the manifest's "label_names_csv".
  std::filesystem::path label_names_csv;
  /// Take the labels from the meshes' colours or materials instead of their .seg files or the
  /// labels the files store (take_labels_from).
  LabelSource labels_from = LabelSource::file;
};

/// One shape of a collection folder or manifest.
struct CollectionEntry {
  std::filesystem::path mesh;
  std::filesystem::path labels;      ///< .seg file, empty when none
  std::string name;                  ///< unique shape name (file stem, or the manifest's "name")
  std::filesystem::path components;  ///< per-face component ids (.seg layout), empty when none
  std::vector<std::string> component_names;  ///< replaces the file's names when non-empty
};

/// What a collection folder or manifest describes, before any mesh is read.
struct CollectionSource {
  std::vector<CollectionEntry> entries;
  std::string family;        ///< the manifest's "family", else the folder name
  LabelSet manifest_labels;  ///< the manifest's "labels", in order
  bool has_manifest_labels = false;
  std::filesystem::path csv;  ///< the manifest's "label_names_csv" (resolved), or empty
};

/// The order of folder entries: names made of digits first, by numeric value, then the others
/// by name.
bool shape_name_less(const std::string& a, const std::string& b);

/// Parse manifest JSON text (nesting depth at most k_max_json_depth; names checked with
/// check_name); `manifest` names it in messages and is the folder relative paths resolve from.
/// Reads no file. Throws InputError as list_collection does for a manifest.
CollectionSource parse_manifest(std::string_view text, const std::filesystem::path& manifest);

/// The mesh files a collection folder or manifest refers to, with their label files.
/// Folder entries are sorted by stem: numeric stems first in numeric order, then the others by
/// name; manifest entries keep the manifest's order.
/// Throws InputError(path, element, problem) for a missing path, a folder without mesh files,
/// two mesh files with the same stem, invalid manifest JSON ("line N") or structure
/// ("shapes[3]"), and duplicate shape names.
std::vector<CollectionEntry> list_collection(const std::filesystem::path& dir_or_manifest);

/// Read every shape of a collection folder or manifest (see the file comment for layouts and
/// how raw labels become one collection-wide LabelSet). Runs check_mesh on every mesh and
/// reports problems through warn_mesh_check (warnings, not errors). Ticks `progress` once per
/// shape when given.
/// Throws InputError for any bad mesh, .seg, manifest or CSV input (see list_collection,
/// read_mesh_file, read_seg, read_label_csv), and for raw labels the CSV or manifest cannot name.
Collection read_collection(const std::filesystem::path& dir_or_manifest,
                           const ImportOptions& options = {}, Progress* progress = nullptr);

/// read_collection of a source already listed (by open_collection_source or another layout's
/// scanner, such as list_shapenet).
Collection read_collection_source(const CollectionSource& source, const ImportOptions& options = {},
                                  Progress* progress = nullptr);

/// read_collection_source one shape at a time: next() reads the next entry's mesh and labels
/// (with the same checks and messages), so only that shape is in memory; labels() grows as
/// read_collection_source's LabelSet does. `import` of a collection folder reads through it.
class CollectionReader final : public ShapeStream {
 public:
  /// Reads the label CSV (options or the manifest's) at once: InputError when it is bad.
  CollectionReader(CollectionSource source, ImportOptions options);
  ~CollectionReader() override;
  const Shape* next() override;
  const LabelSet& labels() const override;
  const std::string& family() const override;
  size_t size() const override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// What a collection folder or manifest describes (list_collection with the family and the
/// manifest's labels).
CollectionSource open_collection_source(const std::filesystem::path& dir_or_manifest);

}  // namespace partsynth
