// Real-data regression (issue 6 item 7): co-segmentation of the 23 COSEG chairs from their raw
// meshes (ground-truth labels dropped before the co-analysis), scored by labeling accuracy
// against the ground truth named through labels.csv.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "partsynth/coanalysis/clustering/collection_segments.h"
#include "partsynth/coanalysis/coanalyze.h"
#include "partsynth/coanalysis/evaluation/labeling_accuracy.h"
#include "partsynth/io/collection_reader.h"
#include "test_data.h"

namespace partsynth {
namespace {

// The pipeline's defaults throughout (CoanalysisOptions{}: auto segmentation — exactly ncuts
// on these single-shell meshes —, 8 segments, histogram with
// local-scaling affinity, 3 clusters, gc/cf off; refinement λ = 10, 2 rounds, pseudo-count
// 0.05, label histograms smoothed over 2 bins, SDF 1 / normal 2 / base 1 — tuned on these
// chairs, docs/BENCHMARKS.md "Co-analysis"; up is +Y, the default).
TEST(CosegChairs, CoSegmentationAccuracyWithRefinement) {
  const auto dir = testing::datasets_dir() / "coseg-chairs";
  PARTSYNTH_REQUIRE_DATASET(dir);
  ImportOptions io;
  io.label_names_csv = dir / "labels.csv";
  const Collection truth = read_collection(dir, io);
  ASSERT_EQ(truth.shapes.size(), 23u);
  std::vector<Shape> raw = truth.shapes;
  for (Shape& s : raw) s.labels.setConstant(-1);  // the co-analysis never sees the labels
  std::vector<std::vector<int>> gt;
  for (const Shape& s : truth.shapes)
    gt.emplace_back(s.labels.data(), s.labels.data() + s.labels.size());
  const auto areas = collection_face_areas(raw);

  const auto t0 = std::chrono::steady_clock::now();
  CoanalysisOptions o;
  std::vector<FaceFeatures> features = compute_collection_features(raw, o.features);
  const auto t1 = std::chrono::steady_clock::now();
  o.refine = false;
  const CoanalysisResult plain = coanalyze_shapes(raw, features, o);
  const auto t2 = std::chrono::steady_clock::now();
  const CoanalysisResult refined = cluster_and_refine(raw, features, plain.segments, [&] {
    auto r = o;
    r.refine = true;
    return r;
  }());
  const auto t3 = std::chrono::steady_clock::now();

  const LabelingAccuracy a0 = labeling_accuracy(areas, plain.labels, gt);
  const LabelingAccuracy a1 = labeling_accuracy(areas, refined.labels, gt);
  const auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  std::printf("COSEG chairs: accuracy without refinement %.4f, with refinement %.4f\n", a0.overall,
              a1.overall);
  std::printf("time: features %.1f s, segmentation + clustering %.1f s, refinement %.1f s\n",
              sec(t0, t1), sec(t1, t2), sec(t2, t3));
  for (size_t i = 0; i < raw.size(); ++i)
    std::printf("  %-4s %.3f -> %.3f\n", raw[i].name.c_str(), a0.per_shape[i], a1.per_shape[i]);
  // Issue 13's target: the defaults (refinement on) keep >= 0.95 here (0.959 measured).
  EXPECT_GE(a1.overall, 0.95);
  EXPECT_GE(a1.overall, a0.overall);  // refinement must not lose accuracy overall
}

}  // namespace
}  // namespace partsynth
