// The contact alignment of thesis §4.5 on hand-made contact frames.
#include "partsynth/synth/align_contacts.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace partsynth {
namespace {

Contact contact(const Eigen::Vector3d& c, const Eigen::Matrix3d& F, double diameter) {
  Contact k;
  k.center = c;
  k.vectors = F;
  k.diameter = diameter;
  return k;
}

Eigen::Matrix3d frame(double a, double b, double c) {
  return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(c, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The donor contact is the image of the target under S⁻¹: the alignment must be S.
TEST(AlignContacts, RecoversAKnownSimilarity) {
  const Eigen::Matrix3d Ft = frame(0.3, -0.2, 0.9);
  const Contact target = contact({0.1, 0.5, -0.2}, Ft, 0.4);
  const Eigen::Vector3d target_part = target.center + 0.3 * Ft.col(2);
  Similarity S;
  S.scale = 2.0;
  S.rotation = frame(-1.1, 0.4, 2.0);
  S.translation = {1, -2, 0.5};
  const Similarity Si = S.inverse();
  const Contact donor = contact(Si.apply(target.center), Si.rotation * Ft, 0.2);
  const ContactAlignment a = align_contacts(target, target_part, donor, Si.apply(target_part));
  EXPECT_FALSE(a.mirrored);
  EXPECT_NEAR(a.scale, 2.0, 1e-15);
  EXPECT_NEAR((a.transform.matrix() - S.matrix()).norm(), 0.0, 1e-12);
}

// First vectors of opposite sign: no half-turn, the inverse vector is taken (smaller rotation).
TEST(AlignContacts, TakesTheSmallerRotationAboutTheNormal) {
  const Eigen::Matrix3d Ft = frame(0.2, 0.1, -0.4);
  const Contact target = contact({0, 0, 0}, Ft, 1.0);
  Eigen::Matrix3d Fd = Ft;
  Fd.col(0) = -Ft.col(0);
  Fd.col(1) = -Ft.col(1);  // still right-handed
  const double tilt = 0.25;
  Fd = Eigen::AngleAxisd(tilt, Ft.col(2)).toRotationMatrix() * Fd;  // and turned about n by 0.25
  const Contact donor = contact({1, 1, 1}, Fd, 1.0);
  const ContactAlignment a =
      align_contacts(target, Ft.col(2), donor, Eigen::Vector3d(1, 1, 1) + Fd.col(2));
  EXPECT_FALSE(a.mirrored);
  EXPECT_NEAR(a.normal_rotation, 0.0, 1e-12);
  EXPECT_NEAR(a.first_vector_rotation, -tilt, 1e-12);
  EXPECT_NEAR((a.transform.rotation * Fd.col(0) + Ft.col(0)).norm(), 0.0, 1e-12);  // onto −v1
  EXPECT_NEAR((a.transform.apply(donor.center) - target.center).norm(), 0.0, 1e-12);
}

// A normal pointing away from its part reverses the contact vectors; a handedness mismatch then
// mirrors the donor across its contact plane.
TEST(AlignContacts, MirrorsWhenTheContactVectorsDisagree) {
  const Eigen::Matrix3d Ft = frame(0.0, 0.0, 0.0);
  const Contact target = contact({0, 0, 0}, Ft, 1.0);
  const Eigen::Vector3d target_part(0, 0, 1);  // on the +n side
  Eigen::Matrix3d Fd;
  Fd << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // (v1, −v2, −n): right-handed, normal pointing away
  const Contact donor = contact({2, 0, 0}, Fd, 0.5);
  const Eigen::Vector3d donor_part(2, 0, 1);  // also on the +z side
  const ContactAlignment a = align_contacts(target, target_part, donor, donor_part);
  EXPECT_TRUE(a.mirrored);
  EXPECT_TRUE(a.transform.mirrored());
  EXPECT_NEAR(a.scale, 2.0, 1e-15);
  EXPECT_NEAR((a.transform.apply(donor.center) - target.center).norm(), 0.0, 1e-12);
  // The donor part is mirrored to the other side of its contact plane and then turned onto the
  // target's side: it ends up where the replaced part was.
  EXPECT_GT((a.transform.apply(donor_part) - target.center).dot(Ft.col(2)), 0.0);
  EXPECT_NEAR((a.transform.rotation * a.donor_frame.col(2) - a.target_frame.col(2)).norm(), 0.0,
              1e-12);
}

TEST(AlignContacts, ZeroDiameterKeepsTheScale) {
  const Contact t = contact({0, 0, 0}, Eigen::Matrix3d::Identity(), 0.0);
  const Contact d = contact({0, 0, 0}, Eigen::Matrix3d::Identity(), 1.0);
  const ContactAlignment a =
      align_contacts(t, Eigen::Vector3d(0, 0, 1), d, Eigen::Vector3d(0, 0, 1));
  EXPECT_TRUE(a.scale_fallback);
  EXPECT_EQ(a.scale, 1.0);
}

}  // namespace
}  // namespace partsynth
