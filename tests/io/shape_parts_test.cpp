#include "partsynth/io/shape_parts.h"

#include <gtest/gtest.h>

#include "io_test_util.h"

namespace partsynth {
namespace {

TEST(ShapeParts, PartsInOrderOfFirstFace) {
  Shape s = testing::two_tets();
  s.labels << 1, 0, 1, -1, 2, 2, 0, 2;
  auto parts = shape_parts(s);
  ASSERT_EQ(parts.size(), 5u);
  EXPECT_EQ(parts[0].label, 1);
  EXPECT_EQ(parts[0].faces, (std::vector<int>{0, 2}));
  EXPECT_EQ(parts[1].label, 0);
  EXPECT_EQ(parts[2].label, -1);
  EXPECT_EQ(parts[3].component, 1);
  EXPECT_EQ(parts[3].faces, (std::vector<int>{4, 5, 7}));
  EXPECT_EQ(parts[4].faces, (std::vector<int>{6}));
}

TEST(ShapeParts, NoLabelsNoComponents) {
  Shape s = testing::two_tets();
  s.labels.resize(0);
  s.components.resize(0);
  auto parts = shape_parts(s);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].label, -1);
  EXPECT_EQ(parts[0].faces.size(), 8u);
}

TEST(ShapeParts, WrittenFaceOrderAndRestore) {
  Shape s = testing::two_tets();
  s.labels << 1, 0, 1, -1, 2, 2, 0, 2;
  const Shape original = s;
  bool reordered = false;
  const std::vector<int> order = written_face_order(shape_parts(s), reordered);
  EXPECT_TRUE(reordered);
  EXPECT_EQ(order, (std::vector<int>{0, 2, 1, 3, 4, 5, 7, 6}));
  // Simulate a writer: faces in `order`, then restore.
  Shape w = s;
  for (size_t i = 0; i < order.size(); ++i) {
    w.mesh.F.row(static_cast<Eigen::Index>(i)) = s.mesh.F.row(order[i]);
    w.labels[static_cast<Eigen::Index>(i)] = s.labels[order[i]];
    w.components[static_cast<Eigen::Index>(i)] = s.components[order[i]];
  }
  ASSERT_TRUE(restore_face_order(w, order));
  EXPECT_EQ(w.mesh.F, original.mesh.F);
  EXPECT_EQ(w.labels, original.labels);
  EXPECT_EQ(w.components, original.components);
  EXPECT_FALSE(restore_face_order(w, {0, 1, 2}));
  EXPECT_FALSE(restore_face_order(w, {0, 0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(w.mesh.F, original.mesh.F);
  written_face_order(shape_parts(testing::two_tets()), reordered);
  EXPECT_FALSE(reordered);
}

TEST(ShapeParts, PartNames) {
  EXPECT_EQ(part_name(3, "arm rest"), "part_3_arm_rest");
  int k;
  std::string name;
  ASSERT_TRUE(parse_part_name("part_12_seat_back", k, name));
  EXPECT_EQ(k, 12);
  EXPECT_EQ(name, "seat_back");
  EXPECT_FALSE(parse_part_name("part_x_seat", k, name));
  EXPECT_FALSE(parse_part_name("part_3_", k, name));
  EXPECT_FALSE(parse_part_name("group1", k, name));
}

TEST(ShapeParts, CheckWritable) {
  const LabelSet labels = testing::three_labels();
  Shape s = testing::two_tets();
  EXPECT_NO_THROW(check_writable(s, labels));
  auto expect_usage = [&](Shape bad, const std::string& part) {
    try {
      check_writable(bad, labels);
      ADD_FAILURE() << "expected UsageError containing " << part;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("two_tets"), std::string::npos) << e.what();
    }
  };
  Shape a = s;
  a.labels[3] = 3;
  expect_usage(a, "face 3 has label 3 but the label set has 3 labels");
  Shape b = s;
  b.mesh.F(2, 1) = 8;
  expect_usage(b, "face 2: vertex index 8 out of range [0, ");
  Shape c = s;
  c.mesh.V(1, 1) = std::nan("");
  expect_usage(c, "vertex 1 has a non-finite coordinate");
  Shape d = s;
  d.labels.resize(3);
  expect_usage(d, "3 labels for 8 faces");
  Shape e = s;
  e.mesh.F.resize(0, 3);
  e.labels.resize(0);
  e.components.resize(0);
  expect_usage(e, "no faces");
}

}  // namespace
}  // namespace partsynth
