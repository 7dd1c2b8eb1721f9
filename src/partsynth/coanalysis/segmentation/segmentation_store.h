#pragma once
/// Stored individual segmentations (thesis §4.2.2): the segment id of every face of every shape
/// of a collection database, so that segment clustering and evaluation read them instead of
/// segmenting again. Stage "segmentation" of the result table; each result is keyed by the
/// settings (method and requested count) and by the shape: its geometry hash for methods that
/// read only the mesh with a fixed count (ncuts, ncuts-recursive: relabeling keeps them),
/// else its content hash (labels, labels-split, components, `auto`). A changed input or other
/// settings make it stale.
#include <optional>
#include <string>
#include <vector>

#include "partsynth/coanalysis/segmentation/segmentation_algorithm.h"
#include "partsynth/core/progress.h"
#include "partsynth/store/database.h"

namespace partsynth {

/// Stage name in the result table.
inline constexpr const char* k_segmentation_stage = "segmentation";
/// Metadata key holding the settings of the last `segment` run ("METHOD:N", N = "auto").
inline constexpr const char* k_segmentation_meta = "segmentation";

/// Which segmentation: algorithm name and requested count (0 = "auto").
struct SegmentationKey {
  std::string method = "ncuts";
  int n_segments = 8;        ///< 0: auto (segments_for_auto)
  std::string text() const;  ///< "ncuts:8", "ncuts:auto"
  /// Parse "METHOD:N" / "METHOD:auto". @throws UsageError.
  static SegmentationKey parse(const std::string& text);
};

/// The count used for `auto`: the number of distinct labels of the shape when it is labeled
/// (so imported collections segment into about as many parts as they have), else 8.
int segments_for_auto(const Shape& shape);

struct SegmentDatabaseReport {
  int computed = 0;                ///< shapes segmented now
  int reused = 0;                  ///< shapes whose stored segmentation was still valid
  std::vector<std::string> notes;  ///< "shape: …" e.g. a count reduced to the face count
};

/// Segment every shape of `db` that has no valid stored segmentation for `key` (in parallel
/// over shapes, TBB), store the results in batches (one transaction each) and record key as
/// the database's current segmentation (meta "segmentation"). A requested count above a
/// shape's face count is reduced to it (noted). @throws UsageError for an unknown method.
SegmentDatabaseReport segment_database(Database& db, const SegmentationKey& key,
                                       Progress* progress = nullptr);

/// One shape's segmentation for `key` as segment_database computes it: key's count (or
/// segments_for_auto), reduced to the face count when above it — `note` (optional) then says
/// so ("shape: 8 segments requested, the mesh has 4 faces; using 4"), else is cleared.
std::vector<int> segment_shape_for_key(const Shape& shape, const SegmentationKey& key,
                                       const SegmentationAlgorithm& algorithm,
                                       std::string* note = nullptr);

/// True when `row` has a stored segmentation for `key` that is still valid.
bool has_segmentation(const Database& db, const Database::ShapeRow& row,
                      const SegmentationKey& key);

/// Store one shape's segmentation for `key`, computed elsewhere (segment_shape_for_key on a Dask
/// worker, docs/SCALE.md). @throws InputError naming the shape unless it has one id >= 0 per
/// face; UsageError for an unknown method.
void store_segmentation(Database& db, const Database::ShapeRow& row, const SegmentationKey& key,
                        const std::vector<int>& segments);

/// The stored segmentation of one shape row for `key`, or nullopt when missing or stale.
std::optional<std::vector<int>> load_segmentation(const Database& db, const Database::ShapeRow& row,
                                                  const SegmentationKey& key);

/// The current segmentation key of db (meta "segmentation"), or nullopt when never segmented.
std::optional<SegmentationKey> current_segmentation(const Database& db);

/// Every shape's stored segmentation for `key` (default: current_segmentation), in
/// list_shapes() order. @throws UsageError "DB: not segmented yet (run `partsynth segment`)"
/// or "DB: the segmentation of shape X is missing or out of date".
std::vector<std::vector<int>> load_segmentations(const Database& db,
                                                 const std::optional<SegmentationKey>& key = {});

}  // namespace partsynth
