// Tested by tests/coanalysis/segmentation/psb_benchmark_test.cpp (scores on the Princeton
// benchmark).
#include "partsynth/coanalysis/evaluation/evaluate_segmentations.h"

#include <map>
#include <set>

#include <tbb/parallel_for.h>

#include "partsynth/coanalysis/evaluation/psb_reader.h"
#include "partsynth/core/error.h"

namespace partsynth {

SegmentationEvaluation evaluate_segmentations(const std::vector<Shape>& shapes,
                                              const std::vector<std::vector<int>>& segmentations,
                                              const std::filesystem::path& gt_folder) {
  if (shapes.size() != segmentations.size())
    throw PreconditionError("evaluate_segmentations: " + std::to_string(shapes.size()) +
                            " shapes but " + std::to_string(segmentations.size()) +
                            " segmentations");
  std::vector<ShapeSegmentationScore> all(shapes.size());
  tbb::parallel_for(size_t(0), shapes.size(), [&](size_t i) {
    const Shape& shape = shapes[i];
    ShapeSegmentationScore& s = all[i];
    s.shape = shape.name;
    s.category = psb_category(shape.name);
    if (s.category.empty()) s.category = "all";
    s.segments =
        static_cast<int>(std::set<int>(segmentations[i].begin(), segmentations[i].end()).size());
    const auto refs = read_psb_segmentations(gt_folder, shape.name, shape.num_faces());
    s.references = static_cast<int>(refs.size());
    if (!refs.empty()) s.scores = average_scores(shape.mesh, segmentations[i], refs);
  });
  SegmentationEvaluation e;
  std::map<std::string, std::vector<SegmentationScores>> by_category;
  std::vector<SegmentationScores> every;
  for (auto& s : all) {
    if (s.references == 0) {
      e.notes.push_back(s.shape + ": no reference segmentation under " + gt_folder.string());
      continue;
    }
    by_category[s.category].push_back(s.scores);
    every.push_back(s.scores);
    e.shapes.push_back(std::move(s));
  }
  if (e.shapes.empty())
    throw UsageError("no shape has a reference segmentation under " + gt_folder.string() +
                     " (expected GT/<name>/<name>_<k>.seg or GT/<name>.seg)");
  std::vector<SegmentationScores> means;
  for (const auto& [cat, scores] : by_category) {
    CategorySegmentationScore c;
    c.category = cat;
    c.shapes = static_cast<int>(scores.size());
    c.mean = mean_scores(scores);
    means.push_back(c.mean);
    e.categories.push_back(std::move(c));
  }
  e.overall = mean_scores(means);
  e.overall_shapes = mean_scores(every);
  return e;
}

SegmentationEvaluation evaluate_stored_segmentations(const Database& db,
                                                     const std::filesystem::path& gt_folder,
                                                     const std::optional<SegmentationKey>& key) {
  const auto segs = load_segmentations(db, key);
  std::vector<Shape> shapes;
  for (const auto& row : db.list_shapes()) shapes.push_back(db.load_shape(row.name));
  return evaluate_segmentations(shapes, segs, gt_folder);
}

}  // namespace partsynth
