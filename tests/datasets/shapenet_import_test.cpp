// ShapeNetCore trees and ShapeNet-Part point labels built in code from the built-in chairs.
#include <gtest/gtest.h>

#include "dataset_layout_util.h"
#include "partsynth/core/error.h"
#include "partsynth/io/point_label_transfer.h"
#include "partsynth/io/shapenet_part_reader.h"
#include "partsynth/io/shapenet_reader.h"

namespace partsynth {
namespace {

using testing::scratch_dir;
using testing::write_text;

TEST(ShapeNetImport, V2AndV1TreesWithTaxonomyFilter) {
  const auto dir = scratch_dir();
  const Collection chairs = testing::small_chairs();
  testing::write_shapenet(dir / "core", chairs, "03001627");
  testing::write_shapenet(dir / "core", testing::small_chairs(1), "04379243", /*v1=*/true);
  const std::vector<ShapeNetModel> all = list_shapenet(dir / "core");
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].name, "03001627_" + testing::model_id(0));  // the id is in both synsets
  EXPECT_EQ(all[3].synset, "04379243");
  EXPECT_EQ(all[3].mesh.filename(), "model.obj");

  const DatasetCollection d = read_shapenet(dir / "core", {"03001627"}, {});
  const Collection& c = d.collection;
  EXPECT_EQ(c.family, "chair");  // from taxonomy.json
  ASSERT_EQ(c.shapes.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const Shape &got = c.shapes[i], &src = chairs.shapes[i];
    EXPECT_EQ(got.name, testing::model_id(i));
    // tinyobjloader's number parser is not correctly rounded: equal up to the last bit.
    ASSERT_EQ(got.mesh.V.rows(), src.mesh.V.rows());
    EXPECT_LE((got.mesh.V - src.mesh.V).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_EQ(got.mesh.F, src.mesh.F);
    EXPECT_EQ(got.components, src.components);  // OBJ groups
    EXPECT_EQ(got.component_names, src.component_names);
    EXPECT_EQ(got.labels, Eigen::VectorXi::Constant(src.num_faces(), -1));  // no labels
    EXPECT_EQ(d.meta.at("shape/" + got.name + "/shapenet_synset"), "03001627");
  }
  // Materials as labels.
  ImportOptions o;
  o.labels_from = LabelSource::material;
  const Collection m = read_shapenet(dir / "core" / "03001627", {}, o).collection;
  for (size_t i = 0; i < 3; ++i)
    for (int f = 0; f < m.shapes[i].num_faces(); ++f)
      ASSERT_EQ(m.labels.names[static_cast<size_t>(m.shapes[i].labels[f])],
                "mat_" + chairs.labels.names[static_cast<size_t>(chairs.shapes[i].labels[f])]);
  // One model folder alone.
  EXPECT_EQ(list_shapenet(dir / "core" / "04379243" / testing::model_id(0)).size(), 1u);
}

TEST(ShapeNetImport, NothingFoundOrUnknownTaxonomyIsAnError) {
  const auto dir = scratch_dir();
  write_text(dir / "03001627" / "x" / "models" / "other.obj", "v 0 0 0\n");
  testing::expect_input_error([&] { list_shapenet(dir); }, dir.string(), "",
                              "no ShapeNetCore models found");
  testing::write_shapenet(dir / "core", testing::small_chairs(1), "03001627");
  testing::expect_input_error(
      [&] {
        list_shapenet(dir / "core", {"03001627", "02691156"});
      },
      "core", "taxonomy id 02691156", "no models of this synset");
}

TEST(ShapeNetPartImport, PointLabelsOntoFaces) {
  const auto dir = scratch_dir();
  const Collection chairs = testing::small_chairs();
  testing::write_shapenet(dir / "core", chairs, "03001627");
  for (size_t i = 0; i < chairs.shapes.size(); ++i) {
    std::string pts, seg, txt;
    testing::shapenet_part_points(chairs.shapes[i], pts, seg, txt);
    write_text(dir / "part" / "03001627" / "points" / (testing::model_id(i) + ".pts"), pts);
    write_text(dir / "part" / "03001627" / "points_label" / (testing::model_id(i) + ".seg"), seg);
    write_text(dir / "normal" / "03001627" / (testing::model_id(i) + ".txt"), txt);
  }
  write_text(dir / "part" / "synsetoffset2category.txt", "Chair\t03001627\n");
  ShapeNetPartOptions o;
  o.meshes = dir / "core";
  for (const char* layout : {"part", "normal"}) {
    SCOPED_TRACE(layout);
    const DatasetCollection d = read_shapenet_part(dir / layout, o);
    const Collection& c = d.collection;
    EXPECT_EQ(c.family, layout == std::string("part") ? "Chair" : "03001627");
    ASSERT_EQ(c.shapes.size(), chairs.shapes.size());
    for (size_t i = 0; i < chairs.shapes.size(); ++i) {
      const Shape &got = c.shapes[i], &src = chairs.shapes[i];
      EXPECT_EQ(got.name, testing::model_id(i));
      EXPECT_EQ(got.components, src.components);
      for (int f = 0; f < got.num_faces(); ++f)  // label k+1 of the points = the face's label k
        ASSERT_EQ(c.labels.names[static_cast<size_t>(got.labels[f])],
                  std::to_string(src.labels[f] + 1))
            << "shape " << i << " face " << f;
    }
    // Every sample of every face has a point of its own: no face is ambiguous or far.
    EXPECT_EQ(d.report["ambiguous_faces"], 0);
    EXPECT_EQ(d.report["ambiguous_fraction"], 0.0);
    EXPECT_EQ(d.report["far_faces"], 0);
  }
  o.taxonomy = {"02691156"};
  testing::expect_input_error([&] { read_shapenet_part(dir / "part", o); }, "part",
                              "taxonomy id 02691156", "no point files of this synset");
  o.taxonomy = {"03001627"};
  EXPECT_EQ(read_shapenet_part(dir / "part", o).collection.shapes.size(), chairs.shapes.size());
  write_text(dir / "names.csv", "label,name\n1,back\n2,seat\n3,legs\n4,arm\n");
  o.names = dir / "names.csv";
  const Collection named = read_shapenet_part(dir / "part", o).collection;
  for (int f = 0; f < named.shapes[0].num_faces(); ++f)
    ASSERT_EQ(named.labels.names[static_cast<size_t>(named.shapes[0].labels[f])],
              chairs.labels.names[static_cast<size_t>(chairs.shapes[0].labels[f])]);
}

TEST(ShapeNetPartImport, AmbiguousFacesAreCounted) {
  // Two triangles of the unit square; points at both centroids say label 1, one point right at
  // face 1's sample near corner (0, 1) says label 2: face 1's votes disagree (3 to 1), face 0's
  // samples are all nearest to its centroid.
  Mesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  Eigen::MatrixXd points(3, 3);
  points << 2.0 / 3, 1.0 / 3, 0,  // centroid of face 0
      1.0 / 3, 2.0 / 3, 0,        // centroid of face 1
      1.0 / 6, 5.0 / 6, 0;        // face 1's sample (1/6, 1/6, 2/3) of corners (0, 2, 3)
  Eigen::VectorXi labels(3);
  labels << 1, 1, 2;
  const LabelTransfer t = transfer_point_labels(m, points, labels, 10.0);
  EXPECT_EQ(t.labels, Eigen::Vector2i(1, 1));
  EXPECT_EQ(t.ambiguous, 1);
  EXPECT_EQ(t.far, 0);
  // Far: both centroids are points themselves; shifted off the plane, both are far.
  EXPECT_EQ(transfer_point_labels(m, points, labels, 1e-3).far, 0);
  Eigen::MatrixXd shifted = points;
  shifted.col(2).array() += 1.0;
  EXPECT_EQ(transfer_point_labels(m, shifted, labels, 0.5).far, 2);
  // Bounding-box alignment undoes a scale and shift of the points.
  const Eigen::MatrixXd aligned = align_to_bounding_box((points * 3.0).array() + 5.0, m);
  EXPECT_LE(
      (aligned.leftCols(2) - align_to_bounding_box(points, m).leftCols(2)).cwiseAbs().maxCoeff(),
      1e-12);
}

TEST(ShapeNetPartImport, MalformedCasesNameTheFile) {
  const auto dir = scratch_dir();
  const Collection chairs = testing::small_chairs(1);
  testing::write_shapenet(dir / "core", chairs, "03001627");
  std::string pts, seg, txt;
  testing::shapenet_part_points(chairs.shapes[0], pts, seg, txt);
  const auto points = dir / "part" / "03001627" / "points" / (testing::model_id(0) + ".pts");
  write_text(points, pts);
  ShapeNetPartOptions o;
  o.meshes = dir / "core";
  testing::expect_input_error(
      [&] { read_shapenet_part(dir / "part", o); }, points.string(), "",
      "a point file without labels: points_label/" + testing::model_id(0) + ".seg is missing");
  write_text(dir / "part" / "03001627" / "points_label" / (testing::model_id(0) + ".seg"),
             "1\n2\n");
  testing::expect_input_error([&] { read_shapenet_part(dir / "part", o); }, ".seg", "",
                              "has 2 labels but");
  write_text(dir / "normal" / "03001627" / (testing::model_id(0) + ".txt"), "0 0 0\n");
  testing::expect_input_error(
      [&] { read_shapenet_part(dir / "normal", o); }, ".txt", "line 1",
      "expected 7 columns x y z nx ny nz label, got 3 (a point file without "
      "labels?)");
  write_text(dir / "other" / "03001627" / "ffff.txt", "0 0 0 0 1 0 1\n");
  testing::expect_input_error([&] { read_shapenet_part(dir / "other", o); }, "ffff.txt", "",
                              "no ShapeNetCore mesh for model ffff of synset 03001627");
  EXPECT_THROW(read_shapenet_part(dir / "other", {}), UsageError);  // no --meshes
}

}  // namespace
}  // namespace partsynth
