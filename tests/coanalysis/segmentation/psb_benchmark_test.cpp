// Real-data regression: individual segmentation on 10 categories of the Princeton Segmentation
// Benchmark (Chen, Golovinskiy & Funkhouser 2009), 200 meshes, scored against every human
// segmentation. Segment count per mesh: the mode of the human segmentations' counts (ties: the
// smaller), which the benchmark allows ("the number of segments of the human segmentations").
// PARTSYNTH_PSB_METHODS=a,b,… also reports other methods (only the first is asserted).
// PARTSYNTH_PSB_EVERY=N segments every N-th mesh only (N = 10: 2 of each category's 20): the
// sanitizer pass (`make sanitize`) sets it: the 200 meshes are too slow under AddressSanitizer
// for CI (docs/BENCHMARKS.md "Sanitizer pass"). The subset still checks every mesh's segment count
// and runs the whole evaluation; the Rand Index goal is a figure of the whole benchmark and is
// asserted only on all 200 meshes (`make test`).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include "partsynth/coanalysis/evaluation/evaluate_segmentations.h"
#include "partsynth/coanalysis/evaluation/psb_reader.h"
#include "partsynth/coanalysis/segmentation/segmentation_registry.h"
#include "partsynth/io/mesh_file.h"
#include "test_data.h"

namespace partsynth {
namespace {

/// The best method's goal is a mean Rand Index error <= 0.16 (Chen et al. 2009 over all 19
/// categories: human 0.103, randomized cuts 0.152, normalized cuts 0.172).
constexpr double k_max_mean_rand_index = 0.16;
constexpr const char* k_best_method = "ncuts";

std::filesystem::path unpack_psb() {
  const auto archive = testing::datasets_dir() / "psb.tar.xz";
  const auto root = std::filesystem::path(PARTSYNTH_BINARY_DIR) / "psb";
  if (!std::filesystem::exists(root / "shapes" / "400.off") ||
      !std::filesystem::exists(root / "gt_all" / "400")) {
    const std::string cmd =
        "tar xJf '" + archive.string() + "' -C '" + std::string(PARTSYNTH_BINARY_DIR) + "'";
    if (std::system(cmd.c_str()) != 0) return {};
  }
  return root;
}

int mode_of_counts(const std::vector<std::vector<int>>& humans) {
  std::map<int, int> freq;
  for (const auto& h : humans) ++freq[static_cast<int>(std::set<int>(h.begin(), h.end()).size())];
  int best = 1, best_f = 0;
  for (const auto& [n, f] : freq)
    if (f > best_f) best = n, best_f = f;
  return best;
}

void print_table(const std::string& method, const SegmentationEvaluation& e, double seconds) {
  std::printf("\nPSB, method %s (%zu meshes, %.1f s segmentation wall time)\n", method.c_str(),
              e.shapes.size(), seconds);
  std::printf("| category | meshes | RI error | Hamming | Rm | Rf | CD | GCE | LCE |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  auto row = [](const std::string& name, int n, const SegmentationScores& s) {
    std::printf("| %s | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", name.c_str(), n,
                s.rand_index, s.hamming, s.hamming_rm, s.hamming_rf, s.cut_discrepancy, s.gce,
                s.lce);
  };
  for (const auto& c : e.categories) row(c.category, c.shapes, c.mean);
  row("**mean of categories**", static_cast<int>(e.shapes.size()), e.overall);
  std::fflush(stdout);
}

TEST(PsbBenchmark, BestSegmentationMeetsTheRandIndexGoal) {
  PARTSYNTH_REQUIRE_DATASET(testing::datasets_dir() / "psb.tar.xz");
  const auto root = unpack_psb();
  ASSERT_FALSE(root.empty()) << "could not unpack psb.tar.xz into " << PARTSYNTH_BINARY_DIR;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(root / "shapes"))
    if (entry.path().extension() == ".off") files.push_back(entry.path());
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
    return std::stoi(a.stem().string()) < std::stoi(b.stem().string());
  });
  ASSERT_EQ(files.size(), 200u);
  size_t every = 1;
  if (const char* e = std::getenv("PARTSYNTH_PSB_EVERY")) every = std::max(1, std::atoi(e));
  if (every > 1) {
    std::vector<std::filesystem::path> subset;
    for (size_t i = 0; i < files.size(); i += every) subset.push_back(files[i]);
    files = subset;
    std::printf("PARTSYNTH_PSB_EVERY=%zu: %zu of the 200 meshes\n", every, files.size());
  }
  std::vector<Shape> shapes(files.size());
  std::vector<int> counts(files.size());
  tbb::parallel_for(size_t(0), files.size(), [&](size_t i) {
    shapes[i] = read_mesh_file(files[i]).shape;
    counts[i] = mode_of_counts(
        read_psb_segmentations(root / "gt_all", shapes[i].name, shapes[i].num_faces()));
  });

  std::vector<std::string> methods = {k_best_method};
  if (const char* extra = std::getenv("PARTSYNTH_PSB_METHODS")) {
    methods.clear();
    std::stringstream ss(extra);
    for (std::string m; std::getline(ss, m, ',');) methods.push_back(m);
  }
  for (size_t m = 0; m < methods.size(); ++m) {
    const auto algorithm = make_segmentation_algorithm(methods[m]);
    std::vector<std::vector<int>> segs(shapes.size());
    const auto t0 = std::chrono::steady_clock::now();
    tbb::parallel_for(size_t(0), shapes.size(), [&](size_t i) {
      segs[i] = algorithm->segment(shapes[i], std::min(counts[i], shapes[i].num_faces()));
    });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const SegmentationEvaluation e = evaluate_segmentations(shapes, segs, root / "gt_all");
    print_table(methods[m], e, seconds);
    EXPECT_EQ(e.shapes.size(), files.size());
    EXPECT_EQ(e.categories.size(), 10u);
    for (size_t i = 0; i < shapes.size(); ++i) {
      EXPECT_EQ(static_cast<int>(std::set<int>(segs[i].begin(), segs[i].end()).size()), counts[i])
          << methods[m] << " mesh " << shapes[i].name;
    }
    if (m == 0 && methods[0] == k_best_method && every == 1) {
      EXPECT_LE(e.overall.rand_index, k_max_mean_rand_index);
    }
  }
}

}  // namespace
}  // namespace partsynth
