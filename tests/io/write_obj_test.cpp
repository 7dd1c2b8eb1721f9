#include "partsynth/io/write_obj.h"

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "partsynth/io/obj_reader.h"

namespace partsynth {
namespace {

using testing::scratch_dir;

TEST(WriteObj, RoundTripRestoresEverything) {
  auto dir = scratch_dir();
  const Shape s = testing::two_tets();
  const LabelSet labels = testing::three_labels();
  write_obj(dir / "out.obj", s, labels);
  MeshFile m = read_obj(dir / "out.obj");
  testing::expect_same_geometry(m.shape, s, 0.0);  // shortest round-trip text: exact
  EXPECT_EQ(m.shape.labels, s.labels);
  EXPECT_TRUE(m.has_labels);
  EXPECT_EQ(m.raw_label_names, labels.names);
  EXPECT_EQ(m.shape.components, s.components);
  EXPECT_EQ(m.shape.component_names, s.component_names);
  EXPECT_EQ(m.shape.name, "out");

  const std::string text = testing::slurp(dir / "out.obj");
  EXPECT_NE(text.find("g part_2_arm_rest\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# partsynth-label 2 arm rest\n"), std::string::npos);
  EXPECT_NE(text.find("v 3 0.3333333333333333 0\n"), std::string::npos);
}

TEST(WriteObj, InterleavedPartsAndUnlabeledFacesKeepFaceOrder) {
  auto dir = scratch_dir();
  Shape s = testing::two_tets();
  s.labels << 1, -1, 1, 0, 2, 0, 2, -1;
  s.components << 0, 0, 0, 0, 1, 1, 1, 1;
  s.component_names.clear();
  write_obj(dir / "mix.obj", s, testing::three_labels());
  MeshFile m = read_obj(dir / "mix.obj");
  testing::expect_same_geometry(m.shape, s, 0.0);
  EXPECT_EQ(m.shape.labels, s.labels);
  EXPECT_EQ(m.shape.components, s.components);
  // One group per part: (0,1) (0,-1) (0,0) (1,2) (1,0) (1,-1), faces grouped, order recorded.
  const std::string text = testing::slurp(dir / "mix.obj");
  size_t groups = 0;
  for (size_t pos = text.find("\ng "); pos != std::string::npos; pos = text.find("\ng ", pos + 1))
    ++groups;
  EXPECT_EQ(groups, 6u) << text;
  EXPECT_NE(
      text.find(
          "g part_1_unlabeled\nusemtl unlabeled\nf 1 2 4\ng part_2_back\nusemtl back\nf 2 3 4\n"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("# partsynth-face-order 0 2 1 3 4 6 5 7\n"), std::string::npos) << text;
  // A contiguous shape needs no recorded order.
  write_obj(dir / "plain.obj", testing::two_tets(), testing::three_labels());
  EXPECT_EQ(testing::slurp(dir / "plain.obj").find("partsynth-face-order"), std::string::npos);
}

TEST(WriteObj, CorruptFaceOrderIsInputError) {
  auto dir = scratch_dir();
  Shape s = testing::two_tets();
  s.labels << 1, -1, 1, 0, 2, 0, 2, -1;
  write_obj(dir / "mix.obj", s, testing::three_labels());
  std::string text = testing::slurp(dir / "mix.obj");
  const std::string good = "# partsynth-face-order 0 2 1 3 4 6 5 7\n";
  const size_t pos = text.find(good);
  ASSERT_NE(pos, std::string::npos);
  const long line =
      static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n')) + 1;
  text.replace(pos, good.size(), "# partsynth-face-order 0 2 1 3 4 6 5 5\n");
  testing::write_file(dir, "bad.obj", text);
  testing::expect_input_error([&] { read_obj(dir / "bad.obj"); }, "bad.obj",
                              "line " + std::to_string(line),
                              "'# partsynth-face-order' is not a permutation of the 8 faces");
}

TEST(WriteObj, ShapeWithoutLabelsOrComponents) {
  auto dir = scratch_dir();
  Shape s = testing::two_tets();
  s.labels.resize(0);
  s.components.resize(0);
  write_obj(dir / "bare.obj", s, LabelSet{});
  MeshFile m = read_obj(dir / "bare.obj");
  EXPECT_EQ(m.shape.labels, Eigen::VectorXi::Constant(8, -1));
  EXPECT_EQ(m.shape.components, Eigen::VectorXi::Zero(8));
}

TEST(WriteObj, InvalidShapeThrowsAndWritesNothing) {
  auto dir = scratch_dir();
  Shape s = testing::two_tets();
  s.labels[0] = 7;
  EXPECT_THROW(write_obj(dir / "bad.obj", s, testing::three_labels()), UsageError);
  EXPECT_TRUE(testing::list_dir(dir).empty());
}

}  // namespace
}  // namespace partsynth
