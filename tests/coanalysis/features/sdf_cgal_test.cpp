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
  SdfOptions o;  // 25 rays, 120°
  const Eigen::VectorXd thesis = sdf_feature(mesh, o);  // inverse-angle ray weights
  o.gaussian_weights = true;
  const Eigen::VectorXd ours = sdf_feature(mesh, o);  // CGAL's ray weights
  const std::vector<double> post = peer::cgal_sdf(sm, 25, 120, true);
  const double r_thesis = peer::sdf_correlation(thesis, post, face_of);
  EXPECT_GE(r_thesis, 0.85);
  const double r = peer::sdf_correlation(ours, post, face_of);
  int missing = 0;
  for (double x : theirs) missing += x < 0;
  const double r_all = peer::sdf_correlation(ours, theirs, face_of, false);
  RecordProperty("pearson_inverse_angle", std::to_string(r_thesis));
  const double r_raw = peer::sdf_correlation(ours, theirs, face_of);
  std::printf("Pearson r vs CGAL sdf_values (postprocessed, its default): %.3f (Gaussian ray "
              "weights), %.3f (inverse angle); vs CGAL raw: %.3f (%d faces without value left "
              "out), %.3f (all)\n", r, r_thesis, r_raw, missing, r_all);
  RecordProperty("pearson", std::to_string(r));
  EXPECT_GE(r, 0.9);
}

}  // namespace
}  // namespace partsynth
