// Our Embree SDF against CGAL::sdf_values on a real chair (correlation is not a timing).
#include <cstdio>

#include <gtest/gtest.h>

#include "cgal_sdf_peer.h"
#include "partsynth/coanalysis/features/sdf.h"
#include "partsynth/io/mesh_file.h"
#include "real_data.h"

namespace partsynth {
namespace {

TEST(SdfVsCgal, CorrelatesOnARealChair) {
  PARTSYNTH_REQUIRE_DATASET(testing::coseg_chairs_dir());
  const Mesh mesh = read_mesh_file(testing::coseg_chairs_dir() / "shapes" / "13.off").shape.mesh;
  std::vector<int> face_of;
  peer::CgalMesh sm = peer::to_cgal(mesh, face_of);
  const std::vector<double> theirs = peer::cgal_sdf(sm, 25, 120);
  const std::vector<double> post = peer::cgal_sdf(sm, 25, 120, true);
  // The feature as co-analysis uses it (25 rays, 120°, inverse-angle weighting, smoothed)
  // against CGAL's default output (postprocessed: smoothed and normalized).
  const Eigen::VectorXd ours = sdf_feature(mesh, SdfOptions{});
  const double r = peer::sdf_correlation(ours, post, face_of);
  // Both unsmoothed: a stricter comparison of the rays themselves.
  SdfOptions raw;
  raw.smooth = false;
  int missing = 0;
  for (double x : theirs) missing += x < 0;
  const double r_raw = peer::sdf_correlation(sdf_feature(mesh, raw), theirs, face_of);
  std::printf(
      "Pearson r vs CGAL sdf_values: %.3f (both postprocessed), %.3f (both raw, %d faces "
      "without a CGAL value left out)\n",
      r, r_raw, missing);
  RecordProperty("pearson", std::to_string(r));
  RecordProperty("pearson_raw", std::to_string(r_raw));
  EXPECT_GE(r, 0.93);
  EXPECT_GE(r_raw, 0.85);
}

}  // namespace
}  // namespace partsynth
