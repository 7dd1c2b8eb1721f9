#include "partsynth/explore/similarity.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

TEST(SimilarityFromMatrix, RecoversScaleRotationAndTranslation) {
  const Similarity T =
      Similarity::about(Eigen::Vector3d(1, 2, 3), 2.5,
                        axis_angle_rotation(Eigen::Vector3d(0, 1, 0), std::numbers::pi / 3),
                        Eigen::Vector3d(0.5, -1, 4));
  const Similarity R = similarity_from_matrix(T.matrix());
  EXPECT_NEAR(R.scale, 2.5, 1e-12);
  EXPECT_LT((R.rotation - T.rotation).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((R.translation - T.translation).cwiseAbs().maxCoeff(), 1e-12);
  // Single precision, as a viewer sends it: the nearest rotation, within the tolerance.
  const Eigen::Matrix4d single = T.matrix().cast<float>().cast<double>();
  const Similarity S = similarity_from_matrix(single);
  EXPECT_TRUE(is_rigid_plus_scale(S));
  EXPECT_NEAR(S.scale, 2.5, 1e-6);
}

TEST(SimilarityFromMatrix, RefusesWhatIsNotASimilarity) {
  Eigen::Matrix4d projective = Eigen::Matrix4d::Identity();
  projective(3, 0) = 0.5;
  EXPECT_THROW(similarity_from_matrix(projective), UsageError);
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity();
  mirror(0, 0) = -1;  // det < 0
  EXPECT_THROW(similarity_from_matrix(mirror), UsageError);
  Eigen::Matrix4d stretch = Eigen::Matrix4d::Identity();
  stretch(1, 1) = 2;  // not uniform
  EXPECT_THROW(similarity_from_matrix(stretch), UsageError);
}

}  // namespace
}  // namespace partsynth
