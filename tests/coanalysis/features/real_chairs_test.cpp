// Features on the 23 real COSEG chairs (up = +y): coarse expected outcomes per label.
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include "partsynth/coanalysis/features/compute_features.h"
#include "real_data.h"

namespace partsynth {
namespace {

/// Mean of column c over the faces with label l (NaN-free: 0 when none).
double label_mean(const FaceFeatures& f, const Shape& s, int c, int l, int* count = nullptr) {
  double sum = 0;
  int n = 0;
  for (int i = 0; i < f.num_faces(); ++i)
    if (s.labels[i] == l) sum += f.values(i, c), ++n;
  if (count) *count = n;
  return n ? sum / n : 0.0;
}

TEST(RealChairs, FeaturesSeparateLegsSeatAndBack) {
  PARTSYNTH_REQUIRE_DATASET(testing::coseg_chairs_dir());
  const Collection c = testing::coseg_chairs();
  ASSERT_EQ(c.shapes.size(), 23u);
  const FeatureOptions o;  // up = +y
  const std::vector<FaceFeatures> all = compute_collection_features(c.shapes, o);
  const int legs = *c.labels.find("legs"), seat = *c.labels.find("seat"),
            back = *c.labels.find("back");
  int base_ordered = 0, with_back = 0, sdf_legs_thinner = 0, agd_legs_farther = 0;
  std::map<int, int> sc_used;
  for (size_t i = 0; i < all.size(); ++i) {
    const FaceFeatures& f = all[i];
    const Shape& s = c.shapes[i];
    ASSERT_EQ(f.num_faces(), s.num_faces());
    EXPECT_TRUE(f.values.allFinite()) << s.name;
    const int b = f.column("base"), sd = f.column("sdf"), ag = f.column("agd"), sc = f.column("sc");
    int nback = 0;
    const double bl = label_mean(f, s, b, legs), bs = label_mean(f, s, b, seat),
                 bb = label_mean(f, s, b, back, &nback);
    if (nback > 0) ++with_back, base_ordered += bl < bs && bs < bb;
    sdf_legs_thinner += label_mean(f, s, sd, legs) < label_mean(f, s, sd, seat);
    agd_legs_farther += label_mean(f, s, ag, legs) > label_mean(f, s, ag, seat);
    for (int r = 0; r < f.num_faces(); ++r) ++sc_used[static_cast<int>(f.values(r, sc))];
    std::printf(
        "%-4s base legs %.3f seat %.3f back %.3f | sdf legs %.3f seat %.3f | agd legs %.3f seat "
        "%.3f\n",
        s.name.c_str(), bl, bs, bb, label_mean(f, s, sd, legs), label_mean(f, s, sd, seat),
        label_mean(f, s, ag, legs), label_mean(f, s, ag, seat));
  }
  EXPECT_EQ(with_back, 21);
  EXPECT_EQ(base_ordered, with_back);  // legs < seat < back along the surface from the floor
  EXPECT_GE(sdf_legs_thinner, 18);     // legs are thinner than the seat on most chairs
  EXPECT_GE(agd_legs_farther, 20);     // legs are extremities: larger AGD than the seat
  EXPECT_EQ(static_cast<int>(sc_used.size()), o.sc_clusters);
  EXPECT_GE(sc_used.begin()->first, 0);
  EXPECT_LT(sc_used.rbegin()->first, o.sc_clusters);
}

}  // namespace
}  // namespace partsynth
