#include "partsynth/coanalysis/features/compute_features.h"

#include <gtest/gtest.h>

#include "feature_meshes.h"

namespace partsynth {
namespace {

using namespace partsynth::testing;

TEST(ComputeFeatures, ColumnsInFixedOrderAndFinite) {
  Shape s;
  s.name = "box";
  s.mesh = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 2, 3));
  FeatureOptions o;
  const auto out = compute_collection_features({s, s}, o);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].names, feature_names());
  EXPECT_EQ(out[0].num_faces(), 12);
  EXPECT_TRUE(out[0].values.allFinite());
  const int sc = out[0].column("sc");
  EXPECT_EQ(out[0].categories[sc], o.sc_clusters);
  EXPECT_EQ(out[0].sc_histograms.size(), 0);
}

}  // namespace
}  // namespace partsynth
